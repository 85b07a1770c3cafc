// The turn-while-walking shot against fine RK4 integration of the body-frame dynamics: every
// piece within the robot-frame limits (1 %) and the control box, whole steps, the end on the goal
// at rest at the goal yaw; for goals that need a turn on the way, faster than turn-walk-turn; the
// same pieces with buffers reused as from a new object, and the early end on bouncing steps against
// the full iterations.

#include "kinonav/planning/OmniArcShot.h"

#include "kinonav/common/Angles.h"
#include "kinonav/planning/OmniLineShot.h"

#include "JueyingMiniLimits.h"
#include "OmniShotTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace kinonav {
namespace {

using test::Integrated;
using test::integrateChecked;

double durationOf(const std::vector<OmniPiece>& pieces) {
  double t = 0.0;
  for (const OmniPiece& p : pieces) t += p.duration;
  return t;
}

/// Runs \p pieces from \p x through RK4 with the limit checks; returns the end (x, y, yaw, vbx, vby, wz).
Integrated runChecked(const double* x, const std::vector<OmniPiece>& pieces, const OmniLimits& l, double step) {
  Integrated s;
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(x, vbx, vby);
  s.z[0] = x[0], s.z[1] = x[1], s.z[2] = x[2], s.z[3] = vbx, s.z[4] = vby, s.z[5] = x[5];
  for (const OmniPiece& p : pieces) {
    EXPECT_NEAR(p.duration / step, std::round(p.duration / step), 1e-9);
    EXPECT_LE(std::fabs(p.u[0]), 1.01 * l.acc_lim_x);
    EXPECT_LE(std::fabs(p.u[1]), 1.01 * l.acc_lim_y);
    EXPECT_LE(std::fabs(p.u[2]), 1.01 * l.acc_lim_theta);
    integrateChecked(s, p.u, p.duration, l);
    if (::testing::Test::HasFatalFailure()) return s;
  }
  return s;
}

TEST(OmniArcShot, RandomShotsStayWithinTheLimitsAndEndOnTheGoal) {
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniMotion motion(l);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> U(0.0, 1.0), Y(-M_PI, M_PI);
  const double step = 0.0667;
  const OmniArcShot shot(motion, step);
  int tried = 0, planned = 0;
  for (int k = 0; k < 600; ++k) {
    double x[6] = {0.0, 0.0, Y(rng), 0.0, 0.0, 0.0};
    double vbx = 0.0, vby = 0.0;
    if (k % 3 != 0) test::randomMovingStart(rng, l, 0.0, x, vbx, vby);  // forward, a little sideways, turning
    OmniTarget g;
    const double d = 2.0 + 18.0 * U(rng), a = Y(rng);
    g.x = d * std::cos(a), g.y = d * std::sin(a), g.yaw = Y(rng), g.yaw_free = k % 5 == 0;
    const double speed = (k % 2 == 0 ? 1.0 : 0.5) * shot.walkingSpeed();
    ++tried;
    std::vector<OmniPiece> pieces;
    if (!shot.plan(x, g, speed, pieces)) continue;
    ++planned;
    const Integrated s = runChecked(x, pieces, l, step);
    if (HasFatalFailure()) FAIL() << "case " << k;
    // RK4 end against the goal (the miss the rounding of the hold may leave: 3 cm) and the model's own end.
    EXPECT_LT(std::hypot(s.z[0] - g.x, s.z[1] - g.y), 0.03 + 1e-3) << k;
    EXPECT_LT(std::hypot(s.z[3], s.z[4]), 1e-6) << k;
    EXPECT_LT(std::fabs(s.z[5]), 1e-6) << k;
    if (!g.yaw_free) {
      EXPECT_LT(std::fabs(angleDifference(s.z[2], g.yaw)), 1e-6) << k;
    }
    double end[6];
    endOfPieces(x, pieces, end);
    EXPECT_LT(std::hypot(end[0] - s.z[0], end[1] - s.z[1]), 1e-4) << k;
  }
  // Most random pairs 2-20 m apart have one (the others are the turn-walk-turn shot's).
  EXPECT_GT(planned, tried * 3 / 4);
}

TEST(OmniArcShot, AGoalThatNeedsATurnIsReachedFasterThanByTurnWalkTurn) {
  // From rest facing +x, goals 5-12 m away 30-60 degrees to one side, facing 90 degrees to that
  // side: the arc shot walks its turns, turn-walk-turn turns twice at rest.
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniMotion motion(l);
  const double step = 0.05;
  const OmniArcShot arc(motion, step);
  const OmniLineShot line(motion, step);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int compared = 0, faster = 0;
  double arcTotal = 0.0, lineTotal = 0.0;
  for (int k = 0; k < 200; ++k) {
    const double x[6] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    OmniTarget g;
    const double side = k % 2 == 0 ? 1.0 : -1.0;
    const double d = 5.0 + 7.0 * U(rng), a = side * (M_PI / 6 + U(rng) * M_PI / 6);
    g.x = d * std::cos(a), g.y = d * std::sin(a);
    g.yaw = side * M_PI / 2;
    std::vector<OmniPiece> pa, pl;
    ASSERT_TRUE(line.plan(x, g, false, pl)) << k;
    bool planned = false;
    for (double f : OmniArcShot::kSpeedFractions)
      if (!planned) planned = arc.plan(x, g, f * arc.walkingSpeed(), pa);
    if (!planned) continue;
    ++compared;
    faster += durationOf(pa) < durationOf(pl);
    arcTotal += durationOf(pa);
    lineTotal += durationOf(pl);
  }
  EXPECT_GT(compared, 180);
  // A few at the lower turning speeds are slower; the search keeps the cheaper of the two.
  EXPECT_GE(faster, compared * 95 / 100);
  EXPECT_LT(arcTotal, 0.8 * lineTotal) << arcTotal / compared << " s against " << lineTotal / compared << " s";
}

bool samePieces(const std::vector<OmniPiece>& a, const std::vector<OmniPiece>& b) {
  bool same = a.size() == b.size();
  for (std::size_t i = 0; same && i < a.size(); ++i)
    same = std::equal(a[i].u, a[i].u + 3, b[i].u) && a[i].duration == b[i].duration;
  return same;
}

TEST(OmniArcShot, ReusedBuffersChangeNothingAndItGivesUpOnlyWhereTheFullIterationsFail) {
  // Starts at rest and moving, goals 0.5-20 m away (near ones with a large yaw change are where
  // the heading steps bounce), with and without a goal yaw, at the three turning speeds. One
  // object serves all calls (its buffers reused): every result bit for bit that of a new object
  // (a buffer left uncleared shows here). Against the same shot run to the iteration limit: every
  // plan the same pieces; every shot given up for bouncing one the full iterations fail on too,
  // but for a rare one they end in a plan (on the bench queries 2 of 20 000).
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniMotion motion(l);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> U(0.0, 1.0), Y(-M_PI, M_PI);
  for (const double step : {0.0667, 0.05}) {
    const OmniArcShot shot(motion, step);
    OmniArcShot full(motion, step);
    full.setGiveUpOnBounce(false);
    int planned = 0, failed = 0, lost = 0, differ = 0, differFresh = 0;
    std::size_t bouncedBefore = 0;
    for (int k = 0; k < 1500; ++k) {
      double x[6] = {0.0, 0.0, Y(rng), 0.0, 0.0, 0.0};
      double vbx = 0.0, vby = 0.0;
      if (k % 3 != 0) test::randomMovingStart(rng, l, 0.0, x, vbx, vby);
      OmniTarget g;
      const double d = k % 2 == 0 ? 0.5 + 5.5 * U(rng) : 2.0 + 18.0 * U(rng), a = Y(rng);
      g.x = d * std::cos(a), g.y = d * std::sin(a), g.yaw = Y(rng), g.yaw_free = k % 4 == 0;
      for (double f : OmniArcShot::kSpeedFractions) {
        std::vector<OmniPiece> pieces, fromNew, expected;
        const bool ok = shot.plan(x, g, f * shot.walkingSpeed(), pieces);
        const bool bounced = shot.bounced() != bouncedBefore;
        bouncedBefore = shot.bounced();
        const OmniArcShot fresh(motion, step);
        const bool okNew = fresh.plan(x, g, f * fresh.walkingSpeed(), fromNew);
        ASSERT_EQ(ok, okNew) << "case " << k << " fraction " << f;
        differFresh += ok && !samePieces(pieces, fromNew);
        const bool okFull = full.plan(x, g, f * full.walkingSpeed(), expected);
        if (ok) {
          ++planned;
          ASSERT_TRUE(okFull) << "case " << k << " fraction " << f;
          differ += !samePieces(pieces, expected);
        } else {
          ++failed;
          if (!bounced) {
            EXPECT_FALSE(okFull) << "case " << k << " fraction " << f;
          }
          lost += bounced && okFull;
        }
      }
    }
    EXPECT_EQ(differFresh, 0) << "step " << step;
    EXPECT_EQ(differ, 0) << "step " << step;
    EXPECT_EQ(full.bounced(), 0u);
    EXPECT_GT(planned, 1000) << "step " << step;
    // The early end is exercised, and (almost) never where the full iterations would have planned.
    EXPECT_GT(shot.bounced(), 200u) << "step " << step;
    EXPECT_LE(lost * 200, static_cast<int>(shot.bounced())) << "step " << step << ": " << lost << " of " << shot.bounced();
    std::printf("step %.4f: %d planned, %d failed, %zu bounced, %d of them planned by the full iterations\n", step,
                planned, failed, shot.bounced(), lost);
  }
}

TEST(OmniArcShot, NoShotOntoTheGoalItselfNorFromABackwardStart) {
  const OmniMotion motion(test::jueyingMiniLimits());
  const OmniArcShot shot(motion, 0.1);
  std::vector<OmniPiece> pieces;
  const double x[6] = {1.0, 2.0, 0.3, 0.0, 0.0, 0.0};
  OmniTarget g;
  g.x = 1.0, g.y = 2.005;
  EXPECT_FALSE(shot.plan(x, g, 0.5, pieces));
  const double back[6] = {0.0, 0.0, 0.0, -0.05, 0.0, 0.0};
  g.x = 5.0, g.y = 0.0;
  EXPECT_FALSE(shot.plan(back, g, 0.5, pieces));
  EXPECT_TRUE(shot.plan(x, g, 0.5, pieces));
}

}  // namespace
}  // namespace kinonav
