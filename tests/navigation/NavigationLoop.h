#pragma once
// The closed loop the navigation tests drive: the true world, a lidar, the costmap updater on the
// known map and a Navigator with the given planners, run against a robot backend (simulated or
// through the bridge).

#include "kinonav/navigation/CostmapUpdater.h"
#include "kinonav/navigation/LidarSensor.h"
#include "kinonav/navigation/Navigator.h"
#include "kinonav/navigation/SimWorld.h"
#include "kinonav/navigation/Simulation.h"

#include <memory>
#include <utility>
#include <vector>

namespace kinonav::test {

struct NavigationLoop {
  RobotModel robot;
  SimWorld world;
  LidarSensor lidar;
  std::unique_ptr<CostmapUpdater> updater;
  std::unique_ptr<Navigator> navigator;
  SimulationSettings settings;

  NavigationLoop(RobotModel robotModel, const OccupancyGrid& known, SimWorld truth, std::unique_ptr<GlobalPlanner> global,
                 std::unique_ptr<LocalPlanner> local, std::vector<NavigationGoal> goals, NavigatorParams params = {},
                 LidarParams lidarParams = {})
      : robot(std::move(robotModel)), world(std::move(truth)), lidar(lidarParams) {
    updater = std::make_unique<CostmapUpdater>(known, robot);
    navigator = std::make_unique<Navigator>(robot, params, LocalPlannerSettings{}, GlobalPlannerSettings{},
                                            std::move(global), std::move(local), std::move(goals));
  }

  SimulationReport run(RobotBackend& backend) {
    Simulation sim(world, robot, lidar, *updater, *navigator, backend, settings);
    return sim.run();
  }
};

}  // namespace kinonav::test
