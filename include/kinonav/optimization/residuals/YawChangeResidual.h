#pragma once
/// \file
/// The paper's energy term (sec. IV): penalises the change of yaw. The squared residual is
/// dtheta^2 / dT = omega^2 dT, so the term sums to the integral of omega^2 over time: it does not
/// depend on how finely the band is discretised (sum dtheta_i^2 alone would shrink with every split).

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

/// Parameter blocks: pose a (3), pose b (3), dt (1). Headings are unwrapped, so b - a is the rotation.
struct YawChangeResidual {
  static constexpr int kResiduals = 1;
  explicit YawChangeResidual(double weight) : weight_(weight) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<YawChangeResidual, kResiduals, 3, 3, 1>(new YawChangeResidual(weight));
  }

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* residual) const {
    residuals(b[2] - a[2], dt[0], residual);
    return true;
  }

  /// From the rotation and the interval (shared by SegmentTermsResidual).
  template <typename T>
  void residuals(const T& dtheta, const T& dt, T* residual) const {
    using std::sqrt;
    // sqrt(weight) apart: a zero weight must not put sqrt(0) (infinite slope) into the Jet.
    residual[0] = std::sqrt(weight_) * dtheta / sqrt(dt);
  }

private:
  double weight_;
};

}  // namespace kinonav::residuals
