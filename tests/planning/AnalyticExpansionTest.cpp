// The analytic expansion through its interface alone: the segments it returns are chains of the
// checker's own motions (re-integrated piece by piece) that end on the goal, each piece's cost is
// the checker's, a refused piece or an unsatisfied goal test returns nothing, and targets out of
// reach are not tried. Random cases, isotropic (exact double integrator) and omni.

#include "kinonav/planning/AnalyticExpansion.h"

#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniPieces.h"

#include "JueyingMiniLimits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinonav {
namespace {

constexpr unsigned int kN = 2;
constexpr double kRho = 1.0;

/// A double integrator in free space: every motion valid until the budget runs out; cost eq. 8.
struct IsotropicWorld {
  int budget = 1 << 30;  ///< motions accepted before the checker refuses
  int calls = 0;
  std::vector<double> goal;  ///< [p; v]

  ShotChecker checker() {
    ShotChecker c;
    c.motion = [this](const double* from, const double* u, double duration, double* end, double& cost) {
      if (++calls > budget) return false;
      DoubleIntegratorPropagator::integrate(from, u, duration, kN, end);
      cost = (u[0] * u[0] + u[1] * u[1] + kRho) * duration;
      return true;
    };
    c.goalDistance = [this](const double* x, bool& satisfied) {
      double d2 = 0.0, e2 = 0.0;
      for (unsigned int i = 0; i < kN; ++i) {
        d2 += (x[i] - goal[i]) * (x[i] - goal[i]);
        e2 += (x[kN + i] - goal[kN + i]) * (x[kN + i] - goal[kN + i]);
      }
      satisfied = d2 + e2 < 1e-12;
      return std::sqrt(d2);
    };
    c.validState = [](const double*) { return true; };
    c.lineOfSight = [](const double*, double, double) { return true; };
    return c;
  }
};

ShotLimits isotropicLimits() {
  ShotLimits l;
  l.n = kN;
  l.rho = kRho;
  l.tau = 0.5;
  l.stepSize = 0.0;
  l.uLow = {-1.0, -1.0};
  l.uHigh = {1.0, 1.0};
  l.shotDistance = 3.0;
  return l;
}

TEST(AnalyticExpansion, IsotropicShotsAreCheckedChainsToTheGoal) {
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  GoalAdapter noRegion;
  int reached = 0;
  const int cases = 300;
  for (int k = 0; k < cases; ++k) {
    IsotropicWorld world;
    const double from[4] = {U(rng), U(rng), 0.4 * U(rng), 0.4 * U(rng)};
    const double r = 0.3 + 2.6 * std::abs(U(rng)), a = M_PI * U(rng);
    world.goal = {from[0] + r * std::cos(a), from[1] + r * std::sin(a), 0.0, 0.0};
    GoalTarget target;
    target.state = world.goal;
    AnalyticExpansion expansion;
    expansion.reset(world.checker(), isotropicLimits(), noRegion, {target});
    const ShotResult result = expansion.shoot(from);
    ASSERT_EQ(result.tried, 1u) << k;
    ASSERT_LE(result.segments.size(), 1u) << k;
    if (result.segments.empty()) continue;  // the cubic left the control box
    ++reached;
    const ShotSegment& s = result.segments[0];
    const std::size_t stride = 3 * kN + 1;
    ASSERT_EQ(s.pieces.size() % stride, 0u);
    ASSERT_EQ(s.durations.size(), s.pieces.size() / stride);
    EXPECT_EQ(static_cast<int>(s.durations.size()), world.calls) << k;  // one motion check per piece
    double cur[4] = {from[0], from[1], from[2], from[3]}, total = 0.0;
    for (std::size_t p = 0; p < s.durations.size(); ++p) {
      const double* rec = &s.pieces[p * stride];
      const double* u = rec + 2 * kN;
      for (unsigned int i = 0; i < kN; ++i) ASSERT_LE(std::fabs(u[i]), 1.0 + 1e-12);
      double next[4];
      DoubleIntegratorPropagator::integrate(cur, u, s.durations[p], kN, next);
      for (int i = 0; i < 4; ++i) ASSERT_NEAR(rec[i], next[i], 1e-12) << k << " piece " << p;
      EXPECT_NEAR(rec[3 * kN], (u[0] * u[0] + u[1] * u[1] + kRho) * s.durations[p], 1e-12);
      std::copy(next, next + 4, cur);
      total += s.durations[p];
    }
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(cur[i], world.goal[i], 1e-6) << k;
    EXPECT_NEAR(s.goalDistance, 0.0, 1e-6);
    // Its duration: the OBVP's T (eq. 11) in whole segments of two pieces of at most tau / 4.
    const ObvpResult obvpResult = obvp(from, from + kN, world.goal.data(), world.goal.data() + kN, kN, kRho);
    EXPECT_NEAR(total, obvpResult.T, 1e-9) << k;
    EXPECT_LE(s.durations[0], 0.125 + 1e-12);
  }
  EXPECT_GT(reached, cases / 2);  // most of these goals are reachable within the control box
}

TEST(AnalyticExpansion, RefusedPiecesAndUnreachedGoalsGiveNoSegment) {
  GoalAdapter noRegion;
  const double from[4] = {0.0, 0.0, 0.0, 0.0};
  GoalTarget target;
  target.state = {2.0, 1.0, 0.0, 0.0};
  for (int budget = 0; budget < 6; ++budget) {
    IsotropicWorld world;
    world.goal = target.state;
    world.budget = budget;
    AnalyticExpansion expansion;
    expansion.reset(world.checker(), isotropicLimits(), noRegion, {target});
    const ShotResult result = expansion.shoot(from);
    EXPECT_EQ(result.tried, 1u);
    EXPECT_TRUE(result.segments.empty()) << budget;
    EXPECT_EQ(world.calls, budget + 1);  // stops at the first refused piece
  }
  // Every piece valid but the goal test unsatisfied (a propagator that is not the checker's).
  IsotropicWorld world;
  world.goal = {2.0, 1.0, 0.1, 0.0};
  AnalyticExpansion expansion;
  expansion.reset(world.checker(), isotropicLimits(), noRegion, {target});
  EXPECT_TRUE(expansion.shoot(from).segments.empty());
  EXPECT_GT(world.calls, 0);
}

TEST(AnalyticExpansion, TargetsBeyondShotDistanceAreNotTried) {
  GoalAdapter noRegion;
  const double from[4] = {0.0, 0.0, 0.0, 0.0};
  GoalTarget near, far;
  near.state = {1.0, 2.0, 0.0, 0.0};
  far.state = {3.0, 0.1, 0.0, 0.0};  // 3.002 m > 3 m
  IsotropicWorld world;
  world.goal = near.state;
  AnalyticExpansion expansion;
  expansion.reset(world.checker(), isotropicLimits(), noRegion, {far, near, far});
  const ShotResult result = expansion.shoot(from);
  EXPECT_EQ(result.tried, 1u);
  ASSERT_EQ(result.segments.size(), 1u);
}

/// The omni model in free space: every motion within the robot-frame limits is valid; cost
/// effort + rho T (eq. 8 with the world-frame effort).
struct OmniWorld {
  explicit OmniWorld(const OmniLimits& l) : motion(l) {}
  OmniMotion motion;
  OmniTarget goal;
  bool sight = true;
  int motions = 0;

  ShotChecker checker() {
    ShotChecker c;
    c.motion = [this](const double* from, const double* u, double duration, double* end, double& cost) {
      ++motions;
      if (!motion.controlAllowed(u) || !motion.velocityAllowed(from, u, duration)) return false;
      OmniMotion::integrate(from, u, duration, end);
      cost = OmniMotion::effort(from, OmniFrame::of(from), u, duration) + kRho * duration;
      return true;
    };
    c.goalDistance = [this](const double* x, bool& satisfied) {
      const double d = std::hypot(x[0] - goal.x, x[1] - goal.y);
      satisfied = d < 5e-3 && std::hypot(x[3], x[4]) < 1e-6 &&
                  (goal.yaw_free || std::fabs(std::remainder(x[2] - goal.yaw, 2.0 * M_PI)) < 1e-3);
      return d;
    };
    c.validState = [](const double*) { return true; };
    c.lineOfSight = [this](const double*, double, double) { return sight; };
    return c;
  }
};

ShotLimits omniLimits() {
  ShotLimits l;
  l.n = 3;
  l.rho = kRho;
  l.tau = 0.5;
  l.stepSize = 0.05;
  l.shotDistance = 3.0;
  l.lineShotDistance = 50.0;
  l.omniPiece = 0.15;
  return l;
}

void expectOmniChain(const double* from, const ShotSegment& s, OmniWorld& world, int k) {
  const std::size_t stride = 10;
  ASSERT_EQ(s.durations.size() * stride, s.pieces.size());
  double cur[6];
  std::copy(from, from + 6, cur);
  for (std::size_t p = 0; p < s.durations.size(); ++p) {
    const double* rec = &s.pieces[p * stride];
    double next[6];
    OmniMotion::integrate(cur, rec + 6, s.durations[p], next);
    for (int i = 0; i < 6; ++i) ASSERT_NEAR(rec[i], next[i], 1e-12) << k << " piece " << p;
    EXPECT_NEAR(rec[9], OmniMotion::effort(cur, OmniFrame::of(cur), rec + 6, s.durations[p]) + kRho * s.durations[p],
                1e-12);
    std::copy(next, next + 6, cur);
  }
  bool satisfied = false;
  world.checker().goalDistance(cur, satisfied);
  EXPECT_TRUE(satisfied) << k;
}

TEST(AnalyticExpansion, OmniLineShotInSightAndCubicWithinReach) {
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniHeuristic heuristic(kRho, l);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int lineShots = 0;
  for (int k = 0; k < 60; ++k) {
    OmniWorld world(l);
    const double from[6] = {U(rng), U(rng), M_PI * U(rng), 0.0, 0.0, 0.0};
    const bool near = k % 2 == 0;
    const double d = near ? 2.0 + 0.9 * std::abs(U(rng)) : 5.0 + 10.0 * std::abs(U(rng)), a = M_PI * U(rng);
    world.goal.x = from[0] + d * std::cos(a);
    world.goal.y = from[1] + d * std::sin(a);
    world.goal.yaw = M_PI * U(rng);
    world.sight = k % 3 != 0;
    AnalyticExpansion expansion;
    expansion.resetOmni(world.checker(), omniLimits(), world.motion, heuristic, {world.goal});
    const ShotResult result = expansion.shoot(from);
    EXPECT_EQ(result.goalInSight, world.sight) << k;
    // From rest: the line shot is tried once when in sight, the cubic once when within reach.
    EXPECT_EQ(result.tried, (world.sight ? 1u : 0u) + (near ? 1u : 0u)) << k;
    if (world.sight) {
      ASSERT_GE(result.segments.size(), 1u) << k;  // free space: the turn-walk-turn shot reaches it
      ++lineShots;
    }
    if (!world.sight && !near) {
      EXPECT_TRUE(result.segments.empty()) << k;
    }
    for (const ShotSegment& s : result.segments) expectOmniChain(from, s, world, k);
  }
  EXPECT_GT(lineShots, 0);
}

TEST(AnalyticExpansion, OmniShotsOverTheCostBudgetAreDroppedBeforeTheirChecks) {
  // Free space, arc and line shots: with a cost budget the segments returned are exactly those
  // the unbudgeted call returns that cost less than the budget (each piece's cost is effort + rho T
  // here, so effort and time are the whole cost), the others are counted as over budget and their
  // pieces never reach the checker. Fails where the budget is ignored (segments over it returned).
  const OmniLimits l = test::jueyingMiniLimits();
  const OmniHeuristic heuristic(kRho, l);
  ShotLimits limits = omniLimits();
  limits.arcShots = true;
  limits.shotDistance = 0.0;  // the in-sight shots only
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int dropped = 0, kept = 0;
  for (int k = 0; k < 80; ++k) {
    const double speed = 0.75 * std::abs(U(rng));
    const double yaw = M_PI * U(rng);
    const double from[6] = {U(rng), U(rng), yaw, speed * std::cos(yaw), speed * std::sin(yaw), 0.3 * U(rng)};
    const double d = 1.5 + 12.0 * std::abs(U(rng)), a = M_PI * U(rng);
    OmniWorld world(l);
    world.goal.x = from[0] + d * std::cos(a);
    world.goal.y = from[1] + d * std::sin(a);
    world.goal.yaw = M_PI * U(rng);
    AnalyticExpansion expansion;
    expansion.resetOmni(world.checker(), limits, world.motion, heuristic, {world.goal});
    const ShotResult all = expansion.shoot(from);
    const int allMotions = world.motions;
    if (all.segments.empty()) continue;
    std::vector<double> costs;
    for (const ShotSegment& s : all.segments) {
      double c = 0.0;
      std::vector<OmniPiece> plan;
      for (std::size_t p = 0; p < s.durations.size(); ++p) {
        c += s.pieces[p * 10 + 9];
        OmniPiece piece;
        std::copy(&s.pieces[p * 10 + 6], &s.pieces[p * 10 + 9], piece.u);
        piece.duration = s.durations[p];
        plan.push_back(piece);
      }
      // The pre-test's sum is the checker's cost (no soft cost here).
      EXPECT_NEAR(expansion.planEffortTime(from, plan), c, 1e-9 * c) << k;
      costs.push_back(c);
    }
    // A budget between the segments' costs, or below / above all of them.
    const double lo = *std::min_element(costs.begin(), costs.end()), hi = *std::max_element(costs.begin(), costs.end());
    const double budget = k % 5 == 0 ? 0.9 * lo : k % 5 == 1 ? 1.1 * hi : lo + (hi - lo) * (0.5 + 0.5 * U(rng)) + 1e-6;
    world.motions = 0;
    const ShotResult cut = expansion.shoot(from, budget);
    EXPECT_EQ(cut.goalInSight, all.goalInSight) << k;
    std::size_t j = 0, over = 0;
    for (std::size_t i = 0; i < all.segments.size(); ++i) {
      if (!(costs[i] < budget)) {
        ++over;
        continue;
      }
      ASSERT_LT(j, cut.segments.size()) << k;
      EXPECT_EQ(cut.segments[j].pieces, all.segments[i].pieces) << k;
      ++j;
    }
    EXPECT_EQ(j, cut.segments.size()) << k;
    // Plans the checker would have refused are dropped too (counted, never checked).
    EXPECT_GE(cut.overBudget, over) << k;
    if (over > 0) {
      EXPECT_LT(world.motions, allMotions) << k;
      ++dropped;
    }
    kept += static_cast<int>(j);
  }
  EXPECT_GT(dropped, 10);
  EXPECT_GT(kept, 10);
}

}  // namespace
}  // namespace kinonav
