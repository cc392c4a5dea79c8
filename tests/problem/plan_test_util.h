// What the problem layer's plan and query tests share: the default example,
// and waypoints compared coordinate by coordinate.
#pragma once

#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace qmp::test {

inline const std::string kDoubleL = std::string(QMP_SOURCE_DIR) + "/examples/double_l.yaml";

inline void expectNear(const std::vector<double>& a, const std::vector<double>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(a[i], b[i], 1e-9) << "coordinate " << i;
}

}  // namespace qmp::test
