#include "qmp/problem/process_start.h"

#include <chrono>

#include <gtest/gtest.h>

namespace {

using qmp::problem::processStart;
using qmp::problem::startTicksOf;

TEST(ProcessStart, TheStartTimeIsField22CountedAfterTheCommandName) {
  const std::string line =
      "21827 (cat) R 21824 21824 5578 0 -1 4194304 125 0 0 0 0 0 0 0 20 0 1 0 222686 3133440 413";
  EXPECT_EQ(startTicksOf(line), 222686u);
  // A name with spaces and parentheses does not shift the fields.
  const std::string odd =
      "7 (a ) b (c)) S 1 7 7 0 -1 4194304 125 0 0 0 0 0 0 0 20 0 1 0 99 3133440 413";
  EXPECT_EQ(startTicksOf(odd), 99u);
}

TEST(ProcessStart, ALineThatIsNotAStatLineGivesNothing) {
  EXPECT_FALSE(startTicksOf(""));
  EXPECT_FALSE(startTicksOf("no parenthesis here 1 2 3"));
  EXPECT_FALSE(startTicksOf("1 (x) R 1 2 3"));  // too few fields
  EXPECT_FALSE(
      startTicksOf("1 (x) R 1 1 1 0 -1 4194304 125 0 0 0 0 0 0 0 20 0 1 0 -5 3133440 413"));
}

TEST(ProcessStart, ThisProcessStartedBeforeNowAndNoLaterThanTheFallback) {
  const auto fallback = std::chrono::steady_clock::now();
  const auto start = processStart(fallback);
  EXPECT_LE(start, fallback + std::chrono::milliseconds(20));  // one clock tick of rounding
  EXPECT_GT(start, fallback - std::chrono::seconds(60));
}

}  // namespace
