#pragma once
/// \file
/// What the navigator asks of a global planner: a timed trajectory from the robot's current
/// state (pose AND velocity) to a goal at rest, on the current costmap. Implementations adapt the
/// planning layer (RegistryGlobalPlanner); tests may provide their own.

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/trajectory/Trajectory.h"

#include <memory>
#include <string>

namespace kinonav {

struct GlobalPlanRequest {
  std::shared_ptr<const Costmap> costmap;
  TrajectorySample start;  ///< estimated state: pose, world-frame velocity, yaw rate
  NavigationGoal goal;
  double time_limit = 1.0;  ///< wall-clock budget [s]
};

struct GlobalPlanResult {
  bool solved = false;       ///< a trajectory reaching the goal (within the planner's tolerance)
  Trajectory trajectory;     ///< times from 0 at the start state
  std::string message;       ///< why it failed, or notes (e.g. "approximate")
};

class GlobalPlanner {
public:
  virtual ~GlobalPlanner() = default;
  /// A short name for reports ("kinodynamic_astar").
  virtual std::string name() const = 0;
  /// Plans; may throw (the navigator catches everything and stops the robot).
  virtual GlobalPlanResult plan(const GlobalPlanRequest& request) = 0;
};

}  // namespace kinonav
