#pragma once
/// \file
/// The final check of a band against the robot: every velocity and acceleration limit (from the
/// band's own discretisation, eq. 21-23) and the footprint against the map.

#include "kinonav/collision/FootprintChecker.h"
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

/// Exact footprint clearance (collision layer's FootprintChecker: polygon vs occupied cells and the
/// map border) at poses sampled along the band every res/2 of footprint motion (translation or
/// corner sweep), resolved up to \p cap. \p grid's distance field orders the samples and skips
/// those that provably cannot be the closest.
ClearanceCheck checkClearance(const TimedElasticBand& band, const FootprintChecker& checker, const ObstacleGrid& grid,
                              double cap = 1.0);

}  // namespace kinonav
