#include "TebTestSupport.h"

#include "kinonav/optimization/ObstacleGrid.h"

#include <ceres/jet.h>

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <random>

namespace kinonav::test {
namespace {

// Exact signed distance from q to the union of occupied cell squares (negative inside).
double exactSignedClearance(const OccupancyGrid& grid, const Eigen::Vector2d& q) {
  double outside = std::numeric_limits<double>::infinity(), inside = std::numeric_limits<double>::infinity();
  const double h = 0.5 * grid.resolution();
  for (int cy = -1; cy <= grid.height(); ++cy)
    for (int cx = -1; cx <= grid.width(); ++cx) {
      const Eigen::Vector2d c = grid.cellCenter(cx, cy);
      const double dx = std::max(std::fabs(q.x() - c.x()) - h, 0.0), dy = std::max(std::fabs(q.y() - c.y()) - h, 0.0);
      const double d = std::hypot(dx, dy);
      if (grid.at(cx, cy) != CellState::Free) outside = std::min(outside, d);
      else inside = std::min(inside, d);
    }
  return outside > 0.0 ? outside : -inside;
}

TEST(ObstacleGrid, SignedClearanceMatchesTheExactDistanceToCells) {
  OccupancyGrid grid = freeGrid(3.0, 2.0, 0.05);
  fillBox(grid, 1.0, 0.5, 1.6, 1.2);
  fillBox(grid, 2.2, 0.2, 2.4, 0.4);
  const ObstacleGrid obstacles(grid);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.1, 2.9), y(0.1, 1.9);
  double worst = 0.0;
  for (int k = 0; k < 3000; ++k) {
    const Eigen::Vector2d q(x(rng), y(rng));
    const double exact = exactSignedClearance(grid, q);
    if (std::fabs(exact) > 0.6) continue;
    const double smooth = obstacles.clearance(q.x(), q.y(), nullptr);
    worst = std::max(worst, std::fabs(smooth - exact));
    // Inside an obstacle it is negative, in free space positive (away from the border band).
    if (exact > grid.resolution()) {
      EXPECT_GT(smooth, 0.0);
    }
    if (exact < -grid.resolution()) {
      EXPECT_LT(smooth, 0.0);
    }
  }
  std::cout << "[ obstacle grid ] bicubic clearance vs exact distance to occupied squares: worst error " << worst
            << " m at 5 cm cells\n";
  EXPECT_LT(worst, 0.6 * grid.resolution());
}

TEST(ObstacleGrid, GradientMatchesFiniteDifferencesAndJetsAgree) {
  OccupancyGrid grid = freeGrid(3.0, 2.0, 0.05);
  fillBox(grid, 1.0, 0.5, 1.6, 1.2);
  const ObstacleGrid obstacles(grid);
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> x(0.2, 2.8), y(0.2, 1.8);
  for (int k = 0; k < 200; ++k) {
    const double px = x(rng), py = y(rng);
    Eigen::Vector2d g;
    const double v = obstacles.clearance(px, py, &g);
    const double h = 1e-6;
    const double gx = (obstacles.clearance(px + h, py, nullptr) - obstacles.clearance(px - h, py, nullptr)) / (2 * h);
    const double gy = (obstacles.clearance(px, py + h, nullptr) - obstacles.clearance(px, py - h, nullptr)) / (2 * h);
    EXPECT_NEAR(g.x(), gx, 1e-5);
    EXPECT_NEAR(g.y(), gy, 1e-5);
    using Jet = ceres::Jet<double, 2>;
    const Jet j = obstacles.clearance(Jet(px, 0), Jet(py, 1));
    EXPECT_NEAR(j.a, v, 1e-12);
    EXPECT_NEAR(j.v[0], g.x(), 1e-9);
    EXPECT_NEAR(j.v[1], g.y(), 1e-9);
  }
}

TEST(ObstacleGrid, OutsideTheMapIsObstacleAndUnknownFollowsThePolicy) {
  OccupancyGrid grid = freeGrid(2.0, 2.0, 0.1);
  grid.set(10, 10, CellState::Unknown);
  const ObstacleGrid strict(grid, true), lenient(grid, false);
  EXPECT_LT(strict.clearance(-0.3, 1.0, nullptr), 0.0);
  EXPECT_LT(strict.clearance(1.0, 2.4, nullptr), 0.0);
  EXPECT_NEAR(strict.clearance(0.05, 1.0, nullptr), 0.05, 0.02);  // 5 cm from the map's edge
  const Eigen::Vector2d unknown = grid.cellCenter(10, 10);
  EXPECT_LT(strict.clearance(unknown.x(), unknown.y(), nullptr), 0.0);
  EXPECT_GT(lenient.clearance(unknown.x(), unknown.y(), nullptr), 0.5);
  EXPECT_TRUE(strict.isObstacle(10, 10));
  EXPECT_FALSE(lenient.isObstacle(10, 10));
  EXPECT_TRUE(strict.isObstacle(-1, 3));
}

TEST(ObstacleGrid, ClearanceIsCapped) {
  const OccupancyGrid grid = freeGrid(20.0, 20.0, 0.1);
  const ObstacleGrid obstacles(grid, true, 2.0);
  EXPECT_NEAR(obstacles.clearance(10.0, 10.0, nullptr), 2.0, 1e-12);
}


TEST(ObstacleGrid, FollowsACostmapBuiltFromItsPredecessorAsAFreshBuildWould) {
  // Property test: a grid updated along a chain of costmaps (each computed from the previous one
  // around the cells that changed) gives the same clearances and gradients as one built afresh.
  RobotModel robot;
  robot.name = "disc";
  robot.max_vel_x = robot.acc_lim_x = 1.0;
  robot.footprint_radius = 0.15;
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    OccupancyGrid g = freeGrid(2.0 + 0.1 * (seed % 7), 1.5 + 0.1 * (seed % 5), 0.05);
    for (int cy = 0; cy < g.height(); ++cy)
      for (int cx = 0; cx < g.width(); ++cx)
        if (rng() % 30 == 0) g.set(cx, cy, rng() % 3 == 0 ? CellState::Unknown : CellState::Occupied);
    CostmapParams params;
    params.inflation_radius = 0.4;
    params.unknown_is_obstacle = seed % 2 == 0;
    params.distance_horizon = 1.0;
    const double cap = std::vector<double>{0.3, 0.9, 2.5}[seed % 3];
    auto costmap = std::make_shared<const Costmap>(g, robot, params);
    auto grid = std::make_shared<ObstacleGrid>(*costmap, cap);
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int step = 0; step < 3; ++step) {
      const OccupancyGrid before = g;
      const int x = static_cast<int>(rng() % g.width()), y = static_cast<int>(rng() % g.height());
      const int r = static_cast<int>(rng() % 5);
      const CellState s = static_cast<CellState>(rng() % 3);
      for (int cy = std::max(0, y - r); cy <= std::min(g.height() - 1, y + r); ++cy)
        for (int cx = std::max(0, x - r); cx <= std::min(g.width() - 1, x + r); ++cx) g.set(cx, cy, s);
      costmap = std::make_shared<const Costmap>(*costmap, g, changedCellBoxes(before, g, 3));
      ASSERT_TRUE(grid->canUpdateTo(*costmap));
      grid = std::make_shared<ObstacleGrid>(*grid, *costmap);
      const ObstacleGrid fresh(*costmap, cap);
      std::uniform_real_distribution<double> ux(-0.1, g.widthMeters() + 0.1), uy(-0.1, g.heightMeters() + 0.1);
      for (int k = 0; k < 400; ++k) {
        const double px = ux(rng), py = uy(rng);
        Eigen::Vector2d ga, gb;
        ASSERT_EQ(grid->clearance(px, py, &ga), fresh.clearance(px, py, &gb)) << px << "," << py;
        ASSERT_EQ(ga, gb);
      }
    }
    // A costmap that was not computed from this grid's costmap cannot be followed.
    EXPECT_FALSE(grid->canUpdateTo(Costmap(g, robot, params)));
  }
}

}  // namespace
}  // namespace kinonav::test
