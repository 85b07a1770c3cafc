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

}  // namespace
}  // namespace kinonav
