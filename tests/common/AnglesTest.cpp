// normalizeAngle against its definition (fmod into one turn, then into (-pi, pi]), bit for bit:
// the shortcut inside one turn must not change a value (the planners' results are compared
// exactly across builds).

#include "kinonav/common/Angles.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {
double byDefinition(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  if (a <= 0.0) a += 2.0 * M_PI;
  return a - M_PI;
}
}  // namespace

TEST(Angles, NormalizeAngleIsFmodIntoOneTurnBitForBit) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> near(-1.2 * M_PI, 1.2 * M_PI), wide(-40.0, 40.0);
  for (int k = 0; k < 200000; ++k) {
    const double a = k % 4 == 0 ? wide(rng) : near(rng);
    const double got = normalizeAngle(a), expected = byDefinition(a);
    ASSERT_EQ(got, expected) << a;
    ASSERT_GT(got, -M_PI);
    ASSERT_LE(got, M_PI);
  }
  // The edges of the turn and signed zeros.
  for (double a : {-M_PI, M_PI, 0.0, -0.0, std::nextafter(-M_PI, 0.0), std::nextafter(M_PI, 0.0),
                   std::nextafter(M_PI, 4.0), std::nextafter(-M_PI, -4.0), 3.0 * M_PI, -3.0 * M_PI}) {
    EXPECT_EQ(normalizeAngle(a), byDefinition(a)) << a;
    EXPECT_EQ(std::signbit(normalizeAngle(a)), std::signbit(byDefinition(a))) << a;
  }
  EXPECT_TRUE(std::isnan(normalizeAngle(NAN)));
}
