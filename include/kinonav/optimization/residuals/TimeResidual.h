#pragma once
/// \file
/// Minimum time: the squared residual is gamma_t * dT, so the term sums to gamma_t times the band's
/// duration (the reference squares dT itself, which also prefers equal intervals; the linear form
/// makes the objective bound the duration: gamma_t * T <= R(B)).

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

/// Parameter block: dt (1). dt is bounded below by the problem, so sqrt stays differentiable.
struct TimeResidual {
  static constexpr int kResiduals = 1;
  explicit TimeResidual(double weight) : weight_(weight) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(double weight) {
    return new ceres::AutoDiffCostFunction<TimeResidual, kResiduals, 1>(new TimeResidual(weight));
  }

  template <typename T>
  bool operator()(const T* dt, T* residual) const {
    residuals(dt[0], residual);
    return true;
  }

  template <typename T>
  void residuals(const T& dt, T* residual) const {
    using std::sqrt;
    residual[0] = std::sqrt(weight_) * sqrt(dt);
  }

private:
  double weight_;
};

}  // namespace kinonav::residuals
