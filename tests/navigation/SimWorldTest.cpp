#include "kinonav/navigation/SimWorld.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

using namespace kinonav;

namespace {
std::vector<Eigen::Vector2d> footprintAt(double x, double y, double yaw) {
  return Shape::box({x, y}, 0.6, 0.4, yaw).vertices();
}

/// Brute force over every occupied cell of the grid (and a ring outside it).
double bruteClearance(const OccupancyGrid& g, const std::vector<Eigen::Vector2d>& fp) {
  double best = std::numeric_limits<double>::infinity();
  for (int cy = -1; cy <= g.height(); ++cy)
    for (int cx = -1; cx <= g.width(); ++cx) {
      if (g.at(cx, cy) != CellState::Occupied) continue;
      const Eigen::Vector2d lo(g.originX() + cx * g.resolution(), g.originY() + cy * g.resolution());
      best = std::min(best, geometry::polygonBoxDistance(fp, lo, lo + Eigen::Vector2d::Constant(g.resolution())));
    }
  return best;
}
}  // namespace

TEST(SimWorld, EditsChangeOnlyTheTruth) {
  OccupancyGrid known(40, 40, 0.1);
  known.set(5, 5, CellState::Occupied);
  known.set(30, 30, CellState::Unknown);
  SimWorld world(known, UnknownTruth::Free);
  world.addObstacle(Shape::box({2.0, 2.0}, 0.4, 0.4));   // cells 18..21
  world.removeRegion(Shape::disc({0.55, 0.55}, 0.1));
  EXPECT_EQ(world.knownMap().at(5, 5), CellState::Occupied);
  EXPECT_EQ(world.trueGrid().at(5, 5), CellState::Free);
  EXPECT_EQ(world.trueGrid().at(30, 30), CellState::Free);
  EXPECT_EQ(world.knownMap().at(20, 20), CellState::Free);
  for (int y = 18; y <= 21; ++y)
    for (int x = 18; x <= 21; ++x) EXPECT_EQ(world.trueGrid().at(x, y), CellState::Occupied) << x << "," << y;
  EXPECT_EQ(world.trueGrid().at(17, 20), CellState::Free);
  EXPECT_EQ(world.trueGrid().at(22, 20), CellState::Free);
  EXPECT_EQ(world.trueGrid().count(CellState::Occupied), 16u);
  const SimWorld pessimistic(known, UnknownTruth::Occupied);
  EXPECT_EQ(pessimistic.trueGrid().at(30, 30), CellState::Occupied);
}

TEST(SimWorld, ClearanceAndCollisionMatchBruteForce) {
  std::mt19937 rng(21);
  OccupancyGrid known(60, 50, 0.1, -1.0, -1.0);
  std::uniform_int_distribution<int> cx(0, 59), cy(0, 49);
  for (int k = 0; k < 60; ++k) known.set(cx(rng), cy(rng), CellState::Occupied);
  const SimWorld world(known);
  std::uniform_real_distribution<double> ux(-1.2, 5.2), uy(-1.2, 4.2), ua(-M_PI, M_PI);
  int collisions = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const auto fp = footprintAt(ux(rng), uy(rng), ua(rng));
    const double brute = bruteClearance(world.trueGrid(), fp);
    EXPECT_EQ(world.footprintCollides(fp, 0.0), brute <= 0.0) << trial;
    EXPECT_NEAR(world.clearance(fp, 0.0, 0.8), std::min(brute, 0.8), 1e-12) << trial;
    collisions += brute <= 0.0;
  }
  EXPECT_GT(collisions, 20);
  EXPECT_LT(collisions, 380);
}

TEST(SimWorld, MovingObstaclesCollideAtTheirCurrentPosition) {
  SimWorld world(OccupancyGrid(100, 100, 0.1));
  world.addMovingObstacle(MovingObstacle::constantVelocity("m", Shape::disc({0, 0}, 0.5), {2.0, 5.0}, {1.0, 0.0}));
  const auto fp = footprintAt(5.0, 5.0, 0.0);  // x in [4.7, 5.3]
  EXPECT_FALSE(world.footprintCollides(fp, 0.0));
  EXPECT_NEAR(world.clearance(fp, 0.0, 5.0), 4.7 - 2.5, 1e-12);
  EXPECT_TRUE(world.footprintCollides(fp, 2.3));   // disc reaches x = 4.8
  EXPECT_FALSE(world.footprintCollides(fp, 1.9));  // disc front at 4.4
  EXPECT_NEAR(world.clearance(fp, 1.9, 5.0), 0.3, 1e-12);
  EXPECT_EQ(world.clearance(fp, 2.3, 5.0), 0.0);
}

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/MapIO.h"

#include "BoxRobot.h"
#include "TestSupport.h"

TEST(SimWorld, RefereeAgreesWithTheCollisionLayer) {
  // Two independent exact checks (this referee's polygon-square test and the collision layer's FCL
  // boxes) on the bundled polygon world, with an obstacle added.
  SimWorld world(loadMap(test::sourcePath("maps/polygon_world_30m.yaml")));
  world.addObstacle(Shape::box({10.0, 4.0}, 1.0, 1.0, 0.3));
  RobotModel robot;
  robot.name = "r";
  robot.max_vel_x = robot.acc_lim_x = robot.max_vel_theta = robot.acc_lim_theta = 1.0;
  robot.footprint = test::boxFootprint();
  const Costmap truthCostmap(world.trueGrid(), robot);
  const FootprintChecker checker(truthCostmap, robot, {std::nullopt, false});
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(0.0, 30.0), ua(-M_PI, M_PI);
  int collisions = 0;
  for (int trial = 0; trial < 3000; ++trial) {
    const double x = u(rng), y = u(rng), yaw = ua(rng);
    const bool mine = world.footprintCollides(robot.footprintAt(x, y, yaw), 0.0);
    EXPECT_EQ(mine, checker.inCollision(x, y, yaw)) << x << ", " << y << ", " << yaw;
    collisions += mine;
    if (!mine && trial % 10 == 0) {
      EXPECT_NEAR(world.clearance(robot.footprintAt(x, y, yaw), 0.0, 2.0), std::min(2.0, checker.signedDistance(x, y, yaw)),
                  1e-6);
    }
  }
  EXPECT_GT(collisions, 300);
}
