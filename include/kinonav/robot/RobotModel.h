#pragma once
/// \file
/// Kinodynamic limits and footprint of a legged robot, with teb_local_planner's parameter names.

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav {

/// Per-axis sign applied by the driver bridge before a command leaves for the robot
/// (vendors' bridges disagree on conventions; see docs/driver-protocol.md).
struct AxisSigns {
  int vx = 1;
  int vy = 1;
  int wz = 1;
};

/// A robot's limits and footprint in its body frame (REP-103: x forward, y left).
/// All limits are magnitudes (>= 0). A robot is omnidirectional when max_vel_y > 0.
struct RobotModel {
  std::string name;
  double max_vel_x = 0.0;            ///< forward speed limit [m/s]
  double max_vel_x_backwards = 0.0;  ///< backward speed limit (magnitude) [m/s]
  double max_vel_y = 0.0;            ///< lateral speed limit [m/s]; 0 = not omnidirectional
  double max_vel_theta = 0.0;        ///< yaw rate limit [rad/s]
  double max_vel_trans = 0.0;        ///< total planar speed limit [m/s]; 0 = none beyond the per-axis ones
  double acc_lim_x = 0.0;            ///< forward/backward acceleration limit [m/s^2]
  double acc_lim_y = 0.0;            ///< lateral acceleration limit [m/s^2]
  double acc_lim_theta = 0.0;        ///< yaw acceleration limit [rad/s^2]
  /// Footprint polygon (counter-clockwise or clockwise) in the body frame. Empty with
  /// footprint_radius == 0 means a point robot.
  std::vector<Eigen::Vector2d> footprint;
  double footprint_radius = 0.0;     ///< circular footprint when the polygon is empty
  AxisSigns driver_signs;            ///< sign table for the driver bridge
  std::string source;                ///< file it was read from (for messages)

  /// Reads and validates a robot file; every problem is an InputError naming file and field.
  static RobotModel fromYaml(const std::string& path);
  /// Checks every field; throws InputError naming \p source (the file) and the field.
  void validate() const;

  bool isOmnidirectional() const { return max_vel_y > 0.0; }
  bool isPoint() const { return footprint.empty() && footprint_radius == 0.0; }
  /// Largest speed the robot can reach in any direction (for sampling resolutions).
  double maxSpeed() const;
  /// Radius of the largest circle centred at the body origin inside the footprint (l1 of eq. 15).
  double inscribedRadius() const;
  /// Radius of the smallest circle centred at the body origin containing the footprint.
  double circumscribedRadius() const;
  /// Footprint vertices transformed to world pose (x, y, yaw); a circle is approximated by 16 vertices.
  std::vector<Eigen::Vector2d> footprintAt(double x, double y, double yaw) const;
};

}  // namespace kinonav
