#include "qmp/collision/per_thread.h"

#include <algorithm>
#include <atomic>
#include <vector>

namespace qmp::collision::detail {
namespace {

struct ThreadCache {
  std::uint64_t lastOwner{0};
  void* last{nullptr};
  // Parallel arrays: the ids are scanned, the rest is touched on a hit.
  std::vector<std::uint64_t> owners;
  std::vector<std::weak_ptr<const void>> alive;
  std::vector<std::shared_ptr<void>> values;
};

ThreadCache& cache() {
  thread_local ThreadCache c;
  return c;
}

}  // namespace

std::uint64_t newOwnerId() {
  static std::atomic<std::uint64_t> next{1};
  return next.fetch_add(1, std::memory_order_relaxed);
}

void* findThreadValue(std::uint64_t owner) noexcept {
  ThreadCache& c = cache();
  if (c.lastOwner == owner) return c.last;
  const auto it = std::find(c.owners.begin(), c.owners.end(), owner);
  if (it == c.owners.end()) return nullptr;
  c.lastOwner = owner;
  c.last = c.values[static_cast<std::size_t>(it - c.owners.begin())].get();
  return c.last;
}

void* addThreadValue(std::uint64_t owner, std::weak_ptr<const void> alive,
                     std::shared_ptr<void> value) {
  ThreadCache& c = cache();
  std::size_t kept = 0;
  for (std::size_t i = 0; i < c.owners.size(); ++i) {
    if (c.alive[i].expired()) continue;
    // Never a self-move: libstdc++ (GCC 12) empties a weak_ptr moved onto
    // itself, which would expire a live owner's entry and free its value
    // while the owner may still hold a reference to it.
    if (kept != i) {
      c.owners[kept] = c.owners[i];
      c.alive[kept] = std::move(c.alive[i]);
      c.values[kept] = std::move(c.values[i]);
    }
    ++kept;
  }
  c.owners.resize(kept);
  c.alive.resize(kept);
  c.values.resize(kept);
  c.owners.push_back(owner);
  c.alive.push_back(std::move(alive));
  c.values.push_back(std::move(value));
  c.lastOwner = owner;
  c.last = c.values.back().get();
  return c.last;
}

}  // namespace qmp::collision::detail
