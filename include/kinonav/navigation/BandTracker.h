#pragma once
/// \file
/// The controller between the band and the robot: turns the latest band into body-frame velocity
/// commands at the command rate, from the estimated state. Two laws (world frame, then rotated into
/// the body and clamped to the robot's limits):
///
/// - "carrot" (default): head for where the band will be one look-ahead T later,
///     v_cmd = (p_band(t + T) - p_est) / T,   wz_cmd = angleDiff(yaw_band(t + T), yaw_est) / T.
///   It is the band's mean velocity over [t, t + T] (feed-forward) plus the current error times 1/T
///   (feedback). Averaging over T also carries the robot through a band whose first interval
///   hesitates (a re-optimised band starts at the robot's own, possibly near-zero, velocity).
/// - "feedforward": v_cmd = v_band(t + T) + k_position (p_band(t) - p_est), likewise for yaw with
///   k_yaw; with T the base's lag time this cancels a first-order velocity lag on ramps.
///
/// Past the band's end the reference is its last pose at rest, so both become pose regulators for
/// the final approach.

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
