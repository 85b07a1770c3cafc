#pragma once
/// \file
/// Hinge penalties shared by the TEB residuals.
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

}  // namespace kinonav::residuals
