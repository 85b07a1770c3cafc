#pragma once
// kinonav plan --optimize teb: the TEB post-optimizer (paper §IV) behind the front end, its options
// and its picture (the map with the footprint along the refined path, and the body-frame velocity
// profile against the robot's limits).

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <string>
#include <vector>

namespace kinonav::cli {

/// The TEB configuration of `--teb-model` (auto|omni|diff) and `--teb-param KEY=VALUE` options;
/// bad values are InputErrors naming the option.
TebConfig tebConfigFromOptions(const std::string& model, const std::vector<std::string>& params);

/// One picture (PNG and SVG at \p base + ".png" / ".svg"): the costmap with the front end's path
/// (thin, dashed), the refined trajectory coloured by speed, footprints along it and the markers;
/// below it vx, vy and the yaw rate over time with the robot's limits.
void drawTebPlan(const std::string& base, const Costmap& costmap, const RobotModel& robot, const Trajectory& frontEnd,
                 const Trajectory& refined, const std::vector<double>& start, const std::vector<double>& goal,
                 const std::vector<ViaPoint>& via, const std::string& title, double maxSpeed);

}  // namespace kinonav::cli
