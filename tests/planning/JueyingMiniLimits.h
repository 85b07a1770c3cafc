#pragma once
// The robot-frame limits of robots/jueying_mini.yaml (paper Table I) for the omni model's tests.

#include "kinonav/planning/OmniMotion.h"

namespace kinonav::test {

inline OmniLimits jueyingMiniLimits() {
  OmniLimits l;
  l.max_vel_x = 0.75;
  l.max_vel_x_backwards = 0.10;
  l.max_vel_y = 0.20;
  l.max_vel_theta = 0.70;
  l.max_vel_trans = 0.75;
  l.acc_lim_x = 1.0;
  l.acc_lim_y = 0.17;
  l.acc_lim_theta = 0.52;
  return l;
}

}  // namespace kinonav::test
