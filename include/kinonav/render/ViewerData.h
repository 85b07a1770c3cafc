#pragma once
/// \file
/// The viewer's JSON (text) for the objects every view shares: a robot (footprint and body-frame
/// limits, teb_local_planner's names) and a timed trajectory as columns, with the body-frame
/// velocities and accelerations the viewer plots against those limits.

#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <string>

namespace kinonav {

/// {"name", "footprint": [[x, y], ...] (or a 16-gon of footprint_radius), "limits": {...}}
std::string viewerRobotJson(const RobotModel& robot);

/// {"t", "x", "y", "yaw", "vx", "vy", "wz", "ax", "ay", "speed", "bvx", "bvy", "bax", "bay", "dwz"}:
/// one array each, world frame except b* (body frame: x forward, y left, eq. 22) and dwz (yaw
/// acceleration by central differences of wz). Values rounded to 1e-4.
std::string viewerTrajectoryJson(const Trajectory& trajectory);

}  // namespace kinonav
