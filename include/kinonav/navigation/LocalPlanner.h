#pragma once
/// \file
/// What the navigator asks of a local planner at every cycle: a band (timed trajectory with yaw)
/// from the robot's current state along a piece of the global trajectory. Implemented by
/// TebLocalPlanner (TebOptimizer with warm start); tests may provide their own.

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/trajectory/Trajectory.h"

#include <memory>
#include <string>

namespace kinonav {

struct LocalPlanRequest {
  std::shared_ptr<const Costmap> costmap;
  TrajectorySample start;    ///< estimated state at the cycle time (start.t)
  Trajectory reference;      ///< the global trajectory over the horizon, times shifted to start at start.t
  /// True when the reference ends at the goal: the band must end there at rest with goal.yaw.
  bool ends_at_goal = false;
  NavigationGoal goal;
  double time_budget = 0.05;  ///< wall-clock budget [s]
};

struct LocalPlanResult {
  bool ok = false;
  Trajectory band;      ///< absolute times, from start.t
  std::string message;  ///< why it failed
};

class LocalPlanner {
public:
  virtual ~LocalPlanner() = default;
  virtual std::string name() const = 0;
  /// Optimises; may throw (the navigator catches everything and stops the robot).
  virtual LocalPlanResult optimize(const LocalPlanRequest& request) = 0;
  /// Forget any warm start (a new global plan or goal).
  virtual void reset() {}
};

}  // namespace kinonav
