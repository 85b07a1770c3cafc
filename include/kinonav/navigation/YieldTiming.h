#pragma once
/// \file
/// Giving way to a moving obstacle along the band: the same path, walked later. When the band
/// timed at the limits meets a walker's predicted disc, a good robot neither stands still for
/// seconds nor detours: it slows down just enough for the walker to pass, then crosses behind it.
///
/// The band (absolute times, from the robot's state at \p now) is followed through a clock of rate
/// r(t) = d tau / dt in [0, 1] (tau: the band's own time): r starts at 1 (the robot's speed now),
/// falls at the rate rho to r_min, holds there for t_hold, and rises at rho back to 1; the band's
/// poses are walked in order, each later (path-velocity decomposition, Kant & Zucker 1986). The
/// velocity at tau is r v_band(tau) and the acceleration r' v_band + r^2 a_band, so
/// rho = a / v over the band's samples (a: the acceleration limit along each sample's body-frame
/// direction of travel, v its speed) keeps the extra braking within the limits. Candidates are
/// (r_min, t_hold) on a grid; the one with the least delay at the end of the horizon (t - tau) that
/// the caller's check accepts (EvasionPlanner::clearOf: the footprint clear of every predicted
/// disc, and of where it may walk back along its trail, over the evasion horizon) is returned.
/// Receding horizon: every local cycle yields afresh, so a meeting pushed past the horizon is
/// checked again as it comes closer (and evaded when no yield keeps clear of it).

#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <functional>

namespace kinonav {

struct YieldTimingParams {
  double horizon = 6.0;      ///< the candidates' holds end within this time from now [s]
  double hold_step = 0.25;   ///< spacing of the holds t_hold [s]
  double rate_step = 0.25;   ///< spacing of the clock rates r_min in [0, 1) [-]
  double time_step = 0.05;   ///< sample spacing of the yielding band [s]
  double rate_margin = 0.8;  ///< rho is this fraction of what the acceleration limits allow [-]
};

/// The band \p band (absolute times from \p now) walked through the clock r(t) above, sampled
/// every time_step until its end; r(now) = 1.
Trajectory warpedBand(const Trajectory& band, double now, double rho, double rMin, double hold, double timeStep);

/// The clock's largest rate of change rho [1/s] for \p band within \p robot's acceleration limits
/// (times rate_margin).
double yieldClockRate(const Trajectory& band, const RobotModel& robot, double rateMargin);

/// The least-delayed warped band that \p clear accepts; empty when none does (or the band itself
/// is empty). The band itself (r = 1 throughout) is not a candidate: the caller checked it.
Trajectory yieldAlong(const Trajectory& band, double now, const RobotModel& robot, const YieldTimingParams& params,
                      const std::function<bool(const Trajectory&)>& clear);

/// Band time walked [s] by \p elapsed seconds after now through the clock (rho, r_min, t_hold).
double yieldClockWalked(double rho, double rMin, double hold, double elapsed);

}  // namespace kinonav
