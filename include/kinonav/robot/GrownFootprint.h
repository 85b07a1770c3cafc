#pragma once
/// \file
/// A robot whose footprint is grown by a safety margin (for hard constraints that keep a margin).

#include "kinonav/robot/RobotModel.h"

namespace kinonav {

/// \p robot with its footprint grown by \p margin [m]: a circle's radius (a point robot becomes a
/// circle), a polygon's edges moved outwards by the margin and joined at their mitres (a superset
/// of the points within the margin of a convex polygon).
RobotModel grownFootprint(const RobotModel& robot, double margin);

}  // namespace kinonav
