#pragma once
// The tests' small omnidirectional robot: a 0.6 m x 0.4 m box with distinct limits per axis, so a
// test can tell forward, backward, lateral and yaw limits apart.

#include "kinonav/robot/RobotModel.h"

namespace kinonav::test {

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
  r.footprint = {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}};
  return r;
}

}  // namespace kinonav::test
