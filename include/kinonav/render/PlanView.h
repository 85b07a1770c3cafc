#pragma once
/// \file
/// The viewer's data for one planning query (`kinonav plan`): the costmap, the robot, the planned
/// trajectory (and the front end's before a back end refined it), start, goal and via points, and
/// the plan's summary. A query without a solution is a view too: it says so and shows the query.

#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <string>
#include <vector>

namespace kinonav {

struct PlanViewInput {
  const Costmap* costmap = nullptr;
  const RobotModel* robot = nullptr;
  Trajectory trajectory;                 ///< the result; empty when there is no solution
  Trajectory front_end;                  ///< the front end's trajectory before refinement (optional)
  std::vector<double> start, goal;       ///< x, y[, yaw[, vx, vy]] and x, y[, yaw]
  std::vector<std::vector<double>> via;  ///< x, y[, yaw[, dwell]] each
  std::string title;
  std::string status;                    ///< "exact", "approximate", "no solution", ...
  std::string reason;                    ///< why it is not exact (empty when it is)
  std::string summary_json;              ///< plan.json's object (or empty)
};

/// {"kind": "plan", "title", "status", "reason", "map", "robot", "trajectory", "front_end",
///  "start", "goal", "via", "summary"} as JSON text. Throws std::invalid_argument without a
/// costmap or robot.
std::string planViewJson(const PlanViewInput& input);

}  // namespace kinonav
