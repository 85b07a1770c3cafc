#pragma once
/// \file
/// Analytic Jacobians for the per-segment residual blocks (the hot terms of eq. 21-24). A block's
/// residuals depend on the poses and intervals only through a few scalars z: the segment
/// velocities (vx, vy, omega) of eq. 21-23, the intervals dT and the rotation. The residual
/// functor's own templated code is evaluated on ceres::Jet<double, N> seeded on z (N = 4..8, instead
/// of autodiff's Jet over all 7 or 11 parameters through the sine and cosine), and the chain rule
/// with the velocity's analytic Jacobian (SegmentVelocity.h) gives dr/d(blocks).

#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <ceres/jet.h>

namespace kinonav::residuals {

/// One scalar of z as a Jet whose derivative is slot \p index.
template <int N>
ceres::Jet<double, N> seeded(double value, int index) {
  return ceres::Jet<double, N>(value, index);
}

/// The velocity of a segment as Jets seeded at slots first, first + 1, first + 2.
template <int N>
SegmentVelocity<ceres::Jet<double, N>> seededVelocity(const SegmentVelocity<double>& v, int first) {
  return {seeded<N>(v.vx, first), seeded<N>(v.vy, first + 1), seeded<N>(v.omega, first + 2)};
}

/// Values of \p count Jet residuals into \p residuals.
template <int N>
void jetValues(const ceres::Jet<double, N>* r, int count, double* residuals) {
  for (int k = 0; k < count; ++k) residuals[k] = r[k].a;
}

/// Sets the \p count x \p size row-major Jacobian \p j to zero when requested.
inline void zeroJacobian(double* j, int count, int size) {
  if (!j) return;
  for (int k = 0; k < count * size; ++k) j[k] = 0.0;
}

/// Adds dr/dv * dv/d(block) for the velocity in slots first..first+2 of the Jets: \p ja (pose a of
/// the segment, count x 3), \p jb (pose b, count x 3), \p jdt (its interval, count x 1); null ones
/// are skipped (constant blocks).
template <int N>
void chainVelocity(const ceres::Jet<double, N>* r, int count, int first, const SegmentVelocityJacobian& jv, double* ja,
                   double* jb, double* jdt) {
  for (int k = 0; k < count; ++k) {
    const double d[3] = {r[k].v[first], r[k].v[first + 1], r[k].v[first + 2]};
    for (int c = 0; c < 3; ++c) {
      if (ja) ja[3 * k + c] += d[0] * jv.a[0][c] + d[1] * jv.a[1][c] + d[2] * jv.a[2][c];
      if (jb) jb[3 * k + c] += d[0] * jv.b[0][c] + d[1] * jv.b[1][c] + d[2] * jv.b[2][c];
    }
    if (jdt) jdt[k] += d[0] * jv.dt[0] + d[1] * jv.dt[1] + d[2] * jv.dt[2];
  }
}

/// Adds the Jets' slot \p index times \p factor to column \p column of the count x size Jacobian.
template <int N>
void chainScalar(const ceres::Jet<double, N>* r, int count, int index, double factor, double* j, int size, int column) {
  if (!j) return;
  for (int k = 0; k < count; ++k) j[size * k + column] += factor * r[k].v[index];
}

}  // namespace kinonav::residuals
