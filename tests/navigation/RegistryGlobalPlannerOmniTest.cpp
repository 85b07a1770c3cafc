// The navigation global planner with the omni planning model (planner.params model: omni): plans
// from the robot's pose and velocity to the goal pose within the body-frame limits.

#include "kinonav/navigation/RegistryGlobalPlanner.h"

#include "kinonav/collision/FootprintChecker.h"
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
  GlobalPlannerSettings settings;
  settings.hard_constraint = "circumscribed";  // the paper's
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

TEST(RegistryGlobalPlannerOmni, FootprintConstraintPassesACorridorTheCircumscribedDiscCannot) {
  // A 1 m thick wall across an 8 m x 6 m map with a 0.75 m wide corridor through it: the Jueying
  // (0.6 m x 0.4 m) walks it lengthwise with 0.175 m on each side; its circumscribed disc (0.72 m
  // across) plus half a cell diagonal and the 5 cm margin on each side does not fit. "footprint"
  // holds the footprint at the planned yaw clear by the margin (exact FCL distance checked here), and
  // the navigator's blocked check passes the fresh plan on its own costmap, blocks it once a box
  // stands in the corridor, and a start whose footprint is too close leaves through the escape.
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  OccupancyGrid grid(160, 120, 0.05);
  for (int cx = 70; cx < 90; ++cx)
    for (int cy = 0; cy < 120; ++cy)
      if (cy < 53 || cy >= 68) grid.set(cx, cy, CellState::Occupied);  // the corridor: y in [2.65, 3.4)
  const auto costmap = std::make_shared<Costmap>(grid, robot, CostmapParams{});
  GlobalPlanRequest request;
  request.costmap = costmap;
  request.start.x = 1.5, request.start.y = 3.025, request.start.yaw = 0.0;
  request.goal.x = 6.5, request.goal.y = 3.025, request.goal.yaw = 0.0;
  request.time_limit = 5.0;
  GlobalPlannerSettings settings;
  settings.hard_constraint = "circumscribed";  // the paper's
  EXPECT_FALSE(RegistryGlobalPlanner(robot, settings, "test scenario").plan(request).solved);
  settings.hard_constraint = "footprint";
  RegistryGlobalPlanner planner(robot, settings, "test scenario");
  ASSERT_TRUE(planner.holdsFootprint());
  EXPECT_EQ(planner.hardCostThreshold(*costmap), costs::kInscribed);
  const GlobalPlanResult result = planner.plan(request);
  ASSERT_TRUE(result.solved) << result.message;
  EXPECT_EQ(result.escape.radius, 0.0);
  const FootprintChecker exact(*costmap, robot);
  for (const TrajectorySample& s : result.trajectory.samples()) {
    ASSERT_GE(exact.signedDistance(s.x, s.y, s.yaw), settings.hard_margin - 1e-9) << s.t;
    ASSERT_FALSE(planner.sampleBlocked(*costmap, s, result.cost_threshold, result.escape)) << s.t;
  }
  OccupancyGrid boxed = grid;
  boxed.set(80, 60, CellState::Occupied);  // in the corridor, 0.2 m off its axis
  const Costmap withBox(boxed, robot, CostmapParams{});
  bool blocked = false;
  for (const TrajectorySample& s : result.trajectory.samples())
    blocked = blocked || planner.sampleBlocked(withBox, s, result.cost_threshold, result.escape);
  EXPECT_TRUE(blocked);
  // Standing sideways at the corridor's mouth, 0.15 m off its axis: the footprint is 3 cm from the
  // wall, closer than the margin allows; the plan leaves through the escape disc.
  request.start.x = 3.27, request.start.y = 3.175, request.start.yaw = M_PI / 2;
  ASSERT_TRUE(exact.signedDistance(request.start.x, request.start.y, request.start.yaw) < settings.hard_margin);
  const GlobalPlanResult escaped = planner.plan(request);
  ASSERT_TRUE(escaped.solved) << escaped.message;
  EXPECT_GT(escaped.escape.radius, 0.0);
  for (const TrajectorySample& s : escaped.trajectory.samples()) {
    ASSERT_FALSE(exact.inCollision(s.x, s.y, s.yaw)) << s.t;
    ASSERT_FALSE(planner.sampleBlocked(*costmap, s, escaped.cost_threshold, escaped.escape)) << s.t;
  }
}

}  // namespace
}  // namespace kinonav
