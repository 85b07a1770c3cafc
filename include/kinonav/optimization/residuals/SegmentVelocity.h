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
/// The mean heading's cosine and sine go to \p cosMid / \p sinMid when given (for the Jacobian).
template <typename T>
SegmentDisplacement<T> segmentDisplacement(const T* a, const T* b, T* cosMid = nullptr, T* sinMid = nullptr) {
  using std::cos;
  using std::sin;
  const T dx = b[0] - a[0];
  const T dy = b[1] - a[1];
  const T mid = (a[2] + b[2]) * 0.5;
  const T c = cos(mid);
  const T s = sin(mid);
  if (cosMid) *cosMid = c;
  if (sinMid) *sinMid = s;
  return {c * dx + s * dy, -s * dx + c * dy, b[2] - a[2]};
}

/// Velocity of the segment from pose a to pose b over dt (eq. 21-23): its displacement over dt.
template <typename T>
SegmentVelocity<T> segmentVelocity(const T* a, const T* b, const T& dt) {
  const SegmentDisplacement<T> d = segmentDisplacement(a, b);
  return {d.dx / dt, d.dy / dt, d.dtheta / dt};
}

/// Derivatives of a segment's velocity (rows vx, vy, omega) by its parameter blocks: pose a (3),
/// pose b (3) and dt, row-major.
struct SegmentVelocityJacobian {
  double a[3][3], b[3][3], dt[3];
};

/// The segment velocity exactly as segmentVelocity() computes it, with its analytic Jacobian:
/// with u = R(-mid) (b - a) and mid = (theta_a + theta_b) / 2, du/dmid = (u_y, -u_x), so
/// dv/dtheta_a = dv/dtheta_b = (v_y, -v_x) / 2 besides omega's -+1/dt, and dv/ddt = -v/dt.
inline SegmentVelocity<double> segmentVelocity(const double* a, const double* b, double dt,
                                               SegmentVelocityJacobian* jacobian) {
  double c = 0.0, s = 0.0;
  const SegmentDisplacement<double> d = segmentDisplacement(a, b, &c, &s);
  const SegmentVelocity<double> v{d.dx / dt, d.dy / dt, d.dtheta / dt};
  const double inv = 1.0 / dt;
  SegmentVelocityJacobian& j = *jacobian;
  // d/d(b_x, b_y) = R(-mid) / dt; a's translation enters with the opposite sign.
  const double rot[2][2] = {{c * inv, s * inv}, {-s * inv, c * inv}};
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 2; ++k) j.b[r][k] = rot[r][k], j.a[r][k] = -rot[r][k];
  j.a[0][2] = j.b[0][2] = 0.5 * v.vy;
  j.a[1][2] = j.b[1][2] = -0.5 * v.vx;
  j.a[2][0] = j.a[2][1] = j.b[2][0] = j.b[2][1] = 0.0;
  j.a[2][2] = -inv;
  j.b[2][2] = inv;
  j.dt[0] = -v.vx * inv;
  j.dt[1] = -v.vy * inv;
  j.dt[2] = -v.omega * inv;
  return v;
}

}  // namespace kinonav::residuals
