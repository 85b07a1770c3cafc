// The omni heuristic is a lower bound of the cost of every feasible trajectory: brute force over
// random sequences of limit-respecting primitives (their end is the goal, their cost the true
// cost of one way there), with fixed, wrapped, free goal yaws and free end velocities.

#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/OmniMotion.h"

#include "kinonav/common/Angles.h"

#include "JueyingMiniLimits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace kinonav {
namespace {

struct Walk {
  double start[6];
  double end[6];
  double cost = 0.0;  ///< effort + rho T
};

/// A random feasible walk of 1..12 primitives from a random start within the limits.
bool randomWalk(const OmniMotion& motion, double rho, std::mt19937& rng, Walk& w) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const OmniLimits& l = motion.limits();
  const double yaw = M_PI * U(rng);
  const double vbx = 0.425 * (U(rng) + 1.0) - 0.1, vby = 0.2 * U(rng);
  if (std::hypot(vbx, vby) > l.max_vel_trans) return false;
  double x[6] = {10 * U(rng), 10 * U(rng), yaw, std::cos(yaw) * vbx - std::sin(yaw) * vby,
                 std::sin(yaw) * vbx + std::cos(yaw) * vby, 0.7 * U(rng)};
  std::copy(x, x + 6, w.start);
  w.cost = 0.0;
  const int pieces = 1 + static_cast<int>(12 * (0.5 + 0.5 * U(rng))) % 12;
  for (int k = 0; k < pieces; ++k) {
    double u[3] = {U(rng), 0.17 * U(rng), 0.52 * U(rng)};
    const double t = 0.2 + 0.6 * (0.5 + 0.5 * U(rng));
    double y[6];
    OmniMotion::integrate(x, u, t, y);
    if (!motion.velocityAllowed(x, y)) {  // brake instead
      for (int tries = 0; tries < 20 && !motion.velocityAllowed(x, y); ++tries) {
        u[0] = U(rng), u[1] = 0.17 * U(rng), u[2] = 0.52 * U(rng);
        OmniMotion::integrate(x, u, t, y);
      }
      if (!motion.velocityAllowed(x, y)) return false;
    }
    w.cost += OmniMotion::effort(x, u, t) + rho * t;
    std::copy(y, y + 6, x);
  }
  std::copy(x, x + 6, w.end);
  return true;
}

OmniTarget targetAt(const double* e) {
  OmniTarget g;
  g.x = e[0], g.y = e[1], g.yaw = e[2];
  g.vx = e[3], g.vy = e[4], g.wz = e[5];
  return g;
}

TEST(OmniHeuristic, NeverExceedsTheCostOfAFeasibleWalk) {
  const OmniMotion motion(test::jueyingMiniLimits());
  for (double rho : {0.2, 1.0, 5.0}) {
    const OmniHeuristic h(rho, test::jueyingMiniLimits());
    std::mt19937 rng(21);
    int tested = 0, tight = 0;
    for (int k = 0; k < 20000 && tested < 4000; ++k) {
      Walk w;
      if (!randomWalk(motion, rho, rng, w)) continue;
      ++tested;
      OmniTarget g = targetAt(w.end);
      const double bound = h.lowerBound(w.start, g);
      EXPECT_LE(bound, w.cost * (1.0 + 1e-9) + 1e-9) << "rho " << rho << " walk " << k;
      if (bound > 0.7 * w.cost) ++tight;
      // The same goal yaw written 2 pi away is the same goal.
      g.yaw += 2.0 * M_PI;
      EXPECT_NEAR(h.lowerBound(w.start, g), bound, 1e-9 * (1.0 + bound));
      // Relaxed goals (any yaw, any end velocity) bound from below as well.
      g.yaw_free = true;
      EXPECT_LE(h.lowerBound(w.start, g), bound + 1e-9);
      g.velocity_free = true;
      EXPECT_LE(h.lowerBound(w.start, g), w.cost + 1e-9);
      // An obstacle bound below the walk's own duration keeps it a lower bound.
    }
    EXPECT_GT(tested, 2000);
    EXPECT_GT(tight, tested / 10) << "the bound should not be trivially loose";
  }
}

TEST(OmniHeuristic, TurnOnTheSpotCostsAtLeastTheTurnAtTheYawRateLimit) {
  const OmniHeuristic h(1.0, test::jueyingMiniLimits());
  const double x[6] = {0, 0, 0, 0, 0, 0};
  OmniTarget g;
  g.yaw = 3.0;
  EXPECT_GE(h.lowerBound(x, g), 3.0 / 0.7);
  // Wrap-around: -3.0 and 3.0 are 0.28 rad apart the short way.
  g.yaw = -3.0;
  const double x2[6] = {0, 0, 3.0, 0, 0, 0};
  OmniTarget shortTurn;
  shortTurn.yaw = 2 * M_PI - 6.0;
  EXPECT_NEAR(h.lowerBound(x2, g), h.lowerBound(x, shortTurn), 1e-9);
  EXPECT_GE(h.lowerBound(x2, g), (2 * M_PI - 6.0) / 0.7);
  EXPECT_LT(h.lowerBound(x2, g), h.lowerBound(x, g));
}

}  // namespace
}  // namespace kinonav
