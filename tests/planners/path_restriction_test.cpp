// The restriction search of a level over its lower path (private to
// planners/, so its header is included from src/): R^1 < R^2, the fibre
// being y, the lower path p_1 the segment x = 0.1 .. 0.9.
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/RandomNumbers.h>

#include "../../src/planners/path_restriction.h"

namespace ob = ompl::base;
using qmp::planners::PathRestriction;

namespace {

double coord(const ob::State* s, unsigned i) {
  return s->as<ob::RealVectorStateSpace::StateType>()->values[i];
}

ob::SpaceInformationPtr realSpace(unsigned n, std::function<bool(const ob::State*)> valid) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(
      [si = si.get(), valid](const ob::State* s) { return si->satisfiesBounds(s) && valid(s); });
  si->setStateValidityCheckingResolution(0.005);
  si->setup();
  return si;
}

class RestrictionFixture {
 public:
  explicit RestrictionFixture(std::function<bool(const ob::State*)> valid)
      : lower_(realSpace(1, [](const ob::State*) { return true; })),
        upper_(realSpace(2, std::move(valid))),
        quotient_(upper_->getStateSpace(), lower_->getStateSpace()),
        start_(upper_->getStateSpace()),
        goal_(upper_->getStateSpace()) {
    rng_.setLocalSeed(11);
    restriction_ = std::make_unique<PathRestriction>(upper_, lower_, quotient_, rng_);
    start_ = std::vector<double>{0.1, 0.1};
    goal_ = std::vector<double>{0.9, 0.9};
  }

  PathRestriction& restriction() { return *restriction_; }
  const ob::SpaceInformationPtr& upper() const { return upper_; }
  const ob::State* start() const { return start_.get(); }
  const ob::State* goal() const { return goal_.get(); }
  PathRestriction::BaseAt baseAt() const {
    return [](double s, ob::State* base) {
      base->as<ob::RealVectorStateSpace::StateType>()->values[0] = 0.1 + 0.8 * s;
    };
  }

 private:
  ompl::RNG rng_;
  ob::SpaceInformationPtr lower_, upper_;
  qmp::spaces::QuotientSpace quotient_;
  ob::ScopedState<> start_, goal_;
  std::unique_ptr<PathRestriction> restriction_;
};

}  // namespace

TEST(PathRestriction, RebaseKeepsBothTreesAndRestartsTheCountsWhileResetAndClearDropThem) {
  // A full wall at y = 0.5: the trees grow on either side and never meet.
  RestrictionFixture f([](const ob::State* s) { return std::abs(coord(s, 1) - 0.5) > 0.02; });
  PathRestriction& r = f.restriction();
  r.reset(f.start(), f.goal());
  for (int i = 0; i < 300; ++i) ASSERT_FALSE(r.iterate(f.baseAt(), 0.05, 0.05));
  const std::size_t grown = r.nodes();
  ASSERT_GT(grown, 20u);
  ASSERT_EQ(r.iterations(), 300u);
  ASSERT_GT(r.work(), 0.0);
  ASSERT_GT(r.startReach(), 0.0);

  r.rebase();
  EXPECT_EQ(r.nodes(), grown);
  EXPECT_EQ(r.iterations(), 0u);
  EXPECT_EQ(r.work(), 0.0);
  EXPECT_EQ(r.startReach(), 0.0);
  EXPECT_EQ(r.goalReach(), 1.0);
  for (int i = 0; i < 50; ++i) r.iterate(f.baseAt(), 0.05, 0.05);
  EXPECT_GT(r.nodes(), grown) << "the kept trees go on growing";

  r.reset(f.start(), f.goal());
  EXPECT_EQ(r.nodes(), 2u);
  EXPECT_EQ(r.iterations(), 0u);

  r.clear();  // a new query: no trees until the next reset
  EXPECT_FALSE(r.active());
  EXPECT_EQ(r.nodes(), 0u);
}

TEST(PathRestriction, ExactOrApproximateNearestNodesJoinTheTreesWithStepsOfAtMostTheRange) {
  // Free space: with exact or approximate nearest nodes, the trees meet,
  // and the section runs from start to goal in steps of at most the range
  // (0.05 of the extent, sqrt 2).
  for (const double approximateNN : {0.0, 0.5, 1.0}) {
    const std::string name = "approximate: " + std::to_string(approximateNN);
    RestrictionFixture f([](const ob::State*) { return true; });
    PathRestriction& r = f.restriction();
    r.reset(f.start(), f.goal());
    const double range = 0.05 * f.upper()->getMaximumExtent();
    bool connected = false;
    for (int i = 0; i < 400 && !connected; ++i) {
      connected = r.iterate(f.baseAt(), 0.0, range, approximateNN);
    }
    ASSERT_TRUE(connected) << name;
    std::vector<const ob::State*> states;
    std::vector<double> s;
    r.solution(states, s);
    ASSERT_EQ(states.size(), s.size());
    states.insert(states.begin(), f.start());
    states.push_back(f.goal());
    // At least the straight line's length in steps of at most the range.
    EXPECT_GE(states.size(), 2 + static_cast<std::size_t>(std::floor(std::sqrt(1.28) / range)))
        << name;
    for (std::size_t i = 0; i + 1 < states.size(); ++i) {
      EXPECT_LE(f.upper()->distance(states[i], states[i + 1]), range + 1e-9)
          << name << ", step " << i;
    }
  }
}
