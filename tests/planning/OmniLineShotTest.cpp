// The turn-walk-turn shot against fine RK4 integration of the body-frame dynamics: every piece
// within the robot-frame limits (1 %), the end on the goal, no yaw reversal from rest, and the
// duration close to the three time-optimal 1-D moves it is made of.

#include "kinonav/planning/OmniLineShot.h"

#include "kinonav/common/Angles.h"
#include "kinonav/planning/QuantizedRamp.h"

#include "JueyingMiniLimits.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinonav {
namespace {

/// RK4 on z = (x, y, yaw, vbx, vby, wz) under a constant body control; checks the velocity limits
/// at every sub-step and accumulates the yaw travelled.
struct Integrated {
  double z[6];
  double yawTravelled = 0.0;
  int reversals = 0;
  int lastSign = 0;
};

void integrateChecked(Integrated& s, const double* u, double t, const OmniLimits& l) {
  const int steps = std::max(1, static_cast<int>(std::ceil(t / 0.005)));
  const double h = t / steps;
  auto f = [&](const double* z, double* d) {
    d[0] = std::cos(z[2]) * z[3] - std::sin(z[2]) * z[4];
    d[1] = std::sin(z[2]) * z[3] + std::cos(z[2]) * z[4];
    d[2] = z[5];
    d[3] = u[0];
    d[4] = u[1];
    d[5] = u[2];
  };
  const double tol = 1.01;
  for (int k = 0; k < steps; ++k) {
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    double* z = s.z;
    const double yaw0 = z[2];
    f(z, k1);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k1[i];
    f(tmp, k2);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k2[i];
    f(tmp, k3);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + h * k3[i];
    f(tmp, k4);
    for (int i = 0; i < 6; ++i) z[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
    s.yawTravelled += std::fabs(z[2] - yaw0);
    const int sign = z[5] > 0.05 ? 1 : (z[5] < -0.05 ? -1 : 0);
    if (sign != 0 && s.lastSign != 0 && sign != s.lastSign) ++s.reversals;
    if (sign != 0) s.lastSign = sign;
    ASSERT_LE(z[3], tol * l.max_vel_x);
    ASSERT_LE(-z[3], tol * l.max_vel_x_backwards + 1e-9);
    ASSERT_LE(std::fabs(z[4]), tol * l.max_vel_y + 1e-9);
    ASSERT_LE(std::hypot(z[3], z[4]), tol * l.max_vel_trans);
    ASSERT_LE(std::fabs(z[5]), tol * l.max_vel_theta);
  }
}

TEST(OmniLineShot, RandomShotsStayWithinTheLimitsAndEndOnTheGoal) {
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniMotion motion(l);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0), Y(-M_PI, M_PI);
  const double step = 0.0667;
  const OmniLineShot shot(motion, step);
  int fromRest = 0, fromRestPlanned = 0, moving = 0, movingPlanned = 0;
  for (int k = 0; k < 600; ++k) {
    const bool rest = k % 3 == 0;
    double x[6] = {0.0, 0.0, Y(rng), 0.0, 0.0, 0.0};
    double vbx = 0.0, vby = 0.0;
    if (!rest) {
      vbx = -l.max_vel_x_backwards + U(rng) * (l.max_vel_x + l.max_vel_x_backwards);
      vby = (2.0 * U(rng) - 1.0) * l.max_vel_y;
      const double n = std::hypot(vbx, vby);
      if (n > l.max_vel_trans) {
        vbx *= l.max_vel_trans / n;
        vby *= l.max_vel_trans / n;
      }
      x[5] = (2.0 * U(rng) - 1.0) * l.max_vel_theta;
    }
    x[3] = std::cos(x[2]) * vbx - std::sin(x[2]) * vby;
    x[4] = std::sin(x[2]) * vbx + std::cos(x[2]) * vby;
    OmniTarget g;
    const double d = 2.0 + 18.0 * U(rng), a = Y(rng);
    g.x = d * std::cos(a), g.y = d * std::sin(a), g.yaw = Y(rng), g.yaw_free = k % 5 == 0;
    for (const bool keepSpeed : {true, false}) {
      (rest ? fromRest : moving)++;
      std::vector<OmniPiece> pieces;
      if (!shot.plan(x, g, keepSpeed, pieces)) continue;
      (rest ? fromRestPlanned : movingPlanned)++;
      Integrated s;
      s.z[0] = x[0], s.z[1] = x[1], s.z[2] = x[2], s.z[3] = vbx, s.z[4] = vby, s.z[5] = x[5];
      double duration = 0.0;
      for (const OmniPiece& p : pieces) {
        ASSERT_NEAR(p.duration / step, std::round(p.duration / step), 1e-9);
        ASSERT_LE(std::fabs(p.u[0]), 1.01 * l.acc_lim_x) << k;
        ASSERT_LE(std::fabs(p.u[1]), 1.01 * l.acc_lim_y) << k;
        ASSERT_LE(std::fabs(p.u[2]), 1.01 * l.acc_lim_theta) << k;
        integrateChecked(s, p.u, p.duration, l);
        if (HasFatalFailure()) FAIL() << "case " << k;
        duration += p.duration;
      }
      // The end: on the goal (1 mm heading miss + integration), at rest, at the goal yaw.
      EXPECT_LT(std::hypot(s.z[0] - g.x, s.z[1] - g.y), 3e-3) << k;
      EXPECT_LT(std::hypot(s.z[3], s.z[4]), 1e-6) << k;
      EXPECT_LT(std::fabs(s.z[5]), 1e-6) << k;
      if (!g.yaw_free) {
        EXPECT_LT(std::fabs(angleDifference(s.z[2], g.yaw)), 1e-6) << k;
      }
      if (rest) {
        // From rest: turn, walk, turn, each the shorter way round: no reversal, and within a few
        // steps per stage of the three time-optimal moves.
        const double psi = std::atan2(g.y, g.x);
        const double turn1 = std::fabs(angleDifference(psi, x[2]));
        const double turn2 = g.yaw_free ? 0.0 : std::fabs(angleDifference(g.yaw, psi));
        EXPECT_NEAR(s.yawTravelled, turn1 + turn2, 1e-6) << k;
        // The yaw rate changes sign only between two turns the opposite way.
        const double signed1 = angleDifference(psi, x[2]), signed2 = g.yaw_free ? 0.0 : angleDifference(g.yaw, psi);
        EXPECT_LE(s.reversals, signed1 * signed2 < 0.0 ? 1 : 0) << k;
        const double optimum = timeOptimalRampDuration(turn1, 0, l.max_vel_theta, l.acc_lim_theta) +
                               timeOptimalRampDuration(d, 0, l.max_vel_x, l.acc_lim_x) +
                               timeOptimalRampDuration(turn2, 0, l.max_vel_theta, l.acc_lim_theta);
        EXPECT_GE(duration, optimum - 1e-9) << k;
        EXPECT_LE(duration, optimum + 21.0 * step) << k;
      }
    }
  }
  // From rest every goal 2 m or more away has one; from a moving start most do.
  EXPECT_EQ(fromRestPlanned, fromRest);
  EXPECT_GT(movingPlanned, moving / 2);
}

TEST(OmniLineShot, NoShotOntoTheGoalItself) {
  const OmniMotion motion(test::jueyingMiniLimits());
  const OmniLineShot shot(motion, 0.1);
  const double x[6] = {1.0, 2.0, 0.3, 0.0, 0.0, 0.0};
  OmniTarget g;
  g.x = 1.0, g.y = 2.005;
  std::vector<OmniPiece> pieces;
  EXPECT_FALSE(shot.plan(x, g, true, pieces));
}

}  // namespace
}  // namespace kinonav
