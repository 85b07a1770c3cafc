// The rest-to-rest trapezoid against numeric integration of its own speed and acceleration, its
// limits, and the closed-form minimum time of a bang-coast-bang motion.

#include "kinonav/trajectory/TrapezoidalProfile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace kinonav;

TEST(TrapezoidalProfile, IntegratesToTheDistanceWithinTheLimitsInMinimumTime) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> length(0.0, 4.0), speed(0.05, 1.0), accel(0.1, 2.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double l = trial % 10 == 0 ? 0.0 : length(rng), v = speed(rng), a = accel(rng);
    const TrapezoidalProfile p(l, v, a);
    // Minimum time: triangular below l = v^2 / a, else accelerate, cruise, decelerate.
    const double expected = l < v * v / a ? 2.0 * std::sqrt(l / a) : l / v + v / a;
    EXPECT_NEAR(p.total(), expected, 1e-9) << trial;
    const int n = 4000;
    const double dt = p.total() / n;
    double s = 0.0, sd = 0.0, sdd = 0.0, integrated = 0.0, integratedSpeed = 0.0, prevSd = 0.0, prevSdd = 0.0;
    p.at(0.0, s, prevSd, prevSdd);
    EXPECT_NEAR(s, 0.0, 1e-12);
    EXPECT_NEAR(prevSd, 0.0, 1e-12);
    for (int k = 1; k <= n; ++k) {
      p.at(k * dt, s, sd, sdd);
      integrated += 0.5 * (sd + prevSd) * dt;         // trapezoidal rule on the speed
      integratedSpeed += 0.5 * (sdd + prevSdd) * dt;  // and on the acceleration
      EXPECT_LE(sd, v + 1e-9);
      EXPECT_GE(sd, -1e-12);
      EXPECT_LE(std::fabs(sdd), a + 1e-12);
      EXPECT_NEAR(integrated, s, 1e-3 * std::max(1.0, l)) << trial << " k " << k;
      EXPECT_NEAR(integratedSpeed, sd, 3.0 * a * dt + 1e-9) << trial << " k " << k;  // sdd jumps at most thrice
      prevSd = sd;
      prevSdd = sdd;
    }
    EXPECT_DOUBLE_EQ(s, l);  // exactly the distance at the end, at rest
    EXPECT_NEAR(sd, 0.0, 1e-9);
    p.at(p.total() + 1.0, s, sd, sdd);  // after the end: held there
    EXPECT_DOUBLE_EQ(s, l);
  }
}
