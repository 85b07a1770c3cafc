#pragma once
// The tests' box robot: a 0.6 m x 0.4 m footprint (x forward), with distinct limits per axis in
// boxRobot() so that a test can tell forward, backward, lateral and yaw limits apart, or with the
// Jueying Mini's translation limits in jueyingBox().

#include "kinonav/robot/RobotModel.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav::test {

/// The 0.6 m x 0.4 m box centred on the robot, counter-clockwise from the front left corner.
inline std::vector<Eigen::Vector2d> boxFootprint() { return {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}}; }

inline RobotModel boxRobot() {
  RobotModel r;
  r.name = "box";
  r.source = "test robot";
  r.max_vel_x = 1.0;
  r.max_vel_x_backwards = 0.2;
  r.max_vel_y = 0.3;
  r.max_vel_theta = 1.0;
  r.acc_lim_x = 1.0;
  r.acc_lim_y = 0.5;
  r.acc_lim_theta = 1.0;
  r.footprint = boxFootprint();
  return r;
}

/// The box with robots/jueying_mini.yaml's translation limits: 0.75 m/s and 1 m/s^2 forward,
/// 0.2 m/s and 0.17 m/s^2 lateral (no yaw or backward limits).
inline RobotModel jueyingBox(const std::string& name) {
  RobotModel r;
  r.name = name;
  r.max_vel_x = 0.75;
  r.max_vel_y = 0.2;
  r.acc_lim_x = 1.0;
  r.acc_lim_y = 0.17;
  r.footprint = boxFootprint();
  return r;
}

}  // namespace kinonav::test
