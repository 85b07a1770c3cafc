#include "TebTestSupport.h"

#include "kinonav/optimization/BandCheck.h"
#include "kinonav/optimization/BandProfile.h"
#include "kinonav/optimization/BandTiming.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <numeric>
#include <random>

namespace kinonav::test {
namespace {

BandLimits miniLimits() {
  const RobotModel r = jueyingMini();
  return {r.max_vel_x, r.max_vel_x_backwards, r.max_vel_y, r.max_vel_theta, r.max_vel_trans, r.acc_lim_x, r.acc_lim_y,
          r.acc_lim_theta};
}

std::vector<TimedElasticBand::Pose> line(double dx, double dy, double dtheta, int pieces) {
  std::vector<TimedElasticBand::Pose> poses;
  for (int i = 0; i <= pieces; ++i) poses.push_back({dx * i / pieces, dy * i / pieces, dtheta * i / pieces});
  return poses;
}

double total(const std::vector<double>& dt) { return std::accumulate(dt.begin(), dt.end(), 0.0); }

// Rest to rest along one axis with speed v and acceleration a: L / v + v / a (or 2 sqrt(L / a)).
double trapezoid(double L, double v, double a) { return L >= v * v / a ? L / v + v / a : 2.0 * std::sqrt(L / a); }

TEST(BandTiming, MatchesTheAnalyticTimeOptimalProfiles) {
  const BandLimits l = miniLimits();
  const BodyVelocity rest{};
  struct Case {
    const char* name;
    std::vector<TimedElasticBand::Pose> poses;
    double expected;
  };
  const std::vector<Case> cases = {
      {"forward 3 m", line(3.0, 0, 0, 60), trapezoid(3.0, 0.75, 1.0)},
      {"lateral 1 m", line(0, 1.0, 0, 20), trapezoid(1.0, 0.2, 0.17)},
      {"backward 0.3 m", line(-0.3, 0, 0, 6), trapezoid(0.3, 0.1, 1.0)},
      {"turn 90 deg", line(0, 0, M_PI / 2, 32), trapezoid(M_PI / 2, 0.7, 0.52)},
      {"short forward 0.2 m", line(0.2, 0, 0, 8), trapezoid(0.2, 0.75, 1.0)},
  };
  for (const auto& c : cases) {
    const double t = total(fastestIntervals(c.poses, l, rest, rest, 1e-3));
    std::cout << "[ TOPP ] " << c.name << ": " << t << " s (analytic " << c.expected << " s)\n";
    EXPECT_NEAR(t, c.expected, 0.02 * c.expected) << c.name;
  }
  // The diagonal: the total-speed bound (0.75) rather than the per-axis box (sqrt(0.75^2 + 0.2^2)).
  const double diag = total(fastestIntervals(line(2.0, 0.5, 0, 60), l, rest, rest, 1e-3));
  EXPECT_GT(diag, std::hypot(2.0, 0.5) / 0.75);
}

TEST(BandTiming, ADwellStopsTheRobotOnBothSides) {
  std::vector<TimedElasticBand::Pose> poses = line(1.0, 0, 0, 20);
  const std::size_t at = poses.size();
  poses.push_back(poses.back());  // the dwell's second pose
  for (int i = 1; i <= 20; ++i) poses.push_back({1.0 + 0.05 * i, 0, 0});
  std::vector<double> fixed(poses.size() - 1, 0.0);
  fixed[at - 1] = 2.0;
  const auto dt = fastestIntervals(poses, miniLimits(), BodyVelocity{}, BodyVelocity{}, 1e-3, fixed);
  EXPECT_DOUBLE_EQ(dt[at - 1], 2.0);
  EXPECT_NEAR(total(dt), 2.0 * trapezoid(1.0, 0.75, 1.0) + 2.0, 0.04 * total(dt));
}

// A band timed at a fine resolution keeps the limits in the optimizer's own (knot) measure up to
// the difference between the two discretisations: TOPP bounds each segment's acceleration with the
// path's turn at its first pose, the knot measure averages two neighbouring segments; where the
// binding limit switches between neighbours (the yaw rate crossing zero) they differ most. The
// optimizer's final stretch enforces the knot measure exactly.
TEST(BandTiming, FineTimingMeetsTheLimitsOfRandomPaths) {
  const RobotModel robot = jueyingMini();
  std::mt19937 rng(31);
  double worst = 0.0;
  for (int k = 0; k < 30; ++k) {
    const auto path = randomSmoothPath(rng, 0, 0, 3.0, k % 3);
    std::vector<TimedElasticBand::Pose> poses;
    for (const auto& p : path) poses.push_back({p.x(), p.y(), p.z()});
    const auto dt = fastestIntervals(poses, miniLimits(), BodyVelocity{}, BodyVelocity{}, 1e-3);
    TimedElasticBand band;
    band.start(poses[0]);
    for (std::size_t i = 1; i < poses.size(); ++i) band.append(poses[i], dt[i - 1]);
    TebReport r;
    r.limits = checkLimits(BandProfile(band, {}, {}), robot, TebModel::Omni);
    worst = std::max(worst, r.worstRelativeExcess());
  }
  std::cout << "[ TOPP ] random 3 m paths at 5 cm: worst excess in the knot measure " << 100 * worst << "%\n";
  EXPECT_LT(worst, 0.35);
}

TEST(BandTiming, SlowDownToLimitsOnlyStretchesAndThenMeetsEveryLimit) {
  const RobotModel robot = jueyingMini();
  std::mt19937 rng(32);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 50; ++k) {
    TimedElasticBand band;
    band.start({0, 0, 0});
    double x = 0, y = 0, th = 0;
    for (int i = 1; i < 30; ++i) {
      if (i == 15 && k % 2 == 0) {
        band.append({x, y, th}, 1.5, PoseFix::Pose, 0, 1.5);  // a dwell
        continue;
      }
      x += 0.3 * u(rng) - 0.05, y += 0.2 * u(rng) - 0.1, th += 0.4 * u(rng) - 0.2;
      band.append({x, y, th}, 0.05 + 0.3 * u(rng));  // often far too fast
    }
    const BodyVelocity start{0.3 * u(rng), 0.0, 0.1}, goal{};
    const TimedElasticBand before = band;
    slowDownToLimits(band, miniLimits(), start, goal);
    for (std::size_t i = 0; i < band.segmentCount(); ++i) {
      EXPECT_GE(band.dt(i), before.dt(i));
      if (band.isDwell(i)) {
        EXPECT_EQ(band.dt(i), before.dt(i));
      }
    }
    TebReport r;
    r.limits = checkLimits(BandProfile(band, start, goal), robot, TebModel::Omni);
    EXPECT_LE(r.worstRelativeExcess(), 1e-6) << r.summary();
  }
}


TimedElasticBand timedLine(const std::vector<TimedElasticBand::Pose>& poses, double dt) {
  TimedElasticBand band;
  band.start(poses.front());
  for (std::size_t i = 1; i < poses.size(); ++i) band.append(poses[i], dt);
  return band;
}

TEST(BandTiming, AbsorbStartMismatchMovesEachAxisByAtMostItsSlack) {
  const BandLimits l = miniLimits();
  const double tolerance = 0.02;
  const double acc[3] = {l.acc_lim_x, l.acc_lim_y, l.acc_lim_theta};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int q = 0; q < 500; ++q) {
    const TimedElasticBand::Pose a{u(rng), u(rng), 3.0 * u(rng)};
    const TimedElasticBand::Pose b{a[0] + 0.3 * u(rng), a[1] + 0.3 * u(rng), a[2] + 0.3 * u(rng)};
    const double dt = 0.1 + 0.5 * (u(rng) + 1.0);
    const TimedElasticBand band = timedLine({a, b}, dt);
    const BodyVelocity measured{u(rng), 0.3 * u(rng), u(rng)};
    // The first segment's velocity in its mean-heading frame, computed here from the poses.
    const double mid = 0.5 * (a[2] + b[2]);
    const double segment[3] = {(std::cos(mid) * (b[0] - a[0]) + std::sin(mid) * (b[1] - a[1])) / dt,
                               (-std::sin(mid) * (b[0] - a[0]) + std::cos(mid) * (b[1] - a[1])) / dt, (b[2] - a[2]) / dt};
    const BodyVelocity got = absorbStartMismatch(measured, band, l, tolerance);
    const double before[3] = {measured.vx, measured.vy, measured.wz}, after[3] = {got.vx, got.vy, got.wz};
    for (int k = 0; k < 3; ++k) {
      const double slack = std::sqrt(2.0 * acc[k] * tolerance);
      const double gap = segment[k] - before[k];
      // Towards the segment, never past it, by at most the slack: exactly onto it when within.
      EXPECT_LE(std::fabs(after[k] - before[k]), slack + 1e-12) << q << " axis " << k;
      EXPECT_NEAR(after[k], before[k] + std::clamp(gap, -slack, slack), 1e-12) << q << " axis " << k;
      // The drift while the robot catches up, dv^2 / (2 a), is within the tolerance for what was absorbed.
      EXPECT_LE(std::pow(after[k] - before[k], 2) / (2.0 * acc[k]), tolerance + 1e-12);
    }
    const BodyVelocity same = absorbStartMismatch(measured, band, l, 0.0);
    EXPECT_EQ(same.vx, measured.vx);
    EXPECT_EQ(same.vy, measured.vy);
    EXPECT_EQ(same.wz, measured.wz);
  }
}

TEST(BandTiming, AMeasuredYawRateNoLongerBrakesARobotWalkingStraight) {
  // Walking 0.7 m/s along a straight band of constant heading, with a yaw rate of -0.1 rad/s
  // measured (a tracker's correction): taken as it is, the start boundary of eq. 23 allows the yaw
  // rate to change by acc_lim_theta * dT / 2 only, so the first interval stretches until the forward
  // speed may drop as well - the band brakes. Absorbed, the band keeps walking.
  const BandLimits l = miniLimits();
  const TimedElasticBand straight = timedLine(line(1.0, 0.0, 0.0, 20), 0.05 / 0.7);
  const BodyVelocity measured{0.7, 0.0, -0.1};
  TimedElasticBand raw = straight;
  slowDownToLimits(raw, l, measured, BodyVelocity{}, true);
  EXPECT_GT(raw.dt(0), 1.0);  // 5 cm in over a second: the robot brakes
  TimedElasticBand absorbed = straight;
  const BodyVelocity start = absorbStartMismatch(measured, straight, l, 0.02);
  EXPECT_NEAR(start.wz, 0.0, 1e-12);  // 0.1 rad/s is absorbed: 0.1^2 / (2 * 0.52) = 0.01 rad of drift
  slowDownToLimits(absorbed, l, start, BodyVelocity{}, true);
  for (std::size_t i = 0; i < absorbed.segmentCount(); ++i) EXPECT_NEAR(absorbed.dt(i), straight.dt(i), 1e-9) << i;
}

}  // namespace
}  // namespace kinonav::test
