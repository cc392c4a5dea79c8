/// @file
/// @brief A box plot of run times per planner, as an SVG document.
///
/// The plot follows the time plots of the QMP paper (Orthey, Escande and
/// Yoshida, IROS 2018, Figs. 11 to 14) and of Planner Arena: time on a
/// logarithmic axis, one box per planner. Unsolved runs take part in the
/// box at the time limit (PlannerSummary::times already counts them so) and
/// are marked with a cross on the time-limit line; the solved count stands
/// under each box.
///
/// Quartiles interpolate linearly between order statistics (Hyndman and
/// Fan's type 7, numpy's default): quantile p of n sorted values is
/// x[h] + (h - floor(h)) (x[floor(h) + 1] - x[floor(h)]), h = (n - 1) p,
/// indices from 0. Whiskers are Tukey's: they reach the most extreme values
/// within 1.5 IQR of the box; values beyond are outliers.
#pragma once

#include <string>
#include <vector>

#include "qmp/bench/benchmark.h"

namespace qmp::bench {

/// The numbers one box is drawn from.
struct BoxStats {
  double q1{0.0};
  double median{0.0};
  double q3{0.0};
  double whiskerLow{0.0};        ///< the smallest value >= q1 - 1.5 IQR
  double whiskerHigh{0.0};       ///< the largest value <= q3 + 1.5 IQR
  std::vector<double> outliers;  ///< values beyond the whiskers, ascending
};

/// Quantile p in [0, 1] of `values` (any order), by linear interpolation.
/// @throws std::invalid_argument for no values or p outside [0, 1].
double quantile(std::vector<double> values, double p);

/// @throws std::invalid_argument for no values.
BoxStats boxStats(std::vector<double> values);

struct BoxPlotStyle {
  double width{0.0};  ///< pixels; 0: 110 per planner plus the margins
  double height{440.0};
  std::string title;  ///< empty: the problem name and the run settings
};

/// A standalone SVG 1.1 document: one box per planner that has runs (an
/// element with class "box"), the planner names and "solved/runs" under the
/// boxes, and the time limit as a dashed line. Times <= 0 are drawn at the
/// bottom of the axis. Pure: reads only `result`. Ends with "</svg>", no newline.
std::string boxPlotSvg(const BenchResult& result, const BoxPlotStyle& style = {});

}  // namespace qmp::bench

namespace qmp::bench {

/// One result: boxPlotSvg(result). Several: one SVG document with one
/// panel per result (each a nested <svg> of boxPlotSvg), stacked top to bottom.
std::string boxPlotsSvg(const std::vector<BenchResult>& results, const BoxPlotStyle& style = {});

}  // namespace qmp::bench
