// The 1-D move to rest in whole steps against its own kinematics (phases integrated in closed
// form), its limits and the continuous time-optimal profile it rounds.

#include "kinonav/planning/QuantizedRamp.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace kinonav {
namespace {

TEST(QuantizedRamp, CoversTheDistanceAndStopsWithinTheLimitsInWholeSteps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> D(-25.0, 25.0), F(-1.0, 1.0), A(0.1, 2.0), V(0.1, 1.5);
  const double steps[] = {0.05, 0.0667, 0.1};
  int solved = 0, justCannot = 0;
  for (int k = 0; k < 4000; ++k) {
    const double distance = k % 10 == 0 ? 0.01 * D(rng) : D(rng);
    const double vMax = V(rng), aMax = A(rng), v0 = F(rng) * vMax, step = steps[k % 3];
    std::vector<RampPhase> phases;
    const bool ok = quantizedRamp(distance, v0, vMax, aMax, step, phases);
    const double optimum = timeOptimalRampDuration(distance, v0, vMax, aMax);
    // It fails when the robot cannot brake within the distance, and (whole steps) may fail when
    // it can only just: braking takes more than the distance less two steps at v0.
    const double braking = v0 * distance > 0.0 ? v0 * v0 / (2.0 * aMax) : 0.0;
    const bool canStop = !(braking > std::fabs(distance) * (1.0 + 1e-9) + 1e-12);
    if (!canStop) {
      EXPECT_FALSE(ok) << k;
    }
    if (!ok) {
      if (canStop) {
        ++justCannot;
        EXPECT_GT(braking, std::fabs(distance) - 2.0 * std::fabs(v0) * step)
            << k << ": D " << distance << " v0 " << v0 << " vMax " << vMax << " aMax " << aMax << " step " << step;
      } else {
        EXPECT_TRUE(std::isinf(optimum));
      }
      continue;
    }
    ++solved;
    double x = 0.0, v = v0, t = 0.0;
    for (const RampPhase& p : phases) {
      const double n = p.duration / step;
      ASSERT_NEAR(n, std::round(n), 1e-9) << k;
      ASSERT_GE(p.duration, step - 1e-12);
      ASSERT_LE(std::fabs(p.acceleration), aMax * (1.0 + 1e-9)) << k;
      // |v| is largest at a phase's ends (affine).
      x += v * p.duration + 0.5 * p.acceleration * p.duration * p.duration;
      v += p.acceleration * p.duration;
      t += p.duration;
      ASSERT_LE(std::fabs(v), vMax * (1.0 + 1e-9)) << k;
    }
    EXPECT_NEAR(x, distance, 1e-9 * (1.0 + std::fabs(distance))) << k;
    EXPECT_NEAR(v, 0.0, 1e-9) << k;
    // Never faster than the time-optimal profile; at most 7 steps slower (each of the three
    // phases rounded up, plus the retries).
    EXPECT_GE(t, optimum - 1e-9) << k;
    EXPECT_LE(t, optimum + 7.0 * step) << k;
  }
  EXPECT_GT(solved, 3000);
  EXPECT_LT(justCannot, 40);
}

/// The reference for quantizedRamp's choice: all 140 roundings of the continuous optimum's phases
/// (the first up to 3 steps more, the braking 2 fewer to 2 more, the hold 3 fewer to 3 more) in
/// (i, j, m) order, each solved for, the first of the shortest that work kept.
bool allRoundings(double distance, double v0, double vMax, double aMax, double step, std::vector<RampPhase>& phases) {
  phases.clear();
  if (std::fabs(v0) > vMax * (1.0 + 1e-12)) return false;
  if (distance == 0.0 && v0 == 0.0) return true;
  const double s = distance > 0.0 || (distance == 0.0 && v0 > 0.0) ? 1.0 : -1.0;
  const double D = s * distance, w0 = s * v0;
  if (w0 > 0.0 && w0 * w0 / (2.0 * aMax) > D * (1.0 + 1e-9) + 1e-12) return false;
  // The continuous optimum (bang-coast-bang) and its phases in whole steps.
  const double peak0 = std::min(vMax, std::sqrt(std::max(0.0, aMax * D + 0.5 * w0 * w0)));
  const double t1 = std::fabs(peak0 - w0) / aMax, t3 = peak0 / aMax;
  const double t2 = peak0 > 0.0 ? std::max(0.0, (D - (2.0 * peak0 * peak0 - w0 * w0) / (2.0 * aMax)) / peak0) : 0.0;
  const double k1 = std::max(1.0, std::ceil(t1 / step - 1e-9)), k3 = std::max(1.0, std::ceil(t3 / step - 1e-9));
  const double k2 = t2 > 0.0 ? std::ceil(t2 / step - 1e-9) : 0.0;
  double bestTotal = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= 3; ++i)
    for (int j = -2; j <= 2; ++j)
      for (int m = -3; m <= 3; ++m) {
        if (k3 + j < 1.0 || k2 + m < 0.0) continue;
        const double T1 = (k1 + i) * step, T3 = (k3 + j) * step, T2 = (k2 + m) * step;
        const double total = T1 + T2 + T3;
        if (total >= bestTotal) continue;
        const double peak = (D - 0.5 * w0 * T1) / (0.5 * T1 + T2 + 0.5 * T3);
        if (!(peak >= 0.0) || peak > vMax * (1.0 + 1e-12)) continue;
        const double a1 = (peak - w0) / T1, a3 = -peak / T3;
        if (std::fabs(a1) > aMax * (1.0 + 1e-12) || std::fabs(a3) > aMax * (1.0 + 1e-12)) continue;
        bestTotal = total;
        phases = {{T1, s * a1}};
        if (T2 > 0.0) phases.push_back({T2, 0.0});
        phases.push_back({T3, s * a3});
      }
  return !phases.empty();
}

// quantizedRamp visits the roundings by their total and stops at the first total that works: the
// same phases, bit for bit, as trying all of them (the omni shots' plans are compared exactly
// across builds). Distances, speeds and steps as the shots use them, and near-stops.
TEST(QuantizedRamp, ChoosesThePhasesThatTryingAllRoundingsChooses) {
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> D(-25.0, 25.0), F(-1.0, 1.0), A(0.1, 2.0), V(0.1, 1.5);
  const double steps[] = {0.05, 0.0667, 0.1, 0.125};
  int solved = 0;
  for (int k = 0; k < 20000; ++k) {
    const double distance = k % 10 == 0 ? 0.01 * D(rng) : (k % 10 == 1 ? 0.3 * D(rng) : D(rng));
    const double vMax = V(rng), aMax = A(rng), step = steps[k % 4];
    // Every fifth a start near its braking distance (where the rounding needs the shorter phases).
    double v0 = F(rng) * vMax;
    if (k % 5 == 0 && distance != 0.0)
      v0 = std::copysign(std::min(vMax, std::sqrt(2.0 * aMax * std::fabs(distance)) * (0.9 + 0.1 * F(rng))), distance);
    std::vector<RampPhase> got, expected;
    const bool ok = quantizedRamp(distance, v0, vMax, aMax, step, got);
    ASSERT_EQ(ok, allRoundings(distance, v0, vMax, aMax, step, expected)) << k;
    ASSERT_EQ(got.size(), expected.size()) << k;
    for (std::size_t p = 0; p < got.size(); ++p) {
      EXPECT_EQ(got[p].duration, expected[p].duration) << k << " " << p;
      EXPECT_EQ(got[p].acceleration, expected[p].acceleration) << k << " " << p;
    }
    solved += ok;
  }
  EXPECT_GT(solved, 15000);
}

TEST(QuantizedRamp, TimeOptimalDurationMatchesTheTrapezoidAndTheTriangle) {
  // 20 m from rest at 0.75 m/s, 1 m/s^2: 0.75 s up, 0.75 s down, 25.9375 m... (20 - 0.5625) / 0.75 held.
  EXPECT_NEAR(timeOptimalRampDuration(20.0, 0.0, 0.75, 1.0), 1.5 + (20.0 - 0.5625) / 0.75, 1e-12);
  // pi / 2 of yaw at 0.7 rad/s, 0.52 rad/s^2: the triangle peaks at sqrt(0.52 pi / 2) = 0.904 > 0.7: trapezoid.
  EXPECT_NEAR(timeOptimalRampDuration(M_PI / 2, 0.0, 0.7, 0.52), 2.0 * 0.7 / 0.52 + (M_PI / 2 - 0.7 * 0.7 / 0.52) / 0.7,
              1e-12);
  // 0.2 m from rest: triangle, 2 sqrt(D / a).
  EXPECT_NEAR(timeOptimalRampDuration(0.2, 0.0, 0.75, 1.0), 2.0 * std::sqrt(0.2), 1e-12);
  // Moving away from the goal first has to come back.
  EXPECT_GT(timeOptimalRampDuration(1.0, -0.5, 0.75, 1.0), timeOptimalRampDuration(1.0, 0.0, 0.75, 1.0));
}

}  // namespace
}  // namespace kinonav

namespace kinonav {
namespace {

TEST(QuantizedRamp, KeptDurationsCoverANearbyDistanceWithinTheLimitsOrRefuse) {
  // rampWithDurations with the durations of quantizedRamp's move for D: for D itself the same
  // phases; for D' = D + a few per cent, the phases integrated in closed form cover D' and stop,
  // in those durations, within the limits, or it refuses exactly when the needed peak speed or
  // accelerations exceed them.
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> D(-3.0, 3.0), F(-1.0, 1.0), E(-0.05, 0.05);
  const double vMax = 0.7, aMax = 0.52, step = 0.05;
  int kept = 0;
  for (int k = 0; k < 2000; ++k) {
    const double distance = D(rng), v0 = 0.5 * F(rng) * vMax;
    std::vector<RampPhase> shape, same, phases;
    if (!quantizedRamp(distance, v0, vMax, aMax, step, shape)) continue;
    ASSERT_TRUE(rampWithDurations(distance, v0, shape, vMax, aMax, same)) << k;
    ASSERT_EQ(same.size(), shape.size());
    for (std::size_t i = 0; i < shape.size(); ++i) {
      EXPECT_EQ(same[i].duration, shape[i].duration);
      EXPECT_NEAR(same[i].acceleration, shape[i].acceleration, 1e-12);
    }
    const double other = distance * (1.0 + E(rng));
    const bool ok = rampWithDurations(other, v0, shape, vMax, aMax, phases);
    double x = 0.0, v = v0, peak = 0.0, aPeak = 0.0;
    // The needed profile in these durations, solved independently: x(T) = other, v(T) = 0.
    const double T1 = shape.front().duration, T3 = shape.back().duration;
    const double T2 = shape.size() == 3 ? shape[1].duration : 0.0;
    const double vp = (other - 0.5 * v0 * T1) / (0.5 * T1 + T2 + 0.5 * T3);
    const bool fits = std::fabs(vp) <= vMax * (1 + 1e-12) && std::fabs(vp - v0) / T1 <= aMax * (1 + 1e-12) &&
                      std::fabs(vp) / T3 <= aMax * (1 + 1e-12);
    EXPECT_EQ(ok, fits) << k;
    if (!ok) continue;
    ++kept;
    for (const RampPhase& p : phases) {
      x += v * p.duration + 0.5 * p.acceleration * p.duration * p.duration;
      v += p.acceleration * p.duration;
      peak = std::max(peak, std::fabs(v));
      aPeak = std::max(aPeak, std::fabs(p.acceleration));
    }
    EXPECT_NEAR(x, other, 1e-9) << k;
    EXPECT_NEAR(v, 0.0, 1e-12) << k;
    EXPECT_LE(peak, vMax * (1 + 1e-9));
    EXPECT_LE(aPeak, aMax * (1 + 1e-9));
  }
  EXPECT_GT(kept, 500);
}

}  // namespace
}  // namespace kinonav
