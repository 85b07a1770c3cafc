#pragma once
/// \file
/// The continuous motion a band stands for, as a timed trajectory.
///
/// Positions and headings are linear within each segment. The body-frame velocity (vx, vy, omega)
/// is piecewise linear through knots: each segment's velocity (eq. 21-23, mean-heading frame) at its
/// mid-time, the start and goal velocities at the band's ends, and zero at both ends of a dwell.
/// The slopes between knots are exactly the accelerations the optimizer bounds, and the velocity at
/// any time is a convex combination of knot velocities, so a band within its limits gives a
/// trajectory within them at every time.

#include "kinonav/optimization/TimedElasticBand.h"
#include "kinonav/trajectory/Trajectory.h"

#include <vector>

namespace kinonav {

/// Refers to the band it was made from: valid while that band lives unchanged.
class BandProfile {
public:
  struct Knot {
    double t = 0.0;
    BodyVelocity v;  ///< body frame (vx forward, vy left, wz yaw rate)
  };

  /// \p start and \p goal are body-frame velocities at the band's first and last pose; \p t0 the
  /// time of the first pose. \p goalFree: the band ends moving at its last segment's velocity (a
  /// horizon's end, not a goal), \p goal is ignored.
  BandProfile(const TimedElasticBand& band, const BodyVelocity& start, const BodyVelocity& goal, double t0 = 0.0,
              bool goalFree = false);

  const std::vector<Knot>& knots() const { return knots_; }
  double startTime() const { return t0_; }
  double endTime() const { return t0_ + (times_.empty() ? 0.0 : times_.back()); }

  /// World-frame sample at time t (clamped to the band's time range).
  TrajectorySample at(double t) const;
  /// Body-frame velocity at time t and its slope (the body acceleration).
  BodyVelocity bodyVelocity(double t, BodyVelocity* slope = nullptr) const;
  /// One sample per band pose.
  Trajectory atPoses() const;
  /// Samples every \p dt (the last pose always included).
  Trajectory resampled(double dt) const;

private:
  const TimedElasticBand* band_;
  double t0_;
  std::vector<double> times_;  // pose times from the band start
  std::vector<Knot> knots_;    // relative times, non-decreasing
};

}  // namespace kinonav
