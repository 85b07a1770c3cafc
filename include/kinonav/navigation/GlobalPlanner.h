#pragma once
/// \file
/// What the navigator asks of a global planner: a timed trajectory from the robot's current
/// state (pose AND velocity) to a goal at rest, on the current costmap. Implementations adapt the
/// planning layer (RegistryGlobalPlanner); tests may provide their own.

#include "kinonav/collision/StartEscape.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/trajectory/Trajectory.h"

#include <cstdint>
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
  /// The hard constraint the plan was made with (a centre cost below this); 0 = the planner's
  /// hardCostThreshold(). A planner may relax it when the robot itself stands where the strict one
  /// forbids (so that it can leave); the navigator then replans once the robot is clear again.
  int cost_threshold = 0;
  /// Where the plan was not held to the oriented footprint (a start too close to something leaves
  /// through this disc with its centre constraint alone); radius 0 = nowhere.
  StartEscape escape;
};

class GlobalPlanner {
public:
  virtual ~GlobalPlanner() = default;
  /// A short name for reports ("kinodynamic_astar").
  virtual std::string name() const = 0;
  /// Plans; may throw (the navigator catches everything and stops the robot).
  virtual GlobalPlanResult plan(const GlobalPlanRequest& request) = 0;
  /// The hard constraint the planner holds its plans to on \p costmap: a centre position is valid
  /// when its cell cost is below this. The navigator checks the remaining plan with the same value,
  /// so a fresh plan is never "blocked" on the costmap it was made on.
  virtual std::uint8_t hardCostThreshold(const Costmap& costmap) const {
    (void)costmap;
    return costs::kInscribed;
  }
  /// Whether the plan sample \p s is blocked on \p costmap, for a plan held to the centre cost
  /// \p threshold and leaving through \p escape: by default its centre's cell cost reaches the
  /// threshold; a planner that also holds the footprint checks it too.
  virtual bool sampleBlocked(const Costmap& costmap, const TrajectorySample& s, int threshold,
                             const StartEscape& escape) const {
    (void)escape;
    return costmap.cost(s.x, s.y) >= threshold;
  }
};

}  // namespace kinonav
