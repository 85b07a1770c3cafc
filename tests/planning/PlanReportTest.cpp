// PlanReport for geometric solves: lengths, timing, effort and clearance against closed forms.

#include "kinonav/planning/PlanReport.h"

#include "kinonav/common/InputError.h"
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/QueryCheck.h"
#include "SmallGrids.h"

#include <ompl/util/Console.h>
#include <gtest/gtest.h>

#include <cmath>

namespace kinonav {
namespace {

RobotModel pointRobot() {
  RobotModel r;
  r.name = "point";
  r.max_vel_x = 1.0;
  r.acc_lim_x = 0.5;
  r.acc_lim_y = 0.5;
  r.max_vel_theta = 1.0;
  return r;
}

/// 10 m x 10 m, 0.1 m cells, a wall x in [4, 6) for y < 8.
std::shared_ptr<const Costmap> wallMap() {
  OccupancyGrid g(100, 100, 0.1);
  test::occupyCells(g, 40, 0, 60, 80);
  return std::make_shared<Costmap>(g, pointRobot(), CostmapParams{});
}

PlanReport planGrid(const std::shared_ptr<const Costmap>& costmap, double sx, double sy, double gx, double gy) {
  const GeometricSetup setup = makeGeometricSetup(costmap, pointRobot());
  setup.setStartAndGoal(sx, sy, 0.0, gx, gy, 0.0, 0.05);
  auto planner = std::make_shared<GridAStar>(setup.simple->getSpaceInformation());
  setup.simple->setPlanner(planner);
  return solveAndReport(setup, 5.0, SpeedLimits::fromRobot(pointRobot()));
}

TEST(PlanReport, GeometricStraightLineHasTheTrapezoidsClosedForm) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  // 3 m along y at x = 1.05 (a column of cell centres): accelerate at 0.5 m/s^2 to 1 m/s over
  // 1 m (2 s), cruise 1 m (1 s), brake 1 m (2 s). Effort J = a^2 (2 + 2) = 1.
  const PlanReport r = planGrid(wallMap(), 1.05, 1.05, 1.05, 4.05);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.reason;
  EXPECT_TRUE(r.reason.empty());
  EXPECT_NEAR(r.length_m, 3.0, 1e-9);
  EXPECT_NEAR(r.trajectory_length_m, 3.0, 1e-6);
  EXPECT_NEAR(r.cost, 3.0, 1e-9);  // OMPL's default objective: path length
  EXPECT_NEAR(r.duration_s, 5.0, 1e-6);
  EXPECT_NEAR(r.effort, 1.0, 1e-2);
  EXPECT_NEAR(r.trajectory.duration(), 5.0, 1e-6);
  EXPECT_NEAR(r.trajectory.front().y, 1.05, 1e-12);
  EXPECT_NEAR(r.trajectory.back().y, 4.05, 1e-12);
  EXPECT_NEAR(r.min_clearance_m, wallMap()->distance(1.05, 1.05), 1e-9);
  EXPECT_GT(r.expansions, 0u);
  EXPECT_GT(r.samples, 0u);
  EXPECT_FALSE(r.tree.empty());
}

TEST(PlanReport, GeometricPathAroundAWallKeepsTheGridLength) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto costmap = wallMap();
  const PlanReport r = planGrid(costmap, 2.05, 2.05, 8.05, 2.05);
  ASSERT_EQ(r.status, PlanStatus::Exact) << r.reason;
  // Over the wall's top (y >= 8): the octile length through the cell centres is at least the
  // Euclidean detour via the wall's top corners, and the blended trajectory is a little shorter.
  const double detour = std::hypot(4.0 - 2.05, 8.0 - 2.05) + 2.0 + std::hypot(8.05 - 6.0, 8.0 - 2.05);
  EXPECT_GT(r.length_m, detour);
  EXPECT_LT(r.trajectory_length_m, r.length_m);
  EXPECT_GT(r.trajectory_length_m, r.length_m - 0.5);
  const SpeedLimits limits = SpeedLimits::fromRobot(pointRobot());
  for (const TrajectorySample& s : r.trajectory.samples()) {
    EXPECT_LE(std::hypot(s.vx, s.vy), limits.max_speed + 1e-9);
    EXPECT_LE(std::fabs(s.wz), limits.max_yaw_rate + 1e-6);
    EXPECT_LT(costmap->cost(s.x, s.y), costs::kInscribed);
  }
}

TEST(PlanReport, UnreachableGoalIsAnApproximatePathWithItsReason) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  OccupancyGrid g(50, 50, 0.1);
  for (int y = 0; y < 50; ++y) g.set(25, y, CellState::Occupied);  // a closed wall
  const auto costmap = std::make_shared<Costmap>(g, pointRobot(), CostmapParams{});
  const PlanReport r = planGrid(costmap, 1.05, 1.05, 4.05, 1.05);
  ASSERT_EQ(r.status, PlanStatus::Approximate);
  EXPECT_NE(r.reason.find("unreachable"), std::string::npos) << r.reason;
  // The path ends in the cell nearest the goal, next to the wall at x = 2.5.
  EXPECT_NEAR(r.trajectory.back().x, 2.45, 1e-9);
  EXPECT_NEAR(r.goal_distance, 4.05 - 2.45, 1e-6);
}

TEST(QueryCheck, NamesTheFieldAndTheExtent) {
  const OccupancyGrid g(40, 20, 0.5, -1.0, 2.0);  // [-1, 19] x [2, 12]
  EXPECT_NO_THROW(checkQuery(g, 0.0, 3.0, 18.9, 11.9, 0.1, "q"));
  try {
    checkQuery(g, 0.0, 1.0, 5.0, 5.0, 0.1, "query.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("query.yaml"), std::string::npos) << what;
    EXPECT_NE(what.find("start"), std::string::npos) << what;
    EXPECT_NE(what.find("[-1, 19] x [2, 12]"), std::string::npos) << what;
  }
  EXPECT_THROW(checkQuery(g, 0.0, 3.0, 19.5, 5.0, 0.1, "q"), InputError);
  EXPECT_THROW(checkQuery(g, std::nan(""), 3.0, 5.0, 5.0, 0.1, "q"), InputError);
  EXPECT_THROW(checkQuery(g, 0.0, 3.0, 5.0, 5.0, 0.0, "q"), InputError);
  EXPECT_THROW(checkQuery(g, 0.0, 3.0, 5.0, 5.0, INFINITY, "q"), InputError);
  EXPECT_EQ(numberText(0.1), "0.1");
  EXPECT_EQ(numberText(1e-5), "1e-05");
}

}  // namespace
}  // namespace kinonav
