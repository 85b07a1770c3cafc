// The turn-walk-turn shot against fine RK4 integration of the body-frame dynamics: every piece
// within the robot-frame limits (1 %), the end on the goal, no yaw reversal from rest, and the
// duration close to the three time-optimal 1-D moves it is made of.

#include "kinonav/planning/OmniLineShot.h"

#include "kinonav/common/Angles.h"
#include "kinonav/planning/QuantizedRamp.h"

#include "JueyingMiniLimits.h"
#include "OmniShotTestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinonav {
namespace {

using test::Integrated;
using test::integrateChecked;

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
    if (!rest) test::randomMovingStart(rng, l, -l.max_vel_x_backwards, x, vbx, vby);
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
