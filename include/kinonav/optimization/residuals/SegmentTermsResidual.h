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
#include "kinonav/optimization/residuals/VelocityResidual.h"
#include "kinonav/optimization/residuals/YawChangeResidual.h"

#include <ceres/autodiff_cost_function.h>

namespace kinonav::residuals {

/// Residuals: [time (1), velocity (4), forward/lateral (2), yaw change (1)].
/// Parameter blocks: pose a (3), pose b (3), dt (1).
struct SegmentTermsResidual {
  static constexpr int kResiduals = 8;
  SegmentTermsResidual(const TimeResidual& time, const VelocityResidual& velocity, const MotionPreferenceResidual& motion,
                       const YawChangeResidual& yaw)
      : time_(time), velocity_(velocity), motion_(motion), yaw_(yaw) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const TimeResidual& time, const VelocityResidual& velocity,
                                      const MotionPreferenceResidual& motion, const YawChangeResidual& yaw) {
    return new ceres::AutoDiffCostFunction<SegmentTermsResidual, kResiduals, 3, 3, 1>(new SegmentTermsResidual(time, velocity, motion, yaw));
  }

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* residual) const {
    const SegmentVelocity<T> v = segmentVelocity(a, b, dt[0]);
    time_.residuals(dt[0], residual);
    velocity_.residuals(v, residual + 1);
    motion_.residuals(v, dt[0], residual + 5);
    yaw_.residuals(b[2] - a[2], dt[0], residual + 7);
    return true;
  }

private:
  TimeResidual time_;
  VelocityResidual velocity_;
  MotionPreferenceResidual motion_;
  YawChangeResidual yaw_;
};

}  // namespace kinonav::residuals
