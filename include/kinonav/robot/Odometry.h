#pragma once
/// \file
/// Odometry of a legged robot's base, as a robot (real or simulated) reports it.

namespace kinonav {

/// One odometry report. World frame: the robot's odometry frame (REP-103, z up); body frame:
/// x forward, y left, z up. Angles in radians, rates in rad/s, everything else SI.
struct Odometry {
  double stamp = 0.0;  ///< time of the measurement on the reporting clock [s]
  double roll = 0.0, pitch = 0.0, yaw = 0.0;                ///< orientation (ZYX Euler)
  double roll_rate = 0.0, pitch_rate = 0.0, yaw_rate = 0.0;  ///< body angular rates
  /// Linear acceleration of the base expressed in the body frame, gravity excluded
  /// (R^T * d(v_world)/dt): what an IMU reads minus gravity.
  double ax = 0.0, ay = 0.0, az = 0.0;
  double x = 0.0, y = 0.0, z = 0.0;                          ///< world position
  double vx_world = 0.0, vy_world = 0.0, vz_world = 0.0;     ///< world-frame velocity
  double vx_body = 0.0, vy_body = 0.0, vz_body = 0.0;        ///< body-frame velocity
};

}  // namespace kinonav
