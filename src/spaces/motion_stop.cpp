#include "qmp/spaces/motion_stop.h"

#include <algorithm>
#include <thread>

#include <ompl/base/MotionValidator.h>

namespace qmp::spaces {

namespace {

/// Counts a thread inside requested() for as long as it lives (also when a
/// condition throws), so that disarm() can wait for it.
class Reading {
 public:
  explicit Reading(std::atomic<unsigned>& readers) : readers_(readers) {
    readers_.fetch_add(1, std::memory_order_seq_cst);
  }
  ~Reading() { readers_.fetch_sub(1, std::memory_order_release); }
  Reading(const Reading&) = delete;
  Reading& operator=(const Reading&) = delete;

 private:
  std::atomic<unsigned>& readers_;
};

}  // namespace

bool MotionStop::requested() const {
  polls_.fetch_add(1, std::memory_order_relaxed);
  if (armed_.load(std::memory_order_acquire) == 0) return false;
  // The count goes up before the slots are read and disarm() clears a slot
  // before it reads the count (both sequentially consistent): either this
  // thread sees the slot empty, or disarm() sees this thread and waits.
  const Reading reading(readers_);
  for (const auto& slot : slots_) {
    const Condition* condition = slot.load(std::memory_order_seq_cst);
    if (condition != nullptr && (*condition)()) return true;
  }
  return false;
}

std::size_t MotionStop::arm(const Condition* condition) {
  for (std::size_t i = 0; i < kSlots; ++i) {
    const Condition* empty = nullptr;
    if (slots_[i].compare_exchange_strong(empty, condition, std::memory_order_seq_cst)) {
      armed_.fetch_add(1, std::memory_order_release);
      return i;
    }
  }
  return kSlots;
}

void MotionStop::disarm(std::size_t slot) {
  slots_[slot].store(nullptr, std::memory_order_seq_cst);
  armed_.fetch_sub(1, std::memory_order_release);
  while (readers_.load(std::memory_order_seq_cst) != 0) std::this_thread::yield();
}

MotionStop* motionStopOf(const ompl::base::SpaceInformation& si) {
  const auto* stoppable = dynamic_cast<const StoppableChecks*>(si.getMotionValidator().get());
  return stoppable != nullptr ? &stoppable->motionStop() : nullptr;
}

StopScope::StopScope(const std::vector<ompl::base::SpaceInformationPtr>& spaces,
                     Condition condition)
    : condition_(std::move(condition)) {
  if (!condition_) return;
  for (const auto& si : spaces)
    if (si) add(motionStopOf(*si));
}

StopScope::StopScope(MotionStop* stop, Condition condition) : condition_(std::move(condition)) {
  if (condition_) add(stop);
}

void StopScope::add(MotionStop* stop) {
  if (stop == nullptr) return;
  const auto same = [stop](const auto& armed) { return armed.first == stop; };
  if (std::any_of(armed_.begin(), armed_.end(), same)) return;
  const std::size_t slot = stop->arm(&condition_);
  if (slot < MotionStop::kSlots) armed_.emplace_back(stop, slot);
}

StopScope::~StopScope() {
  for (auto it = armed_.rbegin(); it != armed_.rend(); ++it) it->first->disarm(it->second);
}

}  // namespace qmp::spaces
