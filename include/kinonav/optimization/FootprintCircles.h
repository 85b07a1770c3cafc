#pragma once
/// \file
/// A few circles covering the robot's footprint polygon, for the TEB obstacle term: the footprint's
/// clearance is approximated by min_j (clearance(c_j) - r_j), which never exceeds the polygon's
/// true clearance because the circles contain the polygon.

#include "kinonav/robot/RobotModel.h"

#include <Eigen/Core>

#include <vector>

namespace kinonav {

struct FootprintCircle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< body frame
  double radius = 0.0;
};

/// Circles along the footprint's long axis. The count is chosen from the polygon (1..6, the least
/// worst overshoot plus 1 cm per circle) unless \p count > 0 forces it. Each circle's radius is the
/// farthest footprint point it is responsible for, so the union covers the polygon. A circular
/// footprint is one circle; a point robot one circle of radius 0.
std::vector<FootprintCircle> coverFootprint(const RobotModel& robot, int count = 0);

/// How far the circles reach outside \p polygon (body frame) at worst [m]: the maximum distance from a
/// point of a circle to the polygon. 0 for a circular footprint represented by itself.
double footprintCoverExcess(const std::vector<Eigen::Vector2d>& polygon, const std::vector<FootprintCircle>& circles);

/// Distance from \p p to the boundary of \p polygon, and whether \p p is inside (exact).
double pointPolygonDistance(const Eigen::Vector2d& p, const std::vector<Eigen::Vector2d>& polygon, bool* inside = nullptr);

}  // namespace kinonav
