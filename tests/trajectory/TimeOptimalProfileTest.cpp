// The time-optimal 1-D motion to rest against numeric integration of its own velocity and
// acceleration, its limits, and an independent time: a fine-step simulation of the bang-bang rule
// (full acceleration towards the target until braking at the limit just stops there, within the
// speed limits), which it must not be slower than.

#include "kinonav/trajectory/TimeOptimalProfile.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

using namespace kinonav;

namespace {
/// Time the bang-bang rule takes from (0, v0) to rest at D with speeds in [-vNeg, vPos], |a| <= A,
/// simulated every dt.
double simulatedMinimumTime(double D, double v0, double vPos, double vNeg, double A, double dt) {
  double x = 0.0, v = v0, t = 0.0;
  while (t < 100.0) {
    if (std::fabs(D - x) < 1e-4 && std::fabs(v) < 1e-3) return t;
    const double stopAt = x + v * std::fabs(v) / (2.0 * A);  // where braking at the limit ends
    const bool towards = (D - x) * v > 0.0;
    double a;
    if (towards && std::fabs(D - stopAt) <= std::fabs(v) * dt) {
      a = -v * std::fabs(v) / (2.0 * (D - x));  // on the braking curve: the exact deceleration
      a = std::clamp(a, -A, A);
    } else {
      a = D > stopAt ? A : -A;
    }
    const double next = std::clamp(v + a * dt, -vNeg, vPos);  // no faster than the limits
    x += 0.5 * (v + next) * dt;
    v = next;
    t += dt;
  }
  return t;
}
}  // namespace

TEST(TimeOptimalProfile, ReachesRestAtTheDistanceWithinTheLimitsInMinimumTime) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> dist(-3.0, 3.0), vel(-0.7, 0.7), lim(0.1, 0.8), acc(0.15, 1.5);
  for (int trial = 0; trial < 150; ++trial) {
    const double D = dist(rng), vPos = lim(rng), vNeg = lim(rng), A = acc(rng);
    const double v0 = std::clamp(vel(rng), -vNeg, vPos);
    const TimeOptimalProfile p(D, v0, vPos, vNeg, A);
    ASSERT_TRUE(p.drivable()) << trial;
    const int n = 4000;
    const double dt = p.total() / n;
    double x = 0.0, v = 0.0, a = 0.0, prevV = 0.0, prevA = 0.0, integrated = 0.0, integratedV = v0;
    p.at(0.0, x, prevV, prevA);
    EXPECT_NEAR(x, 0.0, 1e-12);
    EXPECT_NEAR(prevV, v0, 1e-12);
    for (int k = 1; k <= n; ++k) {
      p.at(k * dt, x, v, a);
      integrated += 0.5 * (v + prevV) * dt;
      integratedV += 0.5 * (a + prevA) * dt;
      EXPECT_LE(v, vPos + 1e-9);
      EXPECT_GE(v, -vNeg - 1e-9);
      EXPECT_LE(std::fabs(a), A + 1e-12);
      EXPECT_NEAR(integrated, x, 2e-3 * std::max(1.0, std::fabs(D))) << trial << " k " << k;
      EXPECT_NEAR(integratedV, v, 3.0 * A * dt + 1e-9) << trial << " k " << k;  // a jumps at most thrice
      prevV = v;
      prevA = a;
    }
    EXPECT_NEAR(x, D, 1e-9) << trial;
    EXPECT_NEAR(v, 0.0, 1e-9) << trial;
    // No slower than the simulated rule (whose end tolerance of 0.1 mm is reached up to 0.03 s
    // early; its chattering on the braking curve only makes it slower).
    EXPECT_LE(p.total(), simulatedMinimumTime(D, v0, vPos, vNeg, A, 1e-4) + 0.03) << trial;
  }
}

TEST(TimeOptimalProfile, CannotMoveAWayWithoutSpeedOrAcceleration) {
  EXPECT_FALSE(TimeOptimalProfile(-0.5, 0.0, 0.5, 0.0, 1.0).drivable());  // no backward speed
  EXPECT_TRUE(TimeOptimalProfile(0.5, 0.0, 0.5, 0.0, 1.0).drivable());
  EXPECT_FALSE(TimeOptimalProfile(0.5, 0.0, 0.5, 0.5, 0.0).drivable());  // no acceleration
  EXPECT_TRUE(TimeOptimalProfile(0.0, 0.0, 0.5, 0.5, 0.0).drivable());   // nothing to do
}
