#pragma once
/// \file
/// Fastest time intervals for a fixed sequence of poses under the robot's velocity and acceleration
/// limits (eq. 21-23 as the optimizer measures them): the initial timing of geometric paths, and the
/// yardstick that compares heading choices.

#include "kinonav/optimization/TimedElasticBand.h"
#include "kinonav/trajectory/Trajectory.h"

#include <optional>
#include <vector>

namespace kinonav {

/// Magnitudes; a zero limit forbids motion on that axis.
struct BandLimits {
  double max_vel_x = 0.0, max_vel_x_backwards = 0.0, max_vel_y = 0.0, max_vel_theta = 0.0, max_vel_trans = 0.0;
  double acc_lim_x = 0.0, acc_lim_y = 0.0, acc_lim_theta = 0.0;
};

/// Interval of every segment of \p poses (size n gives n - 1 intervals): the time-optimal timing of
/// the fixed pose path (TOPP by backward controllable sets and a forward pass, as TOPP-RA), the poses
/// moving linearly within each segment. The body-frame velocity (mean-heading frame, as the
/// optimizer measures it) respects the velocity limits at every pose, and its rate of change -
/// including the turn of the body frame along the path - the acceleration limits. Boundary
/// velocities (body frame; nullopt = free) are projected on the path's direction. Segments with
/// \p fixedIntervals[i] > 0 keep that interval and stop the robot on both sides (dwells). Fine pose
/// spacing (a few cm / degrees) makes the timing accurate. Never below \p dtMin.
std::vector<double> fastestIntervals(const std::vector<TimedElasticBand::Pose>& poses, const BandLimits& limits,
                                     const std::optional<BodyVelocity>& start, const std::optional<BodyVelocity>& goal,
                                     double dtMin, const std::vector<double>& fixedIntervals = {});

/// Interval of one segment under the velocity limits alone.
double velocityLimitedInterval(const TimedElasticBand::Pose& a, const TimedElasticBand::Pose& b, const BandLimits& limits,
                               double dtMin);

}  // namespace kinonav

namespace kinonav {

/// Stretches intervals (never shortens one, never touches a dwell or a pose) until the band meets
/// \p limits in the optimizer's own measure (eq. 21-23: segment velocities at mid-times, boundary
/// velocities \p start / \p goal at the ends, zero at dwells). Each violated limit slows its
/// segment(s) down uniformly - both segments of an acceleration pair by the same factor, so no
/// segment grows long beside a short one. Limits of 0 cannot be met by timing and are left alone.
/// \p goalFree: no boundary velocity at the end (a horizon's end). Returns the number of intervals
/// changed.
int slowDownToLimits(TimedElasticBand& band, const BandLimits& limits, const BodyVelocity& start, const BodyVelocity& goal,
                     bool goalFree = false);

/// A measured start velocity as a band's boundary velocity: \p measured (body frame) moved towards
/// the velocity of \p band's first segment (mean-heading frame, as eq. 22 is coded) by at most
/// sqrt(2 a_k \p tolerance) on each axis k with acceleration limit a_k. A robot that differs from the
/// band by dv on an axis matches it within dv / a seconds and drifts dv^2 / (2 a) from it meanwhile:
/// within \p tolerance [m, rad] the tracker absorbs that. Without it a yaw rate of 0.1 rad/s measured
/// on a robot walking straight along a band of constant heading stretches the first interval past
/// a second (the discrete eq. 23 lets the yaw rate change by only acc_lim_theta * dT / 2 there, and
/// a long dT then lets the forward speed drop): the robot brakes for the band.
BodyVelocity absorbStartMismatch(const BodyVelocity& measured, const TimedElasticBand& band, const BandLimits& limits,
                                 double tolerance);

}  // namespace kinonav
