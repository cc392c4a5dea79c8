/// @file
/// @brief Progress to stderr for long CLI runs, at most once a second
/// (`qmp plan` reports through problem::PlanRequest::progress).
#pragma once

#include <chrono>

namespace qmp::cli {

/// Says yes at most once per period, the first time one period after construction.
class Throttle {
 public:
  explicit Throttle(std::chrono::milliseconds period = std::chrono::seconds(1))
      : period_(period), last_(std::chrono::steady_clock::now()) {}

  bool ready() {
    const auto now = std::chrono::steady_clock::now();
    if (now - last_ < period_) return false;
    last_ = now;
    return true;
  }

 private:
  std::chrono::milliseconds period_;
  std::chrono::steady_clock::time_point last_;
};

}  // namespace qmp::cli
