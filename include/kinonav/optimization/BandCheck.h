#pragma once
/// \file
/// The final check of a band against the robot: every velocity and acceleration limit (from the
/// band's own discretisation, eq. 21-23) and the footprint against the map.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/optimization/BandProfile.h"
#include "kinonav/optimization/FootprintCircles.h"
#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/robot/RobotModel.h"

#include <vector>

namespace kinonav {

/// Peaks of each limit of \p robot over the profile's knots (velocities) and the slopes between
/// them (accelerations). The diff model adds "diff_lateral": |vy| against 0.
std::vector<LimitCheck> checkLimits(const BandProfile& profile, const RobotModel& robot, TebModel model);

/// Exact footprint clearance (collision layer's FootprintChecker: polygon vs occupied cells and the
/// map border) at poses sampled along the band every res/2 of footprint motion (translation or
/// corner sweep), resolved up to \p cap. \p grid's distance field orders the samples and skips
/// those that provably cannot be the closest: a sample's clearance is at least the field's distance
/// at the footprint's origin less its circumscribed radius, and at least the smallest over
/// \p circles (a cover of the same footprint, FootprintCircles.h) of the field's distance at the
/// circle's centre less its radius (both less the field's sqrt(2) res discretisation).
ClearanceCheck checkClearance(const TimedElasticBand& band, const FootprintChecker& checker, const ObstacleGrid& grid,
                              const std::vector<FootprintCircle>& circles = {}, double cap = 1.0);

}  // namespace kinonav
