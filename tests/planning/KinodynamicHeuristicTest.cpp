// The heuristic piece is a lower bound of every feasible completion: brute force over random
// sequences of constant-acceleration primitives within the speed limits (their end is the goal,
// their cost effort + rho T the true cost of one way there), with fixed and free end velocities;
// the obstacle-aware bounds against the cost of straight motions measured independently.

#include "kinonav/planning/KinodynamicHeuristic.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace kinonav {
namespace {

HeuristicLimits planarLimits(double rho, double cap, double maxSpeed) {
  HeuristicLimits l;
  l.n = 2;
  l.rho = rho;
  l.speedCap = {cap, cap};
  l.maxSpeed = maxSpeed;
  l.speedCapNorm = std::min(std::hypot(cap, cap), maxSpeed > 0.0 ? maxSpeed : 1e9);
  return l;
}

/// Random walk of 1..10 constant accelerations within |a_i| <= 1, |v_i| <= cap and |v| <= maxSpeed
/// (checked at the ends: velocity is affine in t); returns false when it could not stay inside.
bool randomWalk(std::mt19937& rng, double rho, double cap, double maxSpeed, double* start, double* end,
                double& cost) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  double x[4] = {5 * U(rng), 5 * U(rng), 0.5 * cap * U(rng), 0.5 * cap * U(rng)};
  std::copy(x, x + 4, start);
  cost = 0.0;
  const int pieces = 1 + static_cast<int>(10 * (0.5 + 0.5 * U(rng))) % 10;
  for (int k = 0; k < pieces; ++k) {
    double u[2], y[4];
    const double t = 0.2 + 0.8 * (0.5 + 0.5 * U(rng));
    bool ok = false;
    for (int tries = 0; tries < 30 && !ok; ++tries) {
      u[0] = U(rng), u[1] = U(rng);
      for (int i = 0; i < 2; ++i) {
        y[i] = x[i] + x[2 + i] * t + 0.5 * u[i] * t * t;
        y[2 + i] = x[2 + i] + u[i] * t;
      }
      ok = std::fabs(y[2]) <= cap && std::fabs(y[3]) <= cap && (maxSpeed == 0.0 || std::hypot(y[2], y[3]) <= maxSpeed);
    }
    if (!ok) return false;
    cost += (u[0] * u[0] + u[1] * u[1] + rho) * t;  // eq. 8
    std::copy(y, y + 4, x);
  }
  std::copy(x, x + 4, end);
  return true;
}

TEST(KinodynamicHeuristic, ObvpBoundIsBelowEveryRandomFeasibleWalk) {
  std::mt19937 rng(11);
  int checked = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double rho = trial % 3 == 0 ? 0.5 : (trial % 3 == 1 ? 1.0 : 4.0);
    const double maxSpeed = trial % 2 == 0 ? 0.0 : 0.9;
    KinodynamicHeuristic h;
    h.reset(planarLimits(rho, 0.75, maxSpeed));
    double start[4], end[4], cost = 0.0;
    if (!randomWalk(rng, rho, 0.75, maxSpeed, start, end, cost)) continue;
    for (const bool freeVelocity : {false, true}) {
      const std::vector<GoalTarget> targets{{std::vector<double>(end, end + 4), freeVelocity}};
      EXPECT_LE(h.obvpBound(start, targets, 0.0), cost * (1 + 1e-9) + 1e-9) << "trial " << trial;
    }
    ++checked;
  }
  EXPECT_GT(checked, 2000);
}

TEST(KinodynamicHeuristic, MinimumDurationIsTheSlowestAxisAndTheSpeedBound) {
  KinodynamicHeuristic h;
  h.reset(planarLimits(1.0, 0.5, 0.6));
  const double x[4] = {0, 0, 0, 0}, g[4] = {3.0, 1.0, 0, 0};
  // Per axis 3 / 0.5 = 6 s; in norm sqrt(10) / 0.6 = 5.27 s; a geodesic time above both wins.
  EXPECT_DOUBLE_EQ(h.minimumDuration(x, g, 0.0), 6.0);
  EXPECT_DOUBLE_EQ(h.minimumDuration(x, g, 7.5), 7.5);
  const double diagonal[4] = {3.0, 3.0, 0, 0};
  EXPECT_DOUBLE_EQ(h.minimumDuration(x, diagonal, 0.0), std::sqrt(18.0) / 0.6);
  // The bound grows with T_min: a longer forced duration never lowers J*.
  const std::vector<GoalTarget> targets{{std::vector<double>(g, g + 4), false}};
  EXPECT_LE(h.obvpBound(x, targets, 0.0), h.obvpBound(x, targets, 20.0));
}

/// The costmap of \p g for a robot of radius 0.1 m with l2 = 0.4 m.
Costmap smallRobotCostmap(const OccupancyGrid& g) {
  RobotModel robot;
  robot.footprint_radius = 0.1;
  CostmapParams params;
  params.inflation_radius = 0.4;
  return Costmap(g, robot, params);
}

/// A 6 m x 3 m room of 0.05 m cells with a 1 m thick wall over 2.5 m < x < 3.5 m, open for y > 2.4 m
/// (thick enough that the coarse cells inside it hold no free cell).
Costmap roomWithWall() {
  OccupancyGrid g(120, 60, 0.05);
  test::occupyCells(g, 50, 0, 70, 48);
  return smallRobotCostmap(g);
}

/// The grids' problem on \p map at the inscribed threshold: goal (gx, gy), start hint (sx, sy).
GeodesicProblem problemOn(const Costmap& map, double cellSize, double gx, double gy, double sx, double sy, double speed,
                          double rhoC) {
  GeodesicProblem p;
  p.costmap = &map;
  p.costThreshold = costs::kInscribed;
  p.cellSize = cellSize;
  p.goalX = gx, p.goalY = gy, p.startX = sx, p.startY = sy;
  p.speed = speed;
  p.rhoC = rhoC;
  return p;
}

TEST(KinodynamicHeuristic, ObstacleBoundsAreBelowTheCostOfAnyWayAroundTheWall) {
  const Costmap map = roomWithWall();
  const double rho = 1.0, rhoC = 5.0, speed = 0.75;
  KinodynamicHeuristic h;
  h.reset(planarLimits(rho, speed, speed));
  GeodesicProblem p = problemOn(map, 0.25, 5.0, 1.0, 1.0, 1.0, speed, rhoC);
  ASSERT_TRUE(h.buildGeodesic(p));
  ASSERT_TRUE(h.hasGeodesic());
  EXPECT_EQ(h.softCost(1.0, 1.0), 0.0);  // not built yet
  ASSERT_TRUE(h.buildSoftAlone());
  EXPECT_FALSE(h.buildSoftAlone());  // once
  // One way around: straight lines over the wall at full speed. Its time and its soft cost,
  // integrated finely along the lines, bound the two obstacle-aware bounds from above.
  const double corners[4][2] = {{1.0, 1.0}, {2.4, 2.75}, {3.6, 2.75}, {5.0, 1.0}};
  double length = 0.0, soft = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double dx = corners[k + 1][0] - corners[k][0], dy = corners[k + 1][1] - corners[k][1];
    const double l = std::hypot(dx, dy);
    const int steps = 4000;
    for (int i = 0; i < steps; ++i) {
      const double s = (i + 0.5) / steps;
      soft += map.softCost(corners[k][0] + s * dx, corners[k][1] + s * dy) * l / steps;  // integral F ds
    }
    length += l;
  }
  const double tGeo = h.minimumTime(1.0, 1.0);
  EXPECT_GT(tGeo, 4.0 / speed);  // the wall is in the way: more than the straight 4 m
  EXPECT_LE(tGeo, length / speed);
  const double timeAndSoft = h.timeAndSoftCost(1.0, 1.0);
  EXPECT_GT(timeAndSoft, rho * tGeo * 0.5);
  EXPECT_LE(timeAndSoft, rho * length / speed + rhoC * soft);
  // The soft cost alone: below that way's, above 0 (the way passes the wall's soft cost), and at
  // most the time-plus-soft bound (the same grid path costs more with time in it).
  const double softAlone = h.softCost(1.0, 1.0);
  EXPECT_GT(softAlone, 0.0);
  EXPECT_LE(softAlone, rhoC * soft);
  EXPECT_LE(softAlone, timeAndSoft);
  EXPECT_EQ(h.softCost(3.0, 1.0), KinodynamicHeuristic::kUnreachable);
  // It is the grid bound at rate rho_c F_min per metre (whose brute-force check is
  // GeodesicDistance.WeightedCostBoundsTimeAndSoftCostOfFreeSegments), from the same goal.
  GeodesicDistance softOnly(map, p.costThreshold, p.cellSize, GeodesicCostRate{0.0, rhoC});
  ASSERT_TRUE(softOnly.setGoal(p.goalX, p.goalY, p.startX, p.startY));
  for (double x = 0.3; x < 6.0; x += 0.7)
    for (double y = 0.3; y < 3.0; y += 0.6) EXPECT_EQ(h.softCost(x, y), softOnly.lowerBound(x, y)) << x << ", " << y;
  // Inside the wall: no way to the goal.
  EXPECT_EQ(h.minimumTime(3.0, 1.0), KinodynamicHeuristic::kUnreachable);
  EXPECT_EQ(h.timeAndSoftCost(3.0, 1.0), KinodynamicHeuristic::kUnreachable);
  // Without the soft-cost bound the second bound is 0; reset drops both grids.
  p.rhoC = -1.0;
  ASSERT_TRUE(h.buildGeodesic(p));
  EXPECT_EQ(h.timeAndSoftCost(1.0, 1.0), 0.0);
  EXPECT_FALSE(h.buildSoftAlone());
  EXPECT_EQ(h.softCost(1.0, 1.0), 0.0);
  h.reset(planarLimits(rho, speed, speed));
  EXPECT_FALSE(h.hasGeodesic());
  EXPECT_EQ(h.minimumTime(3.0, 1.0), 0.0);
}

/// Random blocks on a 6 m x 4 m map of 0.05 m cells (seeded): clutter for the grids' searches.
Costmap clutteredRoom(unsigned int seed) {
  OccupancyGrid g(120, 80, 0.05);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> X(0, 110), Y(0, 70), S(2, 10);
  for (int k = 0; k < 25; ++k) {
    const int x = X(rng), y = Y(rng);
    test::occupyCells(g, x, y, x + S(rng), y + S(rng));
  }
  return smallRobotCostmap(g);
}

TEST(KinodynamicHeuristic, KeptGridsRestartWithTheValuesOfNewOnes) {
  // One heuristic builds for many goals, starts, cell sizes and rates on one costmap (the way the
  // planner's setup() and its solves do); every bound it gives equals that of a heuristic that has
  // never built a grid, and after the first build of each cell size and rate it allocates none.
  const Costmap map = clutteredRoom(5);
  const double speed = 0.75;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> X(0.1, 5.9), Y(0.1, 3.9);
  KinodynamicHeuristic kept;
  std::size_t compared = 0, built = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const double gx = X(rng), gy = Y(rng), sx = X(rng), sy = Y(rng);
    // Cells of the first solution's and of the anytime rounds' size; with and without the soft cost.
    const double cellSize = trial % 2 == 0 ? 0.25 : 0.1, rhoC = trial % 3 == 0 ? -1.0 : 2.0;
    const GeodesicProblem p = problemOn(map, cellSize, gx, gy, sx, sy, speed, rhoC);
    const double rho = 1.0;
    KinodynamicHeuristic fresh;
    kept.reset(planarLimits(rho, speed, speed));
    fresh.reset(planarLimits(rho, speed, speed));
    const bool built1 = kept.buildGeodesic(p), built2 = fresh.buildGeodesic(p);
    ASSERT_EQ(built1, built2) << "trial " << trial;
    if (!built1) continue;
    ++built;
    const bool softAlone = trial % 3 == 1;
    if (softAlone) {
      ASSERT_EQ(kept.buildSoftAlone(), fresh.buildSoftAlone()) << "trial " << trial;
      EXPECT_FALSE(kept.buildSoftAlone());
    }
    for (int q = 0; q < 40; ++q) {
      const double x = X(rng), y = Y(rng);
      ASSERT_EQ(kept.minimumTime(x, y), fresh.minimumTime(x, y)) << "trial " << trial << " at " << x << ", " << y;
      ASSERT_EQ(kept.timeAndSoftCost(x, y), fresh.timeAndSoftCost(x, y)) << "trial " << trial;
      ASSERT_EQ(kept.softCost(x, y), fresh.softCost(x, y)) << "trial " << trial;
      ++compared;
    }
  }
  EXPECT_GT(built, 40u);
  EXPECT_GT(compared, 1600u);
  // Two cell sizes x (time, time and soft, soft alone): one allocation per grid, not per build.
  EXPECT_EQ(kept.gridsAllocated(), 6u);
  GeodesicProblem p = problemOn(map, 0.25, 1.0, 1.0, 5.0, 3.0, speed, 2.0);
  // Another rate (rho 2: the time-and-soft grid's) gets a grid of its own, the others are kept.
  KinodynamicHeuristic fresh;
  kept.reset(planarLimits(2.0, speed, speed));
  fresh.reset(planarLimits(2.0, speed, speed));
  ASSERT_TRUE(kept.buildGeodesic(p));
  ASSERT_TRUE(fresh.buildGeodesic(p));
  EXPECT_EQ(kept.gridsAllocated(), 7u);
  for (double x = 0.3; x < 6.0; x += 0.4)
    for (double y = 0.3; y < 4.0; y += 0.4) ASSERT_EQ(kept.timeAndSoftCost(x, y), fresh.timeAndSoftCost(x, y));
  // Another costmap (even a copy of this one: another object) gets grids of its own.
  const Costmap copy = map;
  p.costmap = &copy;
  kept.reset(planarLimits(2.0, speed, speed));
  ASSERT_TRUE(kept.buildGeodesic(p));
  EXPECT_EQ(kept.gridsAllocated(), 9u);
}

TEST(KinodynamicHeuristic, GoalInAWallBuildsNoGrid) {
  const Costmap map = roomWithWall();
  KinodynamicHeuristic h;
  h.reset(planarLimits(1.0, 0.75, 0.75));
  GeodesicProblem p;
  p.costmap = &map;
  p.costThreshold = costs::kInscribed;
  p.goalX = 3.0, p.goalY = 1.0, p.startX = 1.0, p.startY = 1.0;
  p.speed = 0.75;
  EXPECT_FALSE(h.buildGeodesic(p));
  EXPECT_FALSE(h.hasGeodesic());
  p.speed = 0.0;  // no speed to convert lengths into time
  p.goalX = 5.0;
  EXPECT_FALSE(h.buildGeodesic(p));
}

}  // namespace
}  // namespace kinonav
