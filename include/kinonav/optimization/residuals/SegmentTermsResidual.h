#pragma once
/// \file
/// Every per-segment term of eq. 24 in one residual block: minimum time, the velocity limits
/// (eq. 21-23), the forward/lateral weighting and the yaw-change energy. The terms stay the small
/// functors of their own headers (tested one by one); grouping them computes the segment's
/// velocity - its sine and cosine - once per evaluation instead of once per term, and gives Ceres
/// one block per segment instead of four.

#include "kinonav/optimization/residuals/MotionPreferenceResidual.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"
#include "kinonav/optimization/residuals/TimeResidual.h"
#include "kinonav/optimization/residuals/VelocityChain.h"
#include "kinonav/optimization/residuals/VelocityResidual.h"
#include "kinonav/optimization/residuals/YawChangeResidual.h"

#include <ceres/sized_cost_function.h>

namespace kinonav::residuals {

/// Residuals: [time (1), velocity (4), forward/lateral (2), yaw change (1)].
/// Parameter blocks: pose a (3), pose b (3), dt (1).
struct SegmentTermsResidual {
  static constexpr int kResiduals = 8;
  SegmentTermsResidual(const TimeResidual& time, const VelocityResidual& velocity, const MotionPreferenceResidual& motion,
                       const YawChangeResidual& yaw)
      : time_(time), velocity_(velocity), motion_(motion), yaw_(yaw) {}
  /// The cost function of this residual with its analytic Jacobian (SegmentTermsCost below); Ceres
  /// owns what it returns.
  static ceres::CostFunction* Create(const TimeResidual& time, const VelocityResidual& velocity,
                                     const MotionPreferenceResidual& motion, const YawChangeResidual& yaw);

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* residual) const {
    residuals(segmentVelocity(a, b, dt[0]), dt[0], b[2] - a[2], residual);
    return true;
  }

  /// From the segment's velocity, interval and rotation.
  template <typename T>
  void residuals(const SegmentVelocity<T>& v, const T& dt, const T& dtheta, T* residual) const {
    time_.residuals(dt, residual);
    velocity_.residuals(v, residual + 1);
    motion_.residuals(v, dt, residual + 5);
    yaw_.residuals(dtheta, dt, residual + 7);
  }

private:
  TimeResidual time_;
  VelocityResidual velocity_;
  MotionPreferenceResidual motion_;
  YawChangeResidual yaw_;
};

/// SegmentTermsResidual with its Jacobian by VelocityChain: the functor on Jets over
/// z = (vx, vy, omega, dT, dtheta), chained with the segment velocity's analytic Jacobian. Residuals
/// alone (the line search's evaluations) are the functor's double code.
class SegmentTermsCost final : public ceres::SizedCostFunction<SegmentTermsResidual::kResiduals, 3, 3, 1> {
public:
  explicit SegmentTermsCost(const SegmentTermsResidual& terms) : terms_(terms) {}

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const double* a = parameters[0];
    const double* b = parameters[1];
    const double dt = parameters[2][0];
    if (!jacobians) return terms_(a, b, parameters[2], residuals);
    constexpr int kCount = SegmentTermsResidual::kResiduals;
    using Jet = ceres::Jet<double, 5>;
    SegmentVelocityJacobian jv;
    const SegmentVelocity<double> v = segmentVelocity(a, b, dt, &jv);
    Jet r[kCount];
    terms_.residuals(seededVelocity<5>(v, 0), seeded<5>(dt, 3), seeded<5>(b[2] - a[2], 4), r);
    jetValues(r, kCount, residuals);
    zeroJacobian(jacobians[0], kCount, 3);
    zeroJacobian(jacobians[1], kCount, 3);
    zeroJacobian(jacobians[2], kCount, 1);
    chainVelocity(r, kCount, 0, jv, jacobians[0], jacobians[1], jacobians[2]);
    chainScalar(r, kCount, 3, 1.0, jacobians[2], 1, 0);   // dT
    chainScalar(r, kCount, 4, -1.0, jacobians[0], 3, 2);  // dtheta = theta_b - theta_a
    chainScalar(r, kCount, 4, 1.0, jacobians[1], 3, 2);
    return true;
  }

private:
  SegmentTermsResidual terms_;
};

inline ceres::CostFunction* SegmentTermsResidual::Create(const TimeResidual& time, const VelocityResidual& velocity,
                                                         const MotionPreferenceResidual& motion,
                                                         const YawChangeResidual& yaw) {
  return new SegmentTermsCost(SegmentTermsResidual(time, velocity, motion, yaw));
}

}  // namespace kinonav::residuals
