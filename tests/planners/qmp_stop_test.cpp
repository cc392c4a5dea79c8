// QMP arms the motion stop (spaces/motion_stop.h) of every level with its
// termination condition: a long motion check ends when the condition holds,
// not at its end. Counted in sub-steps of a validator whose every motion
// has a million of them.
#include <atomic>
#include <memory>

#include <gtest/gtest.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>

#include "qmp/spaces/motion_stop.h"
#include "qmp_test_util.h"

namespace {

namespace ob = ompl::base;
using qmp::planners::QMP;
using qmp::spaces::MotionStop;

/// Every motion takes kSteps sub-steps, looking at its stop as
/// DisplacementMotionValidator does.
class SlowValidator : public ob::MotionValidator, public qmp::spaces::StoppableChecks {
 public:
  static constexpr unsigned kSteps = 1'000'000;

  explicit SlowValidator(const ob::SpaceInformationPtr& si) : ob::MotionValidator(si) {}

  MotionStop& motionStop() const override { return *stop_; }
  std::size_t subSteps() const { return subSteps_.load(); }

  bool checkMotion(const ob::State*, const ob::State* s2) const override {
    for (unsigned i = 0; i < kSteps; ++i) {
      if (i % MotionStop::kPollInterval == 0 && stop_->requested()) return false;
      subSteps_.fetch_add(1, std::memory_order_relaxed);
    }
    return si_->isValid(s2);
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      lastValid.second = 0.0;
      if (lastValid.first != nullptr) si_->copyState(lastValid.first, s1);
    }
    return ok;
  }

 private:
  const std::unique_ptr<MotionStop> stop_ = std::make_unique<MotionStop>();
  mutable std::atomic<std::size_t> subSteps_{0};
};

TEST(QMPStop, ALongMotionCheckEndsWithinOnePollIntervalOfTheTerminationCondition) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto si = qmp_test::realLevel(2, [](const ob::State*) { return true; });
  auto validator = std::make_shared<SlowValidator>(si);
  si->setMotionValidator(validator);
  QMP planner({si});
  planner.setSeed(1);
  planner.setProblemDefinition(qmp_test::problem(si, {0.1, 0.1}, {0.9, 0.9}));
  constexpr std::size_t kBudget = 5000;  // sub-steps before the condition holds
  const ob::PlannerTerminationCondition ptc(
      [&validator] { return validator->subSteps() >= kBudget; });
  const ob::PlannerStatus status = planner.solve(ptc);
  EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
  // Without the stop the first motion alone would take a million.
  EXPECT_GE(validator->subSteps(), kBudget);
  EXPECT_LE(validator->subSteps(), kBudget + MotionStop::kPollInterval);
  EXPECT_EQ(validator->motionStop().armed(), 0u);  // disarmed once solve() returns
}

TEST(QMPStop, TheStopIsArmedOnEveryLevelOnlyWhileSolving) {
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  auto levels = qmp_test::hypercube(3);
  std::vector<std::shared_ptr<SlowValidator>> validators;
  for (auto& si : levels) {
    validators.push_back(std::make_shared<SlowValidator>(si));
    si->setMotionValidator(validators.back());
  }
  QMP planner(levels);
  planner.setProblemDefinition(qmp_test::problem(levels.back(), {0, 0, 0}, {1, 1, 1}));
  std::size_t armedSeen = 0;
  const ob::PlannerTerminationCondition ptc([&] {
    for (const auto& v : validators) armedSeen += v->motionStop().armed();
    return true;  // stops at the first look
  });
  planner.solve(ptc);
  EXPECT_GT(armedSeen, 0u);
  for (const auto& v : validators) EXPECT_EQ(v->motionStop().armed(), 0u);
}

}  // namespace
