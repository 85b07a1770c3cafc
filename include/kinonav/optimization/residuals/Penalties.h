#pragma once
/// \file
/// Hinge penalties shared by the TEB residuals, and the segment velocity of eq. 21-23.
///
/// Every hinge is zero inside its (epsilon-shrunk) interval and grows linearly outside, so the
/// squared residual is a one-sided quadratic. The shrunk bound never crosses zero: a limit of 0.05
/// with epsilon 0.1 becomes 0, not -0.05 -- an inverted interval would penalise standing still and
/// make the band oscillate (a known fault of the reference implementation).

#include <algorithm>
#include <cmath>

namespace kinonav::residuals {

/// Magnitude bound shrunk by the margin, clamped at zero.
inline double shrunkBound(double bound, double epsilon) { return std::max(bound - epsilon, 0.0); }

/// max(0, v - (upper - eps)): penalises values above an upper bound.
template <typename T>
T penaltyAbove(const T& v, double upper, double epsilon) {
  const double b = shrunkBound(upper, epsilon);
  return v > T(b) ? v - T(b) : T(0.0);
}

/// max(0, (lower + eps) - v): penalises values below a lower bound (obstacle distances).
template <typename T>
T penaltyBelow(const T& v, double lower, double epsilon) {
  const double b = lower + epsilon;
  return v < T(b) ? T(b) - v : T(0.0);
}

/// Distance of v outside [-(lowerMagnitude - eps), upperMagnitude - eps]; both ends clamped at zero.
template <typename T>
T penaltyInterval(const T& v, double lowerMagnitude, double upperMagnitude, double epsilon) {
  const double lo = -shrunkBound(lowerMagnitude, epsilon);
  const double hi = shrunkBound(upperMagnitude, epsilon);
  if (v > T(hi)) return v - T(hi);
  if (v < T(lo)) return T(lo) - v;
  return T(0.0);
}

/// Penalty of |v| above a symmetric bound.
template <typename T>
T penaltySymmetric(const T& v, double bound, double epsilon) {
  return penaltyInterval(v, bound, bound, epsilon);
}

/// Body-frame velocity of one band segment.
template <typename T>
struct SegmentVelocity {
  T vx, vy, omega;
};

/// Velocity of the segment from pose a = (x, y, theta) to pose b over dt (eq. 21-23).
///
/// The displacement is rotated into the frame of the segment's mean heading (theta_i + theta_{i+1})/2
/// rather than theta_i of eq. 22: a forward arc's chord lies along the mean heading, so a robot
/// walking a curve shows vy = 0 instead of a spurious +-v sin(dtheta/2); it is also the frame the
/// diff-drive kinematic constraint uses. Headings are unwrapped along the band, so the plain
/// difference is the rotation (no normalisation, which would break the derivative).
template <typename T>
SegmentVelocity<T> segmentVelocity(const T* a, const T* b, const T& dt) {
  using std::cos;
  using std::sin;
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  const T mid = (a[2] + b[2]) * 0.5;
  const T c = cos(mid);
  const T s = sin(mid);
  return {(c * dx + s * dy) / dt, (-s * dx + c * dy) / dt, (b[2] - a[2]) / dt};
}

}  // namespace kinonav::residuals
