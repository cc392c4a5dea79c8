#include "qmp/collision/per_thread.h"

#include <memory>
#include <vector>

#include <gtest/gtest.h>

namespace qc = qmp::collision;

namespace {

qc::PerThread<int> counter() {
  return qc::PerThread<int>([] { return 0; });
}

}  // namespace

// A value lives as long as its owner: other owners' first queries (which
// tidy the thread's cache) must not drop it, nor free it while it is in use.
TEST(PerThread, KeepsALiveOwnersValueWhileOtherOwnersAddTheirs) {
  const qc::PerThread<int> first = counter();
  int* value = &first.local();
  *value = 41;
  std::vector<std::unique_ptr<qc::PerThread<int>>> others;
  for (int i = 0; i < 8; ++i) {
    others.push_back(std::make_unique<qc::PerThread<int>>(counter()));
    others.back()->local() = i;
    EXPECT_EQ(&first.local(), value) << "after " << i + 1 << " other owners";
  }
  EXPECT_EQ(first.local(), 41);
  for (int i = 0; i < 8; ++i) EXPECT_EQ(others[static_cast<std::size_t>(i)]->local(), i);
}

TEST(PerThread, DropsTheValuesOfOwnersThatAreGone) {
  std::weak_ptr<int> watched;
  {
    const qc::PerThread<std::shared_ptr<int>> gone(
        [] { return std::make_shared<int>(7); });
    watched = gone.local();
  }
  EXPECT_FALSE(watched.expired());  // kept until the thread tidies its cache
  const qc::PerThread<int> next = counter();
  next.local() = 1;
  EXPECT_TRUE(watched.expired());
}
