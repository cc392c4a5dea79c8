#include "qmp/bench/box_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>

#include "qmp/markup.h"

namespace qmp::bench {

namespace {

/// Layout of the plot, in pixels.
namespace layout {
constexpr double kLeft = 72.0;  // room for the tick labels and the axis title
constexpr double kRight = 24.0;
constexpr double kTop = 44.0;     // room for the title
constexpr double kBottom = 86.0;  // names, solved counts and the legend
constexpr double kSlot = 110.0;   // per planner, for the default width
constexpr double kMinWidth = 380.0;
constexpr double kMaxBoxWidth = 56.0;
constexpr double kBoxShare = 0.6;  // of a planner's slot
constexpr double kCrossSize = 4.0;
constexpr double kOutlierRadius = 3.0;
constexpr int kMaxDecadesForMinorTicks = 8;
// Room above the slowest run (or the time limit), as a share of a decade,
// so that the unsolved marks do not sit on the plot's edge.
constexpr double kHeadroomDecades = 0.15;
}  // namespace layout

constexpr double kWhiskerIqr = 1.5;

/// A number as a user reads it: 0.01, 2.5, 60, 1e+03.
std::string label(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.4g", value);
  return buffer;
}

/// Coordinates, with the C locale's decimal point whatever the user's is.
class Svg {
 public:
  Svg() { out_.imbue(std::locale::classic()); }
  template <typename T>
  Svg& operator<<(const T& value) {
    out_ << value;
    return *this;
  }
  /// A coordinate with two decimals.
  Svg& px(double value) {
    out_.setf(std::ios::fixed);
    out_.precision(2);
    out_ << value;
    out_.unsetf(std::ios::fixed);
    return *this;
  }
  std::string str() const { return out_.str(); }

 private:
  std::ostringstream out_;
};

/// Maps seconds to the vertical pixel of a log axis [lo, hi].
struct LogAxis {
  double lo{0.0}, hi{0.0};       // seconds; lo is a power of ten
  double top{0.0}, bottom{0.0};  // pixels
  double y(double seconds) const {
    if (!(seconds > lo)) return bottom;
    const double share = (std::log10(seconds) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return bottom - std::min(share, 1.0) * (bottom - top);
  }
};

LogAxis makeAxis(const BenchResult& result, double top, double bottom) {
  double smallest = std::numeric_limits<double>::infinity();
  double largest = result.timeLimit > 0.0 ? result.timeLimit : 0.0;
  for (const PlannerSummary& s : result.planners)
    for (const double t : s.times) {
      if (!std::isfinite(t)) continue;
      if (t > 0.0) smallest = std::min(smallest, t);
      largest = std::max(largest, t);
    }
  if (!(largest > 0.0)) largest = 1.0;
  if (!std::isfinite(smallest)) smallest = largest / 10.0;
  LogAxis axis;
  // The bottom is a whole decade, the top a little above the slowest time.
  axis.hi = largest * std::pow(10.0, layout::kHeadroomDecades);
  axis.lo = std::pow(10.0, std::floor(std::log10(std::min(smallest, largest))));
  if (axis.hi / axis.lo < 10.0) axis.lo /= 10.0;
  axis.top = top;
  axis.bottom = bottom;
  return axis;
}

/// A line from (x1, y1) to (x2, y2) with `extra` attributes after its stroke.
void drawLine(Svg& svg, double x1, double y1, double x2, double y2, const char* stroke = "#222",
              const char* extra = "") {
  svg << "<line x1=\"";
  svg.px(x1) << "\" y1=\"";
  svg.px(y1) << "\" x2=\"";
  svg.px(x2) << "\" y2=\"";
  svg.px(y2) << "\" stroke=\"" << stroke << '"' << extra << "/>\n";
}

void drawAxis(Svg& svg, const LogAxis& axis, double left, double right) {
  const int first = static_cast<int>(std::lround(std::log10(axis.lo)));
  const int last = static_cast<int>(std::floor(std::log10(axis.hi)));
  const bool minor = last - first <= layout::kMaxDecadesForMinorTicks;
  svg << "<g class=\"axis\" font-size=\"11\" fill=\"#333\">\n";
  for (int k = first; k <= last; ++k) {
    const double decade = std::pow(10.0, k);
    const double y = axis.y(decade);
    drawLine(svg, left, y, right, y, "#ddd");
    svg << "<text x=\"";
    svg.px(left - 6) << "\" y=\"";
    svg.px(y + 4) << "\" text-anchor=\"end\">" << label(decade) << "</text>\n";
    if (!minor) continue;
    for (int m = 2; m <= 9 && m * decade <= axis.hi; ++m) {
      const double ym = axis.y(m * decade);
      drawLine(svg, left - 3, ym, left, ym, "#333");
    }
  }
  drawLine(svg, left, axis.top, left, axis.bottom, "#333");
  const double mid = 0.5 * (axis.top + axis.bottom);
  svg << "<text x=\"16\" y=\"";
  svg.px(mid) << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 ";
  svg.px(mid) << ")\">time [s] (log scale)</text>\n</g>\n";
}

void drawLimit(Svg& svg, const LogAxis& axis, double timeLimit, double left, double right) {
  if (!(timeLimit > 0.0)) return;
  const double y = axis.y(timeLimit);
  svg << "<g class=\"time-limit\">";
  drawLine(svg, left, y, right, y, "#c0392b", " stroke-dasharray=\"6 4\"");
  svg << "<text x=\"";
  svg.px(right) << "\" y=\"";
  svg.px(y - 4) << "\" text-anchor=\"end\" font-size=\"10\" fill=\"#c0392b\">time limit "
                << label(timeLimit) << " s</text></g>\n";
}

/// One planner's box, whiskers, outliers and unsolved marks.
void drawPlanner(Svg& svg, const PlannerSummary& s, const LogAxis& axis, double timeLimit,
                 double cx, double boxWidth) {
  std::vector<double> times;
  for (const double t : s.times)
    if (std::isfinite(t)) times.push_back(t);
  const unsigned unsolved = s.runs > s.solved ? s.runs - s.solved : 0;
  svg << "<g class=\"planner\" data-planner=\"" << escapeMarkup(s.name) << "\">\n";
  if (!times.empty()) {
    const BoxStats b = boxStats(times);
    const double half = 0.5 * boxWidth;
    drawLine(svg, cx, axis.y(b.whiskerLow), cx, axis.y(b.q1));
    drawLine(svg, cx, axis.y(b.q3), cx, axis.y(b.whiskerHigh));
    drawLine(svg, cx - 0.5 * half, axis.y(b.whiskerLow), cx + 0.5 * half, axis.y(b.whiskerLow));
    drawLine(svg, cx - 0.5 * half, axis.y(b.whiskerHigh), cx + 0.5 * half, axis.y(b.whiskerHigh));
    const double top = axis.y(b.q3), bottom = axis.y(b.q1);
    svg << "<rect class=\"box\" x=\"";
    svg.px(cx - half) << "\" y=\"";
    svg.px(top) << "\" width=\"";
    svg.px(boxWidth) << "\" height=\"";
    svg.px(std::max(bottom - top, 1.0))
        << "\" fill=\"#aec7e8\" stroke=\"#222\"><title>" << escapeMarkup(s.name) << ": median "
        << label(b.median) << " s, quartiles " << label(b.q1) << " s and " << label(b.q3)
        << " s</title></rect>\n";
    drawLine(svg, cx - half, axis.y(b.median), cx + half, axis.y(b.median), "#222",
             " stroke-width=\"2.5\" class=\"median\"");
    // Unsolved runs sit at the time limit and get their own mark instead.
    unsigned toSkip = unsolved;
    for (const double t : b.outliers) {
      if (toSkip > 0 && t == timeLimit) {
        --toSkip;
        continue;
      }
      svg << "<circle class=\"outlier\" cx=\"";
      svg.px(cx) << "\" cy=\"";
      svg.px(axis.y(t)) << "\" r=\"" << layout::kOutlierRadius
                        << "\" fill=\"none\" stroke=\"#222\"/>\n";
    }
  }
  if (unsolved > 0 && timeLimit > 0.0) {
    const double y = axis.y(timeLimit);
    const double spacing = std::min(3.0 * layout::kCrossSize, boxWidth / unsolved);
    const double d = layout::kCrossSize;
    for (unsigned j = 0; j < unsolved; ++j) {
      const double x = cx + (j - 0.5 * (unsolved - 1)) * spacing;
      svg << "<path class=\"unsolved\" d=\"M";
      svg.px(x - d) << ' ';
      svg.px(y - d) << " L";
      svg.px(x + d) << ' ';
      svg.px(y + d) << " M";
      svg.px(x - d) << ' ';
      svg.px(y + d) << " L";
      svg.px(x + d) << ' ';
      svg.px(y - d) << "\" stroke=\"#c0392b\" stroke-width=\"1.5\"/>\n";
    }
  }
  svg << "<text x=\"";
  svg.px(cx) << "\" y=\"";
  svg.px(axis.bottom + 18) << "\" text-anchor=\"middle\" font-size=\"12\">" << escapeMarkup(s.name)
                           << "</text>\n";
  svg << "<text class=\"solved\" x=\"";
  svg.px(cx) << "\" y=\"";
  svg.px(axis.bottom + 34) << "\" text-anchor=\"middle\" font-size=\"11\" fill=\"#555\">"
                           << s.solved << '/' << s.runs << " solved</text>\n</g>\n";
}

}  // namespace

double quantile(std::vector<double> values, double p) {
  if (values.empty()) throw std::invalid_argument("quantile of no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("quantile outside [0, 1]");
  std::sort(values.begin(), values.end());
  const double h = (values.size() - 1) * p;
  const auto below = static_cast<std::size_t>(std::floor(h));
  if (below + 1 >= values.size()) return values.back();
  return values[below] + (h - below) * (values[below + 1] - values[below]);
}

BoxStats boxStats(std::vector<double> values) {
  if (values.empty()) throw std::invalid_argument("box statistics of no values");
  std::sort(values.begin(), values.end());
  BoxStats b;
  b.q1 = quantile(values, 0.25);
  b.median = quantile(values, 0.5);
  b.q3 = quantile(values, 0.75);
  const double reach = kWhiskerIqr * (b.q3 - b.q1);
  const double low = b.q1 - reach, high = b.q3 + reach;
  b.whiskerLow = b.q1;
  b.whiskerHigh = b.q3;
  for (const double v : values) {
    if (v < low || v > high) {
      b.outliers.push_back(v);
      continue;
    }
    b.whiskerLow = std::min(b.whiskerLow, v);
    b.whiskerHigh = std::max(b.whiskerHigh, v);
  }
  return b;
}

std::string boxPlotSvg(const BenchResult& result, const BoxPlotStyle& style) {
  const std::size_t n = std::max<std::size_t>(result.planners.size(), 1);
  const double width =
      style.width > 0.0
          ? style.width
          : std::max(layout::kMinWidth, layout::kLeft + layout::kRight + layout::kSlot * n);
  const double height = style.height;
  const double left = layout::kLeft, right = width - layout::kRight;
  const LogAxis axis = makeAxis(result, layout::kTop, height - layout::kBottom);

  unsigned runs = 0;
  for (const PlannerSummary& s : result.planners) runs = std::max(runs, s.runs);
  const std::string title = !style.title.empty()
                                ? style.title
                                : result.problem + ": " + std::to_string(runs) +
                                      " runs per planner, time limit " + label(result.timeLimit) +
                                      " s, seed " + std::to_string(result.seed);

  Svg svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"";
  svg.px(width) << "\" height=\"";
  svg.px(height) << "\" viewBox=\"0 0 ";
  svg.px(width) << ' ';
  svg.px(height) << "\" font-family=\"sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  svg << "<text x=\"";
  svg.px(0.5 * width) << "\" y=\"24\" text-anchor=\"middle\" font-size=\"14\">"
                      << escapeMarkup(title) << "</text>\n";
  drawAxis(svg, axis, left, right);
  drawLimit(svg, axis, result.timeLimit, left, right);

  const double slot = (right - left) / n;
  const double boxWidth = std::min(layout::kMaxBoxWidth, layout::kBoxShare * slot);
  for (std::size_t i = 0; i < result.planners.size(); ++i)
    drawPlanner(svg, result.planners[i], axis, result.timeLimit, left + (i + 0.5) * slot, boxWidth);

  const char* const legend[] = {"box: quartiles (linear interpolation); whiskers: 1.5 IQR",
                                "o: outlier; x: unsolved run, counted at the time limit"};
  for (int line = 0; line < 2; ++line) {
    svg << "<text class=\"legend\" x=\"";
    svg.px(left) << "\" y=\"";
    svg.px(height - 26 + 14 * line)
        << "\" font-size=\"10\" fill=\"#555\">" << legend[line] << "</text>\n";
  }
  svg << "</svg>";
  return svg.str();
}

}  // namespace qmp::bench

namespace qmp::bench {

std::string boxPlotsSvg(const std::vector<BenchResult>& results, const BoxPlotStyle& style) {
  if (results.size() == 1) return boxPlotSvg(results[0], style);
  std::vector<std::string> panels;
  double width = 0.0, height = 0.0;
  std::vector<double> tops;
  for (const BenchResult& r : results) {
    const std::size_t n = std::max<std::size_t>(r.planners.size(), 1);
    const double w =
        style.width > 0.0
            ? style.width
            : std::max(layout::kMinWidth, layout::kLeft + layout::kRight + layout::kSlot * n);
    width = std::max(width, w);
    tops.push_back(height);
    height += style.height;
    std::string panel = boxPlotSvg(r, style);
    // Nested documents keep their own coordinates; only the offset changes.
    const std::string open = "<svg ";
    panel.replace(0, open.size(), "<svg y=\"" + std::to_string(tops.back()) + "\" ");
    panels.push_back(std::move(panel));
  }
  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << width
      << "\" height=\"" << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\">\n";
  for (const std::string& panel : panels) svg << panel << '\n';
  svg << "</svg>";
  return svg.str();
}

}  // namespace qmp::bench
