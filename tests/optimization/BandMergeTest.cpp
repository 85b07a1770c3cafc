#include "TebTestSupport.h"

#include "kinonav/optimization/BandMerge.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinonav::test {
namespace {

// The blend of a straight path (along x, offset d in y) walked at constant speed v: its peak
// lateral acceleration by second differences of y(t) on a fine grid, against the limit the merge
// length was chosen for. Random speeds, offsets and limits; the length must be tight too.
TEST(BandMerge, PeakLateralAccelerationOfTheBlendIsTheLimit) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> speedOf(0.05, 0.75), offsetOf(0.002, 0.3), accelerationOf(0.05, 1.0);
  for (int q = 0; q < 200; ++q) {
    const double v = speedOf(rng), d = offsetOf(rng), a = accelerationOf(rng);
    const double L = mergeLength(v, d, a, 0.0, 1e9);
    const double h = L / 2000.0;  // path step [m]
    std::vector<Eigen::Vector2d> path;
    for (int i = 0; i <= 2200; ++i) path.emplace_back(i * h, 0.0);
    const std::vector<double> w = mergeWeights(path, L);
    double peak = 0.0;
    const double dt = h / v;
    for (std::size_t i = 1; i + 1 < w.size(); ++i) peak = std::max(peak, std::fabs(d * (w[i + 1] - 2 * w[i] + w[i - 1]) / (dt * dt)));
    EXPECT_LE(peak, a * 1.01) << "v " << v << " d " << d << " a " << a << " L " << L;
    EXPECT_GE(peak, a * 0.97) << "v " << v << " d " << d << " a " << a << " L " << L;
  }
}

TEST(BandMerge, WeightsFadeFromOneToZeroAlongThePath) {
  // An L-shaped polyline: the distance is measured along it, not straight from its start.
  std::vector<Eigen::Vector2d> path;
  for (int i = 0; i <= 10; ++i) path.emplace_back(0.1 * i, 0.0);
  for (int i = 1; i <= 10; ++i) path.emplace_back(1.0, 0.1 * i);
  const std::vector<double> w = mergeWeights(path, 1.5);
  ASSERT_EQ(w.size(), path.size());
  EXPECT_DOUBLE_EQ(w.front(), 1.0);
  for (std::size_t i = 1; i < w.size(); ++i) EXPECT_LE(w[i], w[i - 1]);
  EXPECT_NEAR(w[10], (1.0 - 3.0 * std::pow(1.0 / 1.5, 2) + 2.0 * std::pow(1.0 / 1.5, 3)), 1e-12);
  for (std::size_t i = 15; i < w.size(); ++i) EXPECT_EQ(w[i], 0.0);  // 1.5 m along and beyond
  EXPECT_GT(w[14], 0.0);
}

TEST(BandMerge, LengthIsClamped) {
  EXPECT_DOUBLE_EQ(mergeLength(0.0, 0.1, 0.17, 0.3, 2.0), 0.3);   // at rest: the shortest
  EXPECT_DOUBLE_EQ(mergeLength(0.75, 0.0, 0.17, 0.3, 2.0), 0.3);  // on the path
  EXPECT_DOUBLE_EQ(mergeLength(0.75, 5.0, 0.17, 0.3, 2.0), 2.0);  // far off: the longest
  EXPECT_NEAR(mergeLength(0.75, 0.05, 0.17, 0.0, 10.0), 0.75 * std::sqrt(6.0 * 0.05 / 0.17), 1e-12);
}

// The case that made the robot stop in open space: walking at full speed a few centimetres beside
// a straight plan, a band started fresh from the plan must go on at about that speed (a straight
// segment to the next plan sample made a kink that the band timed at the lateral acceleration
// limit had to brake to almost nothing for). Warm bands get the same merge: a robot beside the
// kept band goes on at its speed too.
TEST(BandMerge, AWalkingRobotBesideThePlanKeepsItsSpeed) {
  const RobotModel robot = jueyingMini();
  // A front end's plan: along x at 0.75 m/s, a sample every 0.15 s, ending at rest at x = 12.
  Trajectory plan;
  for (int i = 0; i <= 100; ++i) {
    TrajectorySample s;
    s.t = 0.15 * i, s.x = 0.1125 * i, s.vx = i < 100 ? 0.75 : 0.0;
    plan.append(s);
  }
  int checked = 0;
  for (const double offset : {-0.09, -0.03, 0.01, 0.05, 0.09}) {
    for (const double x : {3.0, 4.27, 5.5}) {
      TrajectorySample state;
      state.x = x, state.y = offset, state.yaw = 0.0;
      state.vx = 0.74, state.vy = 0.0, state.wz = 0.0;
      state.t = x / 0.75;
      TebOptimizer cold(robot);
      const Trajectory band = cold.replan(plan, state);
      ASSERT_FALSE(cold.lastReplanWasWarm());
      const TrajectorySample ahead = band.sampleAt(state.t + 1.0);
      EXPECT_GE(std::hypot(ahead.x - state.x, ahead.y - state.y), 0.6)
          << "cold, offset " << offset << " at x = " << x << "\n" << cold.report().summary();
      // Warm: the robot 2 cm beside the band it follows.
      TrajectorySample later = band.sampleAt(state.t + 0.3);
      later.y += 0.02;
      const Trajectory warm = cold.replan(plan, later);
      ASSERT_TRUE(cold.lastReplanWasWarm());
      const TrajectorySample warmAhead = warm.sampleAt(later.t + 1.0);
      EXPECT_GE(std::hypot(warmAhead.x - later.x, warmAhead.y - later.y), 0.6)
          << "warm, offset " << offset << " at x = " << x << "\n" << cold.report().summary();
      ++checked;
    }
  }
  EXPECT_EQ(checked, 15);
}

}  // namespace
}  // namespace kinonav::test
