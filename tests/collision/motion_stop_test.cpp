// The stop of DisplacementMotionValidator (spaces::MotionStop): a long
// motion stops within MotionStop::kPollInterval checks of a stop request,
// counted by a checker that counts its calls.
#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "qmp/collision/motion_validator.h"
#include "qmp/spaces/motion_stop.h"

namespace {

namespace ob = ompl::base;
using qmp::collision::DisplacementMotionValidator;
using qmp::spaces::MotionStop;
using qmp::spaces::StopScope;

constexpr double kLength = 5e4;      // metres along the line
constexpr double kResolution = 0.1;  // so a motion end to end has 500,000 steps
constexpr unsigned kSteps = 500'000;
constexpr unsigned kPoll = MotionStop::kPollInterval;

/// A free line whose checker counts its calls, with the validator under test.
struct CountedLine {
  std::shared_ptr<std::atomic<std::size_t>> checks = std::make_shared<std::atomic<std::size_t>>(0);
  ob::SpaceInformationPtr si;
  std::shared_ptr<DisplacementMotionValidator> mv;
  ob::ScopedState<> a, b;

  CountedLine()
      : si(makeSi()), mv(makeValidator(si)), a(si->getStateSpace()), b(si->getStateSpace()) {
    a[0] = 0.0;
    b[0] = kLength;
  }
  std::size_t count() const { return checks->load(); }

 private:
  ob::SpaceInformationPtr makeSi() {
    auto space = std::make_shared<ob::RealVectorStateSpace>(1);
    space->setBounds(0.0, kLength);
    auto info = std::make_shared<ob::SpaceInformation>(space);
    info->setStateValidityChecker([c = checks](const ob::State*) {
      c->fetch_add(1);
      return true;
    });
    return info;
  }
  static std::shared_ptr<DisplacementMotionValidator> makeValidator(
      const ob::SpaceInformationPtr& info) {
    auto euclidean = [space = info->getStateSpace()](const ob::State* x, const ob::State* y) {
      return space->distance(x, y);
    };
    auto v = std::make_shared<DisplacementMotionValidator>(info, euclidean, kResolution);
    info->setMotionValidator(v);
    info->setup();
    return v;
  }
};

TEST(MotionStop, WithoutAStopALongMotionChecksEveryStep) {
  CountedLine line;
  ASSERT_EQ(line.mv->steps(line.a.get(), line.b.get()), kSteps);
  EXPECT_TRUE(line.mv->checkMotion(line.a.get(), line.b.get()));
  EXPECT_EQ(line.count(), kSteps);  // s2 and the kSteps - 1 states between
  std::pair<ob::State*, double> lastValid{nullptr, 0.0};
  EXPECT_TRUE(line.mv->checkMotion(line.a.get(), line.b.get(), lastValid));
  EXPECT_EQ(line.count(), 2 * kSteps);
}

TEST(MotionStop, AStopAlreadyRequestedEndsALongMotionBeforeItsFirstCheck) {
  CountedLine line;
  const StopScope scope({line.si}, [] { return true; });
  ASSERT_EQ(scope.size(), 1u);
  EXPECT_FALSE(line.mv->checkMotion(line.a.get(), line.b.get()));
  EXPECT_EQ(line.count(), 0u);
  ob::ScopedState<> last(line.si);
  last[0] = -1.0;
  std::pair<ob::State*, double> lastValid{last.get(), -1.0};
  EXPECT_FALSE(line.mv->checkMotion(line.a.get(), line.b.get(), lastValid));
  EXPECT_EQ(line.count(), 0u);
  EXPECT_EQ(lastValid.second, 0.0);  // valid up to the start, the one state known
  EXPECT_EQ(last[0], 0.0);
  EXPECT_EQ(line.mv->getInvalidMotionCount(), 2u);
}

TEST(MotionStop, AStopRequestedDuringAMotionEndsItWithinOnePollInterval) {
  for (const unsigned pollsBeforeStop : {1u, 3u, 40u}) {
    CountedLine line;
    std::atomic<unsigned> polls{0};
    const StopScope scope(
        {line.si}, [&polls, pollsBeforeStop] { return polls.fetch_add(1) + 1 > pollsBeforeStop; });
    EXPECT_FALSE(line.mv->checkMotion(line.a.get(), line.b.get()));
    EXPECT_EQ(polls.load(), pollsBeforeStop + 1);
    EXPECT_LE(line.count(), static_cast<std::size_t>(pollsBeforeStop) * kPoll);
    EXPECT_GE(line.count(), static_cast<std::size_t>(pollsBeforeStop - 1) * kPoll);

    // The forward form reports the last state it checked.
    polls = 0;
    const std::size_t before = line.count();
    ob::ScopedState<> last(line.si);
    std::pair<ob::State*, double> lastValid{last.get(), -1.0};
    EXPECT_FALSE(line.mv->checkMotion(line.a.get(), line.b.get(), lastValid));
    const std::size_t checked = line.count() - before;
    EXPECT_EQ(checked, static_cast<std::size_t>(pollsBeforeStop) * kPoll);
    EXPECT_DOUBLE_EQ(lastValid.second, static_cast<double>(checked) / kSteps);
    EXPECT_NEAR(last[0], lastValid.second * kLength, 1e-9);
  }
}

TEST(MotionStop, AShortMotionNeverLooksAtTheStop) {
  CountedLine line;
  const StopScope scope({line.si}, [] { return true; });
  ob::ScopedState<> near(line.si);
  near[0] = kResolution * (kPoll - 0.5);  // kPoll steps
  const std::size_t polls = line.mv->motionStop().polls();
  EXPECT_TRUE(line.mv->checkMotion(line.a.get(), near.get()));
  EXPECT_EQ(line.count(), kPoll);
  EXPECT_EQ(line.mv->motionStop().polls(), polls);
}

TEST(MotionStop, AnyArmedConditionStopsAndDisarmingRestoresFullChecks) {
  CountedLine line;
  std::atomic<bool> stop{false};
  const StopScope never({line.si}, [] { return false; });
  {
    const StopScope maybe({line.si}, [&stop] { return stop.load(); });
    EXPECT_EQ(line.mv->motionStop().armed(), 2u);
    stop = true;
    EXPECT_FALSE(line.mv->checkMotion(line.a.get(), line.b.get()));
    EXPECT_EQ(line.count(), 0u);
  }
  EXPECT_EQ(line.mv->motionStop().armed(), 1u);
  EXPECT_TRUE(line.mv->checkMotion(line.a.get(), line.b.get()));
  EXPECT_EQ(line.count(), kSteps);
}

TEST(MotionStop, AScopeArmsEachStopOnceAndNothingBeyondTheSlots) {
  CountedLine line;
  const StopScope twice({line.si, line.si, nullptr}, [] { return false; });
  EXPECT_EQ(twice.size(), 1u);
  std::vector<std::unique_ptr<StopScope>> scopes;
  for (std::size_t i = 1; i < MotionStop::kSlots; ++i)
    scopes.push_back(std::make_unique<StopScope>(&line.mv->motionStop(), [] { return false; }));
  EXPECT_EQ(line.mv->motionStop().armed(), MotionStop::kSlots);
  const StopScope full({line.si}, [] { return true; });
  EXPECT_EQ(full.size(), 0u);  // no slot left: it arms nothing
  EXPECT_TRUE(line.mv->checkMotion(line.a.get(), line.b.get()));
  const StopScope empty({line.si}, nullptr);
  EXPECT_EQ(empty.size(), 0u);
}

TEST(MotionStop, OnlyStoppableValidatorsHaveOne) {
  CountedLine line;
  EXPECT_EQ(qmp::spaces::motionStopOf(*line.si), &line.mv->motionStop());
  auto plain = std::make_shared<ob::SpaceInformation>(line.si->getStateSpace());
  plain->setMotionValidator(std::make_shared<ob::DiscreteMotionValidator>(plain));
  EXPECT_EQ(qmp::spaces::motionStopOf(*plain), nullptr);
  const StopScope scope({plain}, [] { return true; });
  EXPECT_EQ(scope.size(), 0u);
}

TEST(MotionStop, ScopesComeAndGoWhileOtherThreadsCheck) {
  CountedLine line;
  std::atomic<bool> done{false};
  std::atomic<int> wrong{0};
  std::vector<std::thread> checkers;
  for (int t = 0; t < 3; ++t)
    checkers.emplace_back([&] {
      ob::ScopedState<> s1(line.si), s2(line.si);
      s1[0] = 0.0;
      s2[0] = kLength / 50.0;  // 10,000 steps: about 150 polls a motion
      while (!done) {
        // Only "never" conditions are armed below: no motion may stop.
        if (!line.mv->checkMotion(s1.get(), s2.get())) ++wrong;
      }
    });
  for (int i = 0; i < 2000; ++i) {
    const StopScope a({line.si}, [] { return false; });
    const StopScope b(&line.mv->motionStop(), [] { return false; });
  }
  done = true;
  for (std::thread& t : checkers) t.join();
  EXPECT_EQ(wrong.load(), 0);
  EXPECT_EQ(line.mv->motionStop().armed(), 0u);
}

}  // namespace
