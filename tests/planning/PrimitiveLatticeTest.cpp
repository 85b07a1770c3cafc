// The primitive lattices of eq. 6 against a brute-force enumeration of the same rule.

#include "kinonav/planning/PrimitiveLattice.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <vector>

namespace kinonav {
namespace {

TEST(PrimitiveLattice, AxisHasMuStepsPerSideOfZero) {
  double step = 0.0;
  const std::vector<double> axis = latticeAxis(-1.0, 0.5, 2, step);
  EXPECT_EQ(axis, (std::vector<double>{-1.0, -0.5, 0.0, 0.25, 0.5}));
  EXPECT_DOUBLE_EQ(step, 0.5);  // the larger side's
  const std::vector<double> shifted = latticeAxis(1.0, 2.0, 1, step);  // 0 outside: evenly from lo to hi
  EXPECT_EQ(shifted, (std::vector<double>{1.0, 1.5, 2.0}));
  EXPECT_DOUBLE_EQ(step, 0.5);
  EXPECT_EQ(latticeAxis(0.0, 0.0, 3, step), (std::vector<double>{0.0}));  // zero width collapses
}

TEST(PrimitiveLattice, BoxLatticeIsEveryCombinationOnce) {
  for (unsigned int n = 1; n <= 3; ++n)
    for (unsigned int mu = 1; mu <= 3; ++mu) {
      std::vector<double> low(n), high(n), step;
      for (unsigned int i = 0; i < n; ++i) low[i] = -1.0 - i, high[i] = 1.0 + 0.5 * i;
      const std::vector<double> box = boxLattice(low, high, mu, step);
      std::size_t expected = 1;
      for (unsigned int i = 0; i < n; ++i) expected *= 2 * mu + 1;
      ASSERT_EQ(box.size(), expected * n);
      ASSERT_EQ(step.size(), n);
      // Brute force: each control is a tuple of lo k / mu, 0, hi k / mu values, all distinct.
      std::set<std::vector<double>> seen;
      for (std::size_t p = 0; p < box.size(); p += n) {
        const std::vector<double> u(box.begin() + p, box.begin() + p + n);
        for (unsigned int i = 0; i < n; ++i) {
          bool onAxis = u[i] == 0.0;
          for (unsigned int k = 1; k <= mu; ++k) onAxis = onAxis || u[i] == low[i] * k / mu || u[i] == high[i] * k / mu;
          EXPECT_TRUE(onAxis) << "n " << n << " mu " << mu << " axis " << i << " value " << u[i];
        }
        EXPECT_TRUE(seen.insert(u).second);
        if (p == 0) {
          EXPECT_EQ(u, low);  // the first axis varies fastest, from the low corner
        }
      }
      for (unsigned int i = 0; i < n; ++i) EXPECT_DOUBLE_EQ(step[i], std::max(-low[i], high[i]) / mu);
    }
}

}  // namespace
}  // namespace kinonav
