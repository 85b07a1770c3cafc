#pragma once
/// \file
/// The controller between the band and the robot: turns the latest band into body-frame velocity
/// commands at the command rate, from the estimated state.
///
/// Tracking law (feed-forward + proportional feedback, world frame, then rotated into the body):
///   v_cmd  = v_band(t + lookahead) + k_position (p_band(t) - p_est)
///   wz_cmd = wz_band(t + lookahead) + k_yaw angleDiff(yaw_band(t), yaw_est)
/// The look-ahead feeds forward the velocity the band wants one lag time later, which cancels the
/// base's first-order velocity lag on ramps; the feedback pulls the robot back onto the band
/// between re-optimisations (the band itself is re-planned from the estimated state every local
/// cycle, so the errors it corrects stay small). Past the band's end the reference is its last
/// pose at rest, so the law becomes a pose regulator for the final approach. Commands are clamped
/// to the robot's limits.

#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

namespace kinonav {

class BandTracker {
public:
  BandTracker(RobotModel robot, ControllerSettings settings);

  /// A new band (absolute times); replaces the old one.
  void setBand(Trajectory band) { band_ = std::move(band); }
  void clear() { band_ = Trajectory(); }
  bool hasBand() const { return !band_.empty(); }
  const Trajectory& band() const { return band_; }

  /// Body-frame command for the estimated \p state at time state.t; zero without a band.
  BodyVelocity command(const TrajectorySample& state) const;

private:
  RobotModel robot_;
  ControllerSettings settings_;
  Trajectory band_;
};

}  // namespace kinonav
