/// @file
/// @brief Scratch space that one const object keeps for each thread.
///
/// OMPL calls validity checkers and motion validators from several threads
/// at once (its parallel planners share one SpaceInformation), so a const
/// query cannot write a member. PerThread<T> gives each calling thread its
/// own T for one owner object:
///
/// - The values live in a cache of the calling thread (thread_local), keyed
///   by the owner's id, which is unique for the life of the process (a copy
///   gets a new one). So a lookup takes no lock, and a thread only ever
///   touches its own values.
/// - A thread's first query on an owner builds its value with the factory
///   (which may run on several threads at once, so it must only read what it
///   captures); later queries allocate nothing.
/// - A value lives until its thread ends, or until its owner is gone and the
///   thread next builds a value for some owner (expired entries are dropped
///   then). So a value must own whatever it needs (shared_ptr, not a raw
///   pointer into its owner).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <utility>

namespace qmp::collision {

namespace detail {
/// A process-wide unique, non-zero owner id.
std::uint64_t newOwnerId();
/// The calling thread's value for `owner`, or null.
void* findThreadValue(std::uint64_t owner) noexcept;
/// Stores `value` for `owner` in the calling thread's cache (dropping the
/// entries whose `alive` token has expired) and returns it.
void* addThreadValue(std::uint64_t owner, std::weak_ptr<const void> alive,
                     std::shared_ptr<void> value);
}  // namespace detail

template <class T>
class PerThread {
 public:
  using Factory = std::function<T()>;

  explicit PerThread(Factory make)
      : make_(std::move(make)), id_(detail::newOwnerId()), alive_(std::make_shared<char>()) {}
  /// A copy (and a move, which copies) has the same factory and values of
  /// its own.
  PerThread(const PerThread& other) : PerThread(other.make_) {}
  /// Takes the other's factory; this object's old values expire.
  PerThread& operator=(const PerThread& other) {
    if (this != &other) {
      make_ = other.make_;
      id_ = detail::newOwnerId();
      alive_ = std::make_shared<char>();
    }
    return *this;
  }
  ~PerThread() = default;

  /// The calling thread's value (built on its first call).
  T& local() const {
    void* p = detail::findThreadValue(id_);
    if (p == nullptr) p = detail::addThreadValue(id_, alive_, std::make_shared<T>(make_()));
    return *static_cast<T*>(p);
  }

 private:
  Factory make_;
  std::uint64_t id_;
  std::shared_ptr<const void> alive_;  ///< expires with the owner
};

}  // namespace qmp::collision
