#include "kinonav/map/Costmap.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kinonav;

namespace {
RobotModel squareRobot(double half) {
  RobotModel r;
  r.name = "sq";
  r.max_vel_x = r.acc_lim_x = 1.0;
  r.footprint = {{half, half}, {-half, half}, {-half, -half}, {half, -half}};
  return r;
}
}  // namespace

TEST(DistanceField, SingleObstacleIsEuclidean) {
  OccupancyGrid g(21, 11, 0.1);
  g.set(10, 5, CellState::Occupied);
  const DistanceField f(g, {true, false});
  for (int y = 0; y < 11; ++y)
    for (int x = 0; x < 21; ++x) EXPECT_NEAR(f.cellDistance(x, y), 0.1 * std::hypot(x - 10, y - 5), 1e-5);
}

TEST(DistanceField, BorderActsAsObstacleWhenAsked) {
  OccupancyGrid g(9, 9, 1.0);
  const DistanceField f(g);
  EXPECT_NEAR(f.cellDistance(0, 4), 1.0, 1e-6);  // the ring cell at x = -1
  EXPECT_NEAR(f.cellDistance(4, 4), 5.0, 1e-6);
  const DistanceField open(g, {true, false});
  EXPECT_GT(open.cellDistance(4, 4), 1e6);  // no obstacle at all
}

TEST(DistanceField, InterpolatesBetweenCentres) {
  OccupancyGrid g(10, 1, 1.0);
  g.set(0, 0, CellState::Occupied);
  const DistanceField f(g, {true, false});
  Eigen::Vector2d grad;
  EXPECT_NEAR(f.interpolate(3.0, 0.5, &grad), 2.5, 1e-6);  // halfway between centres 2.5 and 3.5 -> 2.5
  EXPECT_NEAR(grad.x(), 1.0, 1e-6);
  EXPECT_EQ(f.interpolate(-1.0, 0.5), 0.0);
}

TEST(Costmap, Nav2ValuesAndSoftCost) {
  OccupancyGrid g(80, 80, 0.05);
  g.set(40, 40, CellState::Occupied);
  g.set(0, 0, CellState::Unknown);
  CostmapParams p;
  p.inflation_radius = 0.5;
  p.cost_scaling_factor = 4.0;
  p.c_max = 2.0;
  const Costmap cm(g, squareRobot(0.1), p);
  EXPECT_NEAR(cm.l1(), 0.1, 1e-12);
  EXPECT_EQ(cm.cellCost(40, 40), costs::kLethal);
  EXPECT_EQ(cm.cellCost(42, 40), costs::kInscribed);  // 0.10 m <= l1
  EXPECT_EQ(cm.cellCost(0, 0), costs::kLethal);       // unknown is an obstacle by default
  const int c = cm.cellCost(45, 40);                  // 0.25 m
  EXPECT_EQ(c, static_cast<int>(252 * std::exp(-4.0 * (0.25 - 0.1))));
  EXPECT_EQ(cm.cellCost(40, 55), costs::kFree);       // 0.75 m > l2
  EXPECT_EQ(cm.cost(-1.0, 0.5), costs::kLethal);      // out of map
  EXPECT_DOUBLE_EQ(cm.softCostAtDistance(0.05), 2.0);
  EXPECT_NEAR(cm.softCostAtDistance(0.3), 2.0 * std::exp(-4.0 * 0.2), 1e-12);
  EXPECT_DOUBLE_EQ(cm.softCostAtDistance(0.5), 0.0);

  CostmapParams q = p;
  q.unknown_is_obstacle = false;
  const Costmap open(g, squareRobot(0.1), q);
  EXPECT_EQ(open.cellCost(0, 0), costs::kUnknown);
}
