#pragma once
/// \file
/// Clamping a body-frame velocity command to a robot's limits (teb_local_planner's names).

#include "kinonav/robot/RobotModel.h"

namespace kinonav {

/// Clamps a body-frame command in place: vx to [-max_vel_x_backwards, max_vel_x],
/// |vy| <= max_vel_y, |wz| <= max_vel_theta, then, when max_vel_trans > 0, scales (vx, vy)
/// down along its direction so that hypot(vx, vy) <= max_vel_trans. Non-finite components
/// become 0 (a command that cannot be trusted must not move the robot).
/// \return true when any component changed.
bool clampToVelocityLimits(const RobotModel& robot, double& vx, double& vy, double& wz);

}  // namespace kinonav
