#pragma once
/// \file
/// The body-frame displacement and velocity of one band segment (eq. 21-23), for the residuals
/// (templated on Ceres' Jet) and for the band's timing (double).

#include <cmath>

namespace kinonav::residuals {

/// Displacement of one band segment in the frame of its mean heading.
template <typename T>
struct SegmentDisplacement {
  T dx, dy, dtheta;
};

/// Body-frame velocity of one band segment.
template <typename T>
struct SegmentVelocity {
  T vx, vy, omega;
};

/// Displacement from pose a = (x, y, theta) to pose b, rotated into the frame of the segment's mean
/// heading (theta_i + theta_{i+1})/2 rather than theta_i of eq. 22: a forward arc's chord lies along
/// the mean heading, so a robot walking a curve shows vy = 0 instead of a spurious +-v sin(dtheta/2);
/// it is also the frame the diff-drive kinematic constraint uses. Headings are unwrapped along the
/// band, so the plain difference is the rotation (no normalisation, which would break the derivative).
template <typename T>
SegmentDisplacement<T> segmentDisplacement(const T* a, const T* b) {
  using std::cos;
  using std::sin;
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  const T mid = (a[2] + b[2]) * 0.5;
  const T c = cos(mid);
  const T s = sin(mid);
  return {c * dx + s * dy, -s * dx + c * dy, b[2] - a[2]};
}

/// Velocity of the segment from pose a to pose b over dt (eq. 21-23): its displacement over dt.
template <typename T>
SegmentVelocity<T> segmentVelocity(const T* a, const T* b, const T& dt) {
  const SegmentDisplacement<T> d = segmentDisplacement(a, b);
  return {d.dx / dt, d.dy / dt, d.dtheta / dt};
}

}  // namespace kinonav::residuals
