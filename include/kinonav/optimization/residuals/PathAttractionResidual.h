#pragma once
/// \file
/// Attraction of a band pose to the initial (global) path: squared distance to the path point
/// nearest to it, chosen when the problem is built.

#include <ceres/autodiff_cost_function.h>

namespace kinonav::residuals {

/// Parameter block: pose (3).
struct PathAttractionResidual {
  static constexpr int kResiduals = 2;
  PathAttractionResidual(double x, double y, double sqrtWeight) : x_(x), y_(y), sqrtWeight_(sqrtWeight) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(double x, double y, double sqrtWeight) {
    return new ceres::AutoDiffCostFunction<PathAttractionResidual, kResiduals, 3>(new PathAttractionResidual(x, y, sqrtWeight));
  }

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    residual[0] = sqrtWeight_ * (pose[0] - x_);
    residual[1] = sqrtWeight_ * (pose[1] - y_);
    return true;
  }

private:
  double x_, y_, sqrtWeight_;
};

}  // namespace kinonav::residuals
