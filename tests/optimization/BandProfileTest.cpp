#include "TebTestSupport.h"

#include "kinonav/optimization/BandCheck.h"
#include "kinonav/optimization/BandProfile.h"
#include "kinonav/optimization/FootprintCircles.h"
#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <gtest/gtest.h>

namespace kinonav::test {
namespace {

TimedElasticBand randomBand(std::mt19937& rng, bool withDwell) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  TimedElasticBand band;
  band.start({0, 0, 0});
  double x = 0, y = 0, th = 0;
  for (int i = 1; i < 20; ++i) {
    if (withDwell && i == 10) {
      band.append({x, y, th}, 1.0, PoseFix::Pose, 0, 1.0);
      continue;
    }
    x += 0.2 * u(rng), y += 0.1 * u(rng) - 0.05, th += 0.3 * u(rng) - 0.15;
    band.append({x, y, th}, 0.2 + 0.2 * u(rng));
  }
  return band;
}

// Knots are the optimizer's own quantities: segment velocities at mid-times (as the residuals
// compute them), boundary velocities at the ends, zeros at a dwell.
TEST(BandProfile, KnotsAreTheSegmentVelocities) {
  std::mt19937 rng(41);
  const TimedElasticBand band = randomBand(rng, true);
  const BodyVelocity start{0.1, 0.02, 0.05}, goal{};
  const BandProfile profile(band, start, goal, 10.0);
  const auto times = band.times();
  const auto& knots = profile.knots();
  EXPECT_EQ(knots.front().t, 0.0);
  EXPECT_EQ(knots.front().v.vx, 0.1);
  std::size_t k = 1;
  for (std::size_t i = 0; i < band.segmentCount(); ++i) {
    if (band.isDwell(i)) {
      EXPECT_EQ(knots[k].t, times[i]);
      EXPECT_EQ(knots[k].v.vx, 0.0);
      EXPECT_EQ(knots[k + 1].t, times[i + 1]);
      k += 2;
      continue;
    }
    const auto v = residuals::segmentVelocity(band.pose(i).data(), band.pose(i + 1).data(), band.dt(i));
    EXPECT_NEAR(knots[k].t, times[i] + 0.5 * band.dt(i), 1e-12);
    EXPECT_NEAR(knots[k].v.vx, v.vx, 1e-12);
    EXPECT_NEAR(knots[k].v.vy, v.vy, 1e-12);
    EXPECT_NEAR(knots[k].v.wz, v.omega, 1e-12);
    ++k;
  }
  EXPECT_EQ(k + 1, knots.size());
  EXPECT_NEAR(profile.endTime(), 10.0 + band.duration(), 1e-12);
}

// Samples: poses linear within a segment, body velocity the knot interpolation, world velocity
// and acceleration consistent with it (d/dt of R v_body by finite differences).
TEST(BandProfile, SamplesAreConsistent) {
  std::mt19937 rng(42);
  const TimedElasticBand band = randomBand(rng, false);
  const BandProfile profile(band, {}, {});
  const Trajectory atPoses = profile.atPoses();
  ASSERT_EQ(atPoses.size(), band.poseCount());
  for (std::size_t i = 0; i < band.poseCount(); ++i) {
    EXPECT_NEAR(atPoses.samples()[i].x, band.pose(i)[0], 1e-12);
    EXPECT_NEAR(angleDifference(atPoses.samples()[i].yaw, band.pose(i)[2]), 0.0, 1e-12);
  }
  for (double t = 0.05; t < profile.endTime() - 0.05; t += 0.037) {
    const TrajectorySample s = profile.at(t);
    const BodyVelocity b = profile.bodyVelocity(t);
    const BodyVelocity fromFields = toBodyFrame(s);
    EXPECT_NEAR(fromFields.vx, b.vx, 1e-12);
    EXPECT_NEAR(fromFields.vy, b.vy, 1e-12);
    const double h = 1e-6;
    const TrajectorySample a = profile.at(t - h), c = profile.at(t + h);
    // Away from knots and pose times the derivative exists on both sides.
    bool nearKink = false;
    for (const auto& k : profile.knots()) nearKink |= std::fabs(k.t - t) < 2e-6;
    for (double pt : band.times()) nearKink |= std::fabs(pt - t) < 2e-6;
    if (nearKink) continue;
    EXPECT_NEAR(s.ax, (c.vx - a.vx) / (2 * h), 1e-5) << t;
    EXPECT_NEAR(s.ay, (c.vy - a.vy) / (2 * h), 1e-5) << t;
  }
  const Trajectory dense = profile.resampled(0.1);
  EXPECT_NEAR(dense.back().t, profile.endTime(), 1e-12);
  EXPECT_NEAR(dense.samples()[1].t - dense.samples()[0].t, 0.1, 1e-12);
}

TEST(BandCheck, LimitPeaksAreKnotValuesAndSlopes) {
  // 1 m forward in 2 s after rest: velocity 0.5 at t = 1, a slope of 0.5 m/s^2 each side.
  TimedElasticBand band;
  band.start({0, 0, 0});
  band.append({1.0, 0, 0}, 2.0);
  const RobotModel robot = jueyingMini();
  const auto limits = checkLimits(BandProfile(band, {}, {}), robot, TebModel::Omni);
  TebReport r;
  r.limits = limits;
  ASSERT_NE(r.limit("max_vel_x"), nullptr);
  EXPECT_DOUBLE_EQ(r.limit("max_vel_x")->peak, 0.5);
  EXPECT_DOUBLE_EQ(r.limit("acc_lim_x")->peak, 0.5);
  EXPECT_DOUBLE_EQ(r.limit("max_vel_y")->peak, 0.0);
  EXPECT_EQ(r.worstRelativeExcess(), 0.0);
  // Twice as fast breaks the forward speed (1.0 / 0.75) and the acceleration (2.0 / 1.0).
  band.dt(0) = 1.0;
  r.limits = checkLimits(BandProfile(band, {}, {}), robot, TebModel::Omni);
  EXPECT_NEAR(r.limit("max_vel_x")->relativeExcess(), 1.0 / 0.75 - 1.0, 1e-12);
  EXPECT_NEAR(r.limit("acc_lim_x")->relativeExcess(), 1.0, 1e-12);
  EXPECT_NEAR(r.worstRelativeExcess(), 1.0, 1e-12);
  EXPECT_NE(r.summary().find("acc_lim_x 2.000/1.000 (+100.0%)"), std::string::npos) << r.summary();
  // The diff model reports its lateral slip against zero.
  TimedElasticBand sideways;
  sideways.start({0, 0, 0});
  sideways.append({0, 0.1, 0}, 1.0);
  TebReport d;
  d.limits = checkLimits(BandProfile(sideways, {}, {}), robot, TebModel::Diff);
  ASSERT_NE(d.limit("diff_lateral"), nullptr);
  EXPECT_NEAR(d.limit("diff_lateral")->peak, 0.1, 1e-12);
}

// The footprint-circle bound only skips samples that cannot be the closest: the clearance, its
// time and the colliding samples are those of the origin-disc bound alone (the exact check of every
// sample the field cannot rule out), on random bands weaving between boxes, some through them.
TEST(BandCheck, CircleBoundKeepsTheExactClearance) {
  const RobotModel robot = jueyingMini();
  OccupancyGrid grid = freeGrid(12.0, 8.0);
  fillBox(grid, 3.0, 2.0, 3.6, 3.2);
  fillBox(grid, 6.0, 4.5, 7.0, 5.0);
  fillBox(grid, 8.5, 1.0, 8.8, 4.0);
  const Costmap costmap(grid, robot);
  const FootprintChecker checker(costmap, robot);
  const ObstacleGrid obstacles(costmap, 3.0);
  const std::vector<FootprintCircle> circles = coverFootprint(robot);
  ASSERT_GT(circles.size(), 1u);
  std::mt19937 rng(43);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int colliding = 0, close = 0;
  std::uint64_t exactWithout = 0, exactWith = 0;
  for (int k = 0; k < 60; ++k) {
    TimedElasticBand band;
    double x = 1.0 + u(rng), y = 1.0 + 6.0 * u(rng), th = 6.0 * u(rng);
    band.start({x, y, th});
    for (int i = 0; i < 30; ++i) {
      x += 0.35 * u(rng), y = std::clamp(y + 0.4 * u(rng) - 0.2, 0.8, 7.2), th += 0.6 * u(rng) - 0.3;
      band.append({x, y, th}, 0.3);
    }
    const FootprintCheckerStats before = checker.stats();
    const ClearanceCheck plain = checkClearance(band, checker, obstacles);
    const FootprintCheckerStats between = checker.stats();
    const ClearanceCheck covered = checkClearance(band, checker, obstacles, circles);
    const FootprintCheckerStats after = checker.stats();
    exactWithout += between.queries - before.queries;
    exactWith += after.queries - between.queries;
    EXPECT_EQ(covered.samples, plain.samples);
    EXPECT_EQ(covered.min_clearance, plain.min_clearance) << "band " << k;
    EXPECT_EQ(covered.colliding_samples, plain.colliding_samples) << "band " << k;
    if (plain.min_clearance > 0.0) EXPECT_EQ(covered.at_time, plain.at_time) << "band " << k;
    colliding += plain.colliding_samples > 0;
    close += plain.min_clearance > 0.0 && plain.min_clearance < 0.5;
  }
  // Both kinds of band occur, and the circles rule out more samples than the origin's disc.
  EXPECT_GT(colliding, 5);
  EXPECT_GT(close, 5);
  EXPECT_LT(exactWith, exactWithout);
}

}  // namespace
}  // namespace kinonav::test
