#include "TebTestSupport.h"

#include "kinonav/optimization/BandCheck.h"
#include "kinonav/optimization/BandProfile.h"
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

}  // namespace
}  // namespace kinonav::test
