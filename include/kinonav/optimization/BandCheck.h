#pragma once
/// \file
/// The final check of a band against the robot: every velocity and acceleration limit (from the
/// band's own discretisation, eq. 21-23) and the footprint against the map.

#include "kinonav/optimization/BandProfile.h"
#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/robot/RobotModel.h"

#include <vector>

namespace kinonav {

/// Peaks of each limit of \p robot over the profile's knots (velocities) and the slopes between
/// them (accelerations). The diff model adds "diff_lateral": |vy| against 0.
std::vector<LimitCheck> checkLimits(const BandProfile& profile, const RobotModel& robot, TebModel model);

/// Exact distance between the footprint polygon and the occupied cells' squares, at poses sampled
/// along the band every res/4 of footprint motion (translation or corner sweep), resolved up to \p cap.
ClearanceCheck checkClearance(const TimedElasticBand& band, const RobotModel& robot, const ObstacleGrid& grid,
                              double cap = 1.0);

/// Exact distance between the footprint at pose (x, y, yaw) and the nearest occupied cell's square
/// (0 on overlap), or \p cap when nothing is closer than \p cap.
double footprintClearance(const RobotModel& robot, const ObstacleGrid& grid, double x, double y, double yaw, double cap);

/// Distance between a polygon (world frame; one vertex = a point) and the axis-aligned square of
/// half-size \p half at \p centre; 0 when they overlap or touch.
double polygonSquareDistance(const std::vector<Eigen::Vector2d>& polygon, const Eigen::Vector2d& centre, double half);

}  // namespace kinonav
