/// @file
/// @brief RAII ownership of OMPL states.
///
/// OMPL hands out raw `State*` from `allocState` that must be returned with
/// `freeState`. OwnedState pairs the two so that no code in qmp calls either
/// by hand. The space must outlive the state (levels own their spaces).
#pragma once

#include <memory>

#include <ompl/base/StateSpace.h>

namespace qmp::spaces {

/// Frees a state through the space that allocated it.
struct StateDeleter {
  const ompl::base::StateSpace* space{nullptr};
  void operator()(ompl::base::State* s) const {
    if (space != nullptr && s != nullptr) space->freeState(s);
  }
};

/// A move-only owner of one OMPL state.
class OwnedState {
 public:
  OwnedState() = default;
  explicit OwnedState(const ompl::base::StateSpace& space)
      : state_(space.allocState(), StateDeleter{&space}) {}
  explicit OwnedState(const ompl::base::StateSpacePtr& space) : OwnedState(*space) {}

  ompl::base::State* get() { return state_.get(); }
  const ompl::base::State* get() const { return state_.get(); }
  explicit operator bool() const { return static_cast<bool>(state_); }

  template <typename T>
  T* as() {
    return state_->as<T>();
  }
  template <typename T>
  const T* as() const {
    return state_->as<T>();
  }

 private:
  std::unique_ptr<ompl::base::State, StateDeleter> state_;
};

}  // namespace qmp::spaces
