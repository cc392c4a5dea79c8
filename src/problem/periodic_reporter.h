/// @file
/// @brief Calls a function about once a period on a thread of its own, for
/// progress reports during a long solve.
#pragma once

#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>

namespace qmp::problem::detail {

/// Calls `report(elapsed seconds)` once per period on its own thread until
/// destroyed; the destructor stops and joins it. Does nothing if `report` is empty.
class PeriodicReporter {
 public:
  explicit PeriodicReporter(std::function<void(double)> report,
                            std::chrono::milliseconds period = std::chrono::seconds(1))
      : report_(std::move(report)), period_(period) {
    if (report_) thread_ = std::thread([this] { loop(); });
  }
  ~PeriodicReporter() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    if (thread_.joinable()) thread_.join();
  }
  PeriodicReporter(const PeriodicReporter&) = delete;
  PeriodicReporter& operator=(const PeriodicReporter&) = delete;

 private:
  void loop() {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<std::mutex> lock(mutex_);
    while (!wake_.wait_for(lock, period_, [this] { return stop_; })) {
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
      report_(elapsed.count());
    }
  }

  std::function<void(double)> report_;
  std::chrono::milliseconds period_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_{false};
  std::thread thread_;
};

}  // namespace qmp::problem::detail
