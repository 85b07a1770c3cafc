// RegistryGlobalPlanner with a geometric front end: its path is timed under the limit model named
// by the planner parameter `model` (isotropic by default, the paper's model), checked on the
// returned trajectory's own samples.
#include "kinonav/navigation/RegistryGlobalPlanner.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/OccupancyGrid.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace kinonav;

namespace {

RobotModel jueying() { return RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml")); }

/// Grid A* across an empty 12 m x 12 m map on the diagonal, 0.05 m cells, between cell centres: a
/// straight 8-connected path of 11.3 m, where the isotropic box allows sqrt(2) acc_lim_x along it.
GlobalPlanResult planDiagonal(const RobotModel& robot, const std::map<std::string, std::string>& params) {
  GlobalPlannerSettings settings;
  settings.name = "grid_astar";
  settings.params = params;
  RegistryGlobalPlanner planner(robot, settings, "test");
  GlobalPlanRequest request;
  request.costmap = std::make_shared<const Costmap>(OccupancyGrid(240, 240, 0.05), robot);
  request.start.x = 2.025;
  request.start.y = 2.025;
  request.start.yaw = 0.785;
  request.goal.x = 10.025;
  request.goal.y = 10.025;
  request.goal.yaw = 0.785;
  request.time_limit = 5.0;
  return planner.plan(request);
}

}  // namespace

TEST(RegistryGlobalPlanner, GridAStarIsTimedUnderTheRobotFrameLimitsByDefaultAndIsotropicByName) {
  const RobotModel robot = jueying();
  const double L = 8.0 * std::sqrt(2.0), v = robot.max_vel_x;
  // Default: the robot-frame limits the loop's default front end plans under (tangential acc_lim_x
  // along the path, centripetal acc_lim_y), the fair baseline of issue 13 item 3.
  const GlobalPlanResult omni = planDiagonal(robot, {});
  ASSERT_TRUE(omni.solved) << omni.message;
  EXPECT_NEAR(omni.trajectory.duration(), L / v + v / robot.acc_lim_x, 0.06);  // 0.05 s samples
  for (const auto& s : omni.trajectory.samples()) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    ASSERT_LE(std::abs(c * s.ax + sn * s.ay), robot.acc_lim_x * (1 + 1e-9));
    ASSERT_LE(std::abs(-sn * s.ax + c * s.ay), robot.acc_lim_y * (1 + 1e-9));
  }
  // "model: isotropic", the paper's: rest to rest on a diagonal line, a = sqrt(2) acc_lim_x along it
  // (each axis at acc_lim_x), so faster here.
  const GlobalPlanResult iso = planDiagonal(robot, {{"model", "isotropic"}});
  ASSERT_TRUE(iso.solved) << iso.message;
  const double a = std::sqrt(2.0) * robot.acc_lim_x;
  EXPECT_NEAR(iso.trajectory.duration(), L / v + v / a, 0.06);
  for (const auto& s : iso.trajectory.samples()) {
    ASSERT_LE(std::hypot(s.vx, s.vy), v * (1 + 1e-9));
    ASSERT_LE(std::max(std::abs(s.ax), std::abs(s.ay)), robot.acc_lim_x * (1 + 1e-9));
  }
}

TEST(RegistryGlobalPlanner, UnknownTimingModelIsAnInputError) {
  try {
    planDiagonal(jueying(), {{"model", "tank"}});
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    const std::string what = e.what();
    for (const char* part : {"test", "planner.params.model", "tank"}) EXPECT_NE(what.find(part), std::string::npos) << what;
  }
}
