#pragma once
/// \file
/// A simulated omnidirectional quadruped base that tracks body-frame velocity commands.

#include "kinonav/robot/Odometry.h"
#include "kinonav/robot/RobotModel.h"

#include <cstdint>
#include <random>

namespace kinonav {

/// Parameters of the simulated base.
struct SimulatedQuadrupedParams {
  /// Time constant T of the first-order velocity lag dv/dt = (v_cmd - v) / T [s]; 0 = the
  /// velocity follows the command as fast as the acceleration limits allow.
  double time_constant = 0.15;
  /// Velocity disturbance: each body-frame linear axis receives a Wiener increment of this
  /// intensity [m/s per sqrt(s)], so that with the lag the velocity error is an
  /// Ornstein-Uhlenbeck process of stationary standard deviation linear_noise * sqrt(T / 2).
  double linear_noise = 0.0;
  double angular_noise = 0.0;  ///< the same for the yaw rate [rad/s per sqrt(s)]
  std::uint64_t seed = 1;      ///< seed of the disturbance generator (runs are reproducible)
  double max_substep = 1e-3;   ///< longest integration sub-step [s]
};

/// Planar pose in the world (odometry) frame.
struct PlanarPose {
  double x = 0.0, y = 0.0, yaw = 0.0;
};

/// Omnidirectional legged base on flat ground. Commands (vx, vy, wz) are body-frame velocities;
/// they are clamped to the robot's velocity limits, tracked with a first-order lag whose
/// acceleration is limited per axis by acc_lim_x / acc_lim_y / acc_lim_theta, and the pose is
/// integrated with the exact SE(2) motion of each sub-step. Not thread-safe.
class SimulatedQuadruped {
public:
  /// Throws std::invalid_argument for a negative/non-finite time constant, noise or sub-step.
  explicit SimulatedQuadruped(RobotModel robot, SimulatedQuadrupedParams params = {}, PlanarPose start = {});

  /// Sets the body-frame velocity command (clamped to the robot's limits; non-finite -> 0).
  void setCommand(double vx, double vy, double wz);
  /// Advances the simulation by \p dt seconds (>= 0) in sub-steps of at most max_substep.
  void step(double dt);
  /// Places the robot at \p pose with body-frame velocity (vx, vy, wz) (not clamped: tests
  /// use it to start from a steady state). Time and command are kept.
  void reset(PlanarPose pose, double vx = 0.0, double vy = 0.0, double wz = 0.0);

  double time() const { return time_; }
  PlanarPose pose() const { return pose_; }
  /// Clamped command the base is tracking (body frame).
  double commandVx() const { return cmd_[0]; }
  double commandVy() const { return cmd_[1]; }
  double commandWz() const { return cmd_[2]; }
  /// Current body-frame velocity.
  double vx() const { return vel_[0]; }
  double vy() const { return vel_[1]; }
  double wz() const { return vel_[2]; }
  /// Odometry now: pose, world and body velocity, body-frame linear acceleration (the
  /// deterministic tracking acceleration plus the transport term w x v), stamp = time().
  Odometry odometry() const;
  const RobotModel& robot() const { return robot_; }
  const SimulatedQuadrupedParams& params() const { return params_; }

private:
  /// Body-frame velocity rate the tracking law commands at the current state (per axis).
  void trackingRate(double rate[3]) const;
  void substep(double h);

  RobotModel robot_;
  SimulatedQuadrupedParams params_;
  PlanarPose pose_;
  double time_ = 0.0;
  double cmd_[3] = {0.0, 0.0, 0.0};
  double vel_[3] = {0.0, 0.0, 0.0};
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace kinonav
