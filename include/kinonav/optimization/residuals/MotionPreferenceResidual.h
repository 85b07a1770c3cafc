#pragma once
/// \file
/// Forward / lateral weighting (paper sec. V.C.2): the squared residuals sum to
/// gamma_x * vx^2 * dT + gamma_y * vy^2 * dT, an energy-like integral of the body velocity. With
/// gamma_y > gamma_x the band prefers walking forward to side-stepping where both are possible,
/// while the time term still lets it side-step when that is faster. The weights stay below
/// 1 / v_max^2 times the time weight in the defaults, so the term never makes slowing down pay.

#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

/// Parameter blocks: pose a (3), pose b (3), dt (1).
struct MotionPreferenceResidual {
  static constexpr int kResiduals = 2;
  MotionPreferenceResidual(double weightForward, double weightLateral)
      : weightForward_(weightForward), weightLateral_(weightLateral) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(double weightForward, double weightLateral) {
    return new ceres::AutoDiffCostFunction<MotionPreferenceResidual, kResiduals, 3, 3, 1>(new MotionPreferenceResidual(weightForward, weightLateral));
  }

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* residual) const {
    residuals(segmentVelocity(a, b, dt[0]), dt[0], residual);
    return true;
  }

  /// The residuals from an already computed segment velocity (shared by SegmentTermsResidual).
  template <typename T>
  void residuals(const SegmentVelocity<T>& v, const T& dt, T* residual) const {
    using std::sqrt;
    const T root = sqrt(dt);
    residual[0] = std::sqrt(weightForward_) * root * v.vx;
    residual[1] = std::sqrt(weightLateral_) * root * v.vy;
  }

private:
  double weightForward_, weightLateral_;
};

}  // namespace kinonav::residuals
