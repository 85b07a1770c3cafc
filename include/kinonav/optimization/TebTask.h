#pragma once
/// \file
/// What a TEB run must do besides following its initial path: via points (optionally facing a
/// heading and holding there for a while) and the goal heading.

#include <optional>
#include <string>
#include <vector>

namespace kinonav {

/// A point the band must pass, in order.
struct ViaPoint {
  double x = 0.0, y = 0.0;
  std::optional<double> yaw;  ///< heading to have there [rad]; free if absent
  double dwell = 0.0;         ///< time to stand still there [s]; the band holds the pose that long
};

/// A world-frame velocity (REP-103) with the yaw rate.
struct PlanarVelocity {
  double vx = 0.0, vy = 0.0, wz = 0.0;
};

struct TebTask {
  std::vector<ViaPoint> via_points;
  /// The robot's heading at the start; absent: the input's first yaw.
  std::optional<double> start_yaw;
  /// Heading at the goal; absent: free (optimised), unless goal_yaw_from_input.
  std::optional<double> goal_yaw;
  /// Without goal_yaw, hold the input's last yaw at the goal (SE(2) paths carry a real goal heading;
  /// a front end's tangent yaw is not one).
  bool goal_yaw_from_input = false;
  /// The measured start velocity; absent: the input's first sample's (vx, vy, wz). A front end that
  /// plans position only has no meaningful yaw rate there: give it.
  std::optional<PlanarVelocity> start_velocity;
  /// The goal velocity; absent: the input's last sample's.
  std::optional<PlanarVelocity> goal_velocity;
  /// The band's end is a horizon, not a goal: no velocity is imposed there (teb_local_planner's
  /// free_goal_vel). Otherwise the input's last velocity (usually rest) is the goal velocity.
  bool free_goal_velocity = false;

  /// Parses "X,Y[,YAW[,DWELL]]" (the CLI's --via); errors name \p source and the text.
  static ViaPoint parseViaPoint(const std::string& text, const std::string& source = "--via");
};

}  // namespace kinonav
