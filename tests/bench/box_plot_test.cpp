#include "qmp/bench/box_plot.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace qb = qmp::bench;

namespace {

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

/// Every element closed in order, nothing after the root: enough XML for a
/// browser (the text holds no '<' or '>' outside tags, as escaped text does not).
bool tagsBalance(const std::string& svg) {
  std::vector<std::string> open;
  bool rootClosed = false;
  for (std::size_t at = svg.find('<'); at != std::string::npos; at = svg.find('<', at + 1)) {
    if (rootClosed) return false;
    const std::size_t end = svg.find('>', at);
    if (end == std::string::npos) return false;
    const std::string tag = svg.substr(at + 1, end - at - 1);
    if (tag.empty()) return false;
    if (tag.front() == '/') {
      if (open.empty() || open.back() != tag.substr(1)) return false;
      open.pop_back();
      rootClosed = open.empty();
    } else if (tag.back() != '/') {
      open.push_back(tag.substr(0, tag.find_first_of(" \n")));
    }
  }
  return rootClosed;
}

qb::PlannerSummary planner(const std::string& name, std::vector<double> times, unsigned solved) {
  qb::PlannerSummary s;
  s.name = name;
  s.runs = static_cast<unsigned>(times.size());
  s.solved = solved;
  s.times = std::move(times);
  return s;
}

qb::BenchResult twoPlanners() {
  qb::BenchResult r;
  r.problem = "builtin:planar-arm";
  r.timeLimit = 5.0;
  r.seed = 1;
  r.planners.push_back(planner("qmp", {0.3, 0.5, 0.4, 0.6}, 4));
  // Two runs unsolved, counted at the limit.
  r.planners.push_back(planner("rrt<connect>", {1.2, 5.0, 2.0, 5.0}, 2));
  return r;
}

}  // namespace

TEST(Quantile, InterpolatesLinearlyBetweenOrderStatisticsAsNumpyDoes) {
  const std::vector<double> four{4.0, 1.0, 3.0, 2.0};  // unsorted on purpose
  EXPECT_DOUBLE_EQ(qb::quantile(four, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(qb::quantile(four, 0.25), 1.75);
  EXPECT_DOUBLE_EQ(qb::quantile(four, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(qb::quantile(four, 0.75), 3.25);
  EXPECT_DOUBLE_EQ(qb::quantile(four, 1.0), 4.0);
  const std::vector<double> ten{1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_DOUBLE_EQ(qb::quantile(ten, 0.25), 3.25);
  EXPECT_DOUBLE_EQ(qb::quantile(ten, 0.75), 7.75);
  EXPECT_DOUBLE_EQ(qb::quantile({7.0}, 0.3), 7.0);
}

TEST(Quantile, RejectsNoValuesAndProbabilitiesOutsideZeroToOne) {
  EXPECT_THROW(qb::quantile({}, 0.5), std::invalid_argument);
  EXPECT_THROW(qb::quantile({1.0}, 1.5), std::invalid_argument);
  EXPECT_THROW(qb::quantile({1.0}, -0.1), std::invalid_argument);
}

TEST(BoxStats, PutsTheWhiskersAtTheLastValuesWithinOneAndAHalfIqr) {
  // q1 = 2, q3 = 4, IQR = 2: the fences are -1 and 7.
  const qb::BoxStats b = qb::boxStats({100.0, 1.0, 2.0, 3.0, 4.0});
  EXPECT_DOUBLE_EQ(b.q1, 2.0);
  EXPECT_DOUBLE_EQ(b.median, 3.0);
  EXPECT_DOUBLE_EQ(b.q3, 4.0);
  EXPECT_DOUBLE_EQ(b.whiskerLow, 1.0);
  EXPECT_DOUBLE_EQ(b.whiskerHigh, 4.0);
  EXPECT_EQ(b.outliers, std::vector<double>{100.0});
}

TEST(BoxStats, HasNoOutliersWhenAllValuesAreEqual) {
  const qb::BoxStats b = qb::boxStats({5.0, 5.0, 5.0});
  EXPECT_DOUBLE_EQ(b.whiskerLow, 5.0);
  EXPECT_DOUBLE_EQ(b.whiskerHigh, 5.0);
  EXPECT_TRUE(b.outliers.empty());
  EXPECT_THROW(qb::boxStats({}), std::invalid_argument);
}

TEST(BoxPlotSvg, IsOneSvgDocumentWithOneBoxPerPlannerAndTheirNames) {
  const std::string svg = qb::boxPlotSvg(twoPlanners());
  EXPECT_EQ(svg.rfind("<svg", 0), 0u) << svg.substr(0, 80);
  ASSERT_GE(svg.size(), 6u);
  EXPECT_EQ(svg.substr(svg.size() - 6), "</svg>");
  EXPECT_TRUE(tagsBalance(svg));
  EXPECT_EQ(count(svg, "class=\"box\""), 2u);
  EXPECT_EQ(count(svg, ">qmp</text>"), 1u);
  EXPECT_EQ(count(svg, ">rrt&lt;connect&gt;</text>"), 1u);  // escaped, not raw
  EXPECT_EQ(svg.find("rrt<connect>"), std::string::npos);
}

TEST(BoxPlotSvg, MarksEachUnsolvedRunAndWritesTheSolvedCountUnderTheBox) {
  const std::string svg = qb::boxPlotSvg(twoPlanners());
  EXPECT_EQ(count(svg, "class=\"unsolved\""), 2u);
  EXPECT_NE(svg.find(">4/4 solved</text>"), std::string::npos);
  EXPECT_NE(svg.find(">2/4 solved</text>"), std::string::npos);
  EXPECT_NE(svg.find("time limit 5 s"), std::string::npos);
}

TEST(BoxPlotSvg, SpansFromTheDecadeBelowTheFastestRunToJustAboveTheTimeLimit) {
  const std::string svg = qb::boxPlotSvg(twoPlanners());  // 0.3 s to 5 s
  EXPECT_NE(svg.find(">0.1</text>"), std::string::npos);
  EXPECT_NE(svg.find(">1</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">0.01</text>"), std::string::npos);
  EXPECT_EQ(svg.find(">10</text>"), std::string::npos);
}

TEST(BoxPlotSvg, DrawsNoBoxForAPlannerWithoutRunsButStillNamesIt) {
  qb::BenchResult r = twoPlanners();
  r.planners.push_back(planner("est", {}, 0));
  const std::string svg = qb::boxPlotSvg(r);
  EXPECT_TRUE(tagsBalance(svg));
  EXPECT_EQ(count(svg, "class=\"box\""), 2u);
  EXPECT_NE(svg.find(">est</text>"), std::string::npos);
  EXPECT_NE(svg.find(">0/0 solved</text>"), std::string::npos);
}
