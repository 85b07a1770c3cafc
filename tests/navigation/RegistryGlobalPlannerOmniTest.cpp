// The navigation global planner with the omni planning model (planner.params model: omni): plans
// from the robot's pose and velocity to the goal pose within the body-frame limits.

#include "kinonav/navigation/RegistryGlobalPlanner.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include "TestSupport.h"

#include <gtest/gtest.h>
#include <ompl/util/Console.h>

#include <cmath>

namespace kinonav {
namespace {

TEST(RegistryGlobalPlannerOmni, OmniModelPlansTheGoalPoseWithinTheBodyFrameLimits) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  GlobalPlannerSettings settings;
  settings.hard_constraint = "inscribed";
  settings.params = {{"model", "omni"}};
  RegistryGlobalPlanner planner(robot, settings, "test scenario");
  GlobalPlanRequest request;
  request.costmap = std::make_shared<Costmap>(OccupancyGrid(300, 200, 0.05), robot, CostmapParams{});
  request.start.x = 3.0, request.start.y = 5.0, request.start.yaw = M_PI / 2;
  request.start.vx = 0.0, request.start.vy = 0.3, request.start.wz = 0.1;  // walking forward (+y)
  request.goal.x = 12.0, request.goal.y = 5.0, request.goal.yaw = M_PI;
  request.time_limit = 5.0;
  const GlobalPlanResult result = planner.plan(request);
  ASSERT_TRUE(result.solved) << result.message;
  const Trajectory& t = result.trajectory;
  EXPECT_NEAR(t.front().yaw, M_PI / 2, 1e-9);
  EXPECT_NEAR(t.front().vy, 0.3, 1e-9);
  EXPECT_NEAR(t.front().wz, 0.1, 1e-9);
  EXPECT_LT(std::fabs(angleDifference(t.back().yaw, M_PI)), 0.1 + 1e-9);
  for (const TrajectorySample& s : t.samples()) {
    const BodyVelocity b = toBodyFrame(s);
    ASSERT_LE(std::fabs(b.vy), 1.01 * robot.max_vel_y) << s.t;
    ASSERT_GE(b.vx, -1.01 * robot.max_vel_x_backwards) << s.t;
    ASSERT_LE(std::fabs(s.wz), 1.01 * robot.max_vel_theta) << s.t;
  }
  settings.params = {{"model", "crab"}};
  EXPECT_THROW(RegistryGlobalPlanner(robot, settings, "test scenario"), InputError);
}

TEST(RegistryGlobalPlannerOmni, KinodynamicAStarPlansWithTheOmniModelByDefaultAndIsotropicByName) {
  // A goal 4 m ahead along +x to be reached facing +y: the omni model turns to the goal yaw; the
  // isotropic model (the paper's) plans position only, its yaw follows the direction of travel.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  GlobalPlanRequest request;
  request.costmap = std::make_shared<Costmap>(OccupancyGrid(200, 200, 0.05), robot, CostmapParams{});
  request.start.x = 3.0, request.start.y = 5.0, request.start.yaw = 0.0;
  request.goal.x = 7.0, request.goal.y = 5.0, request.goal.yaw = M_PI / 2;
  request.time_limit = 5.0;
  GlobalPlannerSettings settings;
  settings.hard_constraint = "inscribed";
  const GlobalPlanResult byDefault = RegistryGlobalPlanner(robot, settings, "test scenario").plan(request);
  settings.params = {{"model", "isotropic"}};
  const GlobalPlanResult isotropic = RegistryGlobalPlanner(robot, settings, "test scenario").plan(request);
  ASSERT_TRUE(byDefault.solved) << byDefault.message;
  ASSERT_TRUE(isotropic.solved) << isotropic.message;
  EXPECT_LT(std::fabs(angleDifference(byDefault.trajectory.back().yaw, M_PI / 2)), 0.1 + 1e-9);
  EXPECT_GT(std::fabs(angleDifference(isotropic.trajectory.back().yaw, M_PI / 2)), 1.0);
}


TEST(RegistryGlobalPlannerOmni, StartInsideTheStrictConstraintStillDriftingCanLeave) {
  // Issue 13 (willow_corridor_walker, t = 17.3 s): an evasion ended 0.41 m from the corridor's wall,
  // inside the strict (circumscribed) constraint, the robot still drifting along the wall at
  // 0.11 m/s (braking at 0.37 m/s^2) towards a cell 1.75 cm ahead whose cost is higher (137
  // against 133: a bump in the wall). The relaxed constraint "never closer than now" (below the start
  // cell's cost + 1) left no primitive: coasting enters that cell, braking hard enough to stay out
  // of it walks backwards faster than max_vel_x_backwards by the primitive's end, and the search ran
  // dry after one expansion. The wall and the bump as measured there (0.05 m cells).
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  OccupancyGrid grid(200, 100, 0.05);
  const int col = 150, row = 48;  // the robot's cell
  for (int cx = 0; cx < 200; ++cx)
    for (int cy = 0; cy <= row - 9; ++cy) grid.set(cx, cy, CellState::Occupied);
  for (const int dx : {-8, -6, -3, -2, 10}) grid.set(col + dx, row - 8, CellState::Occupied);
  GlobalPlannerSettings settings;  // the circumscribed hard constraint (the loop's default)
  RegistryGlobalPlanner planner(robot, settings, "test scenario");
  GlobalPlanRequest request;
  request.costmap = std::make_shared<Costmap>(grid, robot, CostmapParams{});
  request.start.x = col * 0.05 + 0.0175, request.start.y = row * 0.05 + 0.03, request.start.yaw = -2.9577;
  request.start.vx = -0.1091, request.start.vy = -0.0203;
  request.start.ax = 0.3593, request.start.ay = 0.0668;
  request.goal.x = 1.0, request.goal.y = 3.0, request.goal.yaw = M_PI;
  request.time_limit = 5.0;
  const std::uint8_t strict = planner.hardCostThreshold(*request.costmap);
  const std::uint8_t here = request.costmap->cost(request.start.x, request.start.y);
  ASSERT_GE(here, strict);
  ASSERT_GT(request.costmap->cost(request.start.x - 0.02, request.start.y), here);
  const GlobalPlanResult result = planner.plan(request);
  ASSERT_TRUE(result.solved) << result.message;
  // Never into the inscribed zone, and the plan's own threshold covers every sample of it.
  for (const TrajectorySample& s : result.trajectory.samples()) {
    ASSERT_LT(request.costmap->cost(s.x, s.y), costs::kInscribed) << s.t;
    ASSERT_LT(request.costmap->cost(s.x, s.y), result.cost_threshold) << s.t;
  }
}

}  // namespace
}  // namespace kinonav
