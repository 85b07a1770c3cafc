// YieldTiming: the band walked through a slower clock. Checked against closed forms computed here
// (the time a clock of rate r loses, integral of 1 - r), finite differences of the warped samples
// (velocity and acceleration within the limits) and a brute-force search over the same grid.

#include "kinonav/navigation/YieldTiming.h"

#include "kinonav/common/Angles.h"

#include "StandInPlanners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {

const RobotModel kRobot = test::testRobot();  // Jueying Mini limits, 0.6 x 0.4 m

/// A band from (0, 0) along heading \p travel at \p speed, the body facing \p yaw, from t = now,
/// after a ramp from \p v0 at the limit along the travel direction; sampled every 0.05 s for
/// \p duration seconds.
Trajectory straightBand(double now, double speed, double travel, double yaw, double duration, double v0 = -1.0) {
  if (v0 < 0.0) v0 = speed;
  Trajectory band;
  const double a = 0.5;
  double x = 0.0, v = v0;
  for (int k = 0; k * 0.05 <= duration + 1e-9; ++k) {
    TrajectorySample s;
    s.t = now + k * 0.05;
    s.x = x * std::cos(travel);
    s.y = x * std::sin(travel);
    s.yaw = yaw;
    s.vx = v * std::cos(travel);
    s.vy = v * std::sin(travel);
    const double acc = v < speed ? a : 0.0;
    s.ax = acc * std::cos(travel);
    s.ay = acc * std::sin(travel);
    band.append(s);
    x += v * 0.05 + 0.5 * acc * 0.05 * 0.05;
    v = std::min(speed, v + acc * 0.05);
  }
  return band;
}

/// Distance of (x, y) from the band's polyline.
double offPath(const Trajectory& band, double x, double y) {
  double best = 1e9;
  const auto& s = band.samples();
  for (std::size_t i = 1; i < s.size(); ++i) {
    const double ax = s[i - 1].x, ay = s[i - 1].y, dx = s[i].x - ax, dy = s[i].y - ay;
    const double len2 = dx * dx + dy * dy;
    const double u = len2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(x - ax - u * dx, y - ay - u * dy));
  }
  return best;
}

}  // namespace

TEST(YieldTiming, TheClockLosesItsClosedFormAndWalksTheSamePathInOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double now = 10.0 * U(rng), speed = 0.1 + 0.6 * U(rng), travel = M_PI * (2.0 * U(rng) - 1.0);
    const double rho = 0.2 + 2.0 * U(rng), rMin = 0.9 * U(rng), hold = 4.0 * U(rng);
    const Trajectory band = straightBand(now, speed, travel, travel, 25.0);
    const Trajectory warped = warpedBand(band, now, rho, rMin, hold, 0.05);
    ASSERT_FALSE(warped.empty());
    // Time lost = integral of (1 - r): two ramps of (1 - rMin)^2 / (2 rho) and the hold (1 - rMin) t_hold.
    const double lost = (1.0 - rMin) * (1.0 - rMin) / rho + (1.0 - rMin) * hold;
    EXPECT_NEAR(warped.endTime() - band.endTime(), lost, 0.05 + 1e-9) << trial;
    EXPECT_NEAR(yieldClockWalked(rho, rMin, hold, 30.0), 30.0 - lost, 1e-9) << trial;
    // r(now) = 1: the first step moves as the band's; the same end pose; on the band's path, in order.
    EXPECT_NEAR(warped.front().x, band.front().x, 1e-12);
    EXPECT_NEAR(std::hypot(warped.samples()[1].x - band.samples()[1].x, warped.samples()[1].y - band.samples()[1].y), 0.0,
                0.5 * rho * speed * 0.05 * 0.05 + 1e-9);
    EXPECT_NEAR(warped.back().x, band.back().x, 1e-9);
    EXPECT_NEAR(warped.back().y, band.back().y, 1e-9);
    double along = -1.0;
    for (const auto& s : warped.samples()) {
      EXPECT_LT(offPath(band, s.x, s.y), 1e-9) << trial;
      const double a = s.x * std::cos(travel) + s.y * std::sin(travel);
      EXPECT_GE(a, along - 1e-12) << trial;
      along = a;
      // The velocity is the band's scaled by r <= 1, along the same direction.
      EXPECT_LE(std::hypot(s.vx, s.vy), speed + 1e-9);
      EXPECT_NEAR(s.vx * std::sin(travel) - s.vy * std::cos(travel), 0.0, 1e-9);
    }
  }
}

TEST(YieldTiming, ItsBrakingStaysWithinTheAccelerationLimitAlongTheWayOfTravel) {
  // Forward, sideways and diagonal bands at the robot's speed in that body direction: the
  // warped samples' finite-difference acceleration stays within the limit along it.
  for (double bodyDirection : {0.0, M_PI / 2, M_PI / 4, -M_PI / 2}) {
    const double yaw = 0.3, travel = yaw + bodyDirection;
    const Eigen::Vector2d u(std::cos(bodyDirection), std::sin(bodyDirection));
    double limit = 1e9, speed = 1e9;
    if (std::fabs(u.x()) > 1e-9) limit = std::min(limit, kRobot.acc_lim_x / std::fabs(u.x())), speed = std::min(speed, kRobot.max_vel_x / std::fabs(u.x()));
    if (std::fabs(u.y()) > 1e-9) limit = std::min(limit, kRobot.acc_lim_y / std::fabs(u.y())), speed = std::min(speed, kRobot.max_vel_y / std::fabs(u.y()));
    const Trajectory band = straightBand(0.0, speed, travel, yaw, 20.0);
    const double rho = yieldClockRate(band, kRobot, 1.0);
    EXPECT_NEAR(rho, limit / speed, 1e-9) << bodyDirection;
    for (double rMin : {0.0, 0.5}) {
      const Trajectory warped = warpedBand(band, 0.0, rho, rMin, 1.0, 0.01);
      const auto& s = warped.samples();
      for (std::size_t i = 2; i + 1 < s.size(); ++i) {  // the last step ends at the band's (moving) end
        const double v1 = std::hypot(s[i].x - s[i - 1].x, s[i].y - s[i - 1].y) / (s[i].t - s[i - 1].t);
        const double v0 = std::hypot(s[i - 1].x - s[i - 2].x, s[i - 1].y - s[i - 2].y) / (s[i - 1].t - s[i - 2].t);
        EXPECT_LE(std::fabs(v1 - v0) / (s[i].t - s[i - 1].t), limit * (1.0 + 1e-3) + 1e-6) << bodyDirection << " " << i;
      }
    }
  }
}

TEST(YieldTiming, ReturnsTheLeastDelayedCandidateTheCheckAccepts) {
  // A crossing that is free only after t_free: the band may not be past x_c before then. The
  // answer must pass the check, and no candidate of the same grid that delays the band less at the
  // horizon may pass it (brute force over the grid).
  const YieldTimingParams p;
  const Trajectory band = straightBand(0.0, 0.74, 0.0, 0.0, 15.0);
  const double rho = yieldClockRate(band, kRobot, p.rate_margin);
  for (double tFree : {2.0, 3.5, 5.0, 7.0}) {
    const double xc = 2.5;
    const auto clear = [&](const Trajectory& t) {
      for (const auto& s : t.samples())
        if (s.t < tFree && s.x > xc) return false;
      return true;
    };
    const Trajectory answer = yieldAlong(band, 0.0, kRobot, p, clear);
    ASSERT_FALSE(answer.empty()) << tFree;
    EXPECT_TRUE(clear(answer));
    // The band walks 0.74 m/s from x = 0: the answer's delay at the horizon from where it is then.
    const double answerDelay = p.horizon - answer.sampleAt(p.horizon).x / 0.74;
    int accepted = 0;
    for (double rMin = 0.75; rMin > -1e-9; rMin -= 0.25)
      for (double hold = 0.0; hold <= p.horizon + 1e-9; hold += p.hold_step) {
        const Trajectory candidate = warpedBand(band, 0.0, rho, std::max(0.0, rMin), hold, p.time_step);
        if (!clear(candidate)) continue;
        ++accepted;
        const double delay = p.horizon - candidate.sampleAt(p.horizon).x / 0.74;
        EXPECT_LE(answerDelay, delay + 1e-6) << tFree << " " << rMin << " " << hold;
      }
    EXPECT_GT(accepted, 0);
  }
  // Nothing passes: no answer.
  EXPECT_TRUE(yieldAlong(band, 0.0, kRobot, p, [](const Trajectory&) { return false; }).empty());
  EXPECT_TRUE(yieldAlong(Trajectory(), 0.0, kRobot, p, [](const Trajectory&) { return true; }).empty());
}
