#pragma once
/// \file
/// The original TEB non-holonomic constraint, used ONLY for the diff-drive comparison model:
///   (cos th1 + cos th2) dy - (sin th1 + sin th2) dx = 0     (the chord lies along the mean heading)
/// plus the forward-drive preference max(0, -(cos th1 dx + sin th1 dy)). Applying it to an
/// omnidirectional robot is the reference's fault that stops it from strafing.

#include "kinonav/optimization/residuals/Penalties.h"

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

/// Parameter blocks: pose a (3), pose b (3).
struct DiffDriveKinematicsResidual {
  static constexpr int kResiduals = 2;
  DiffDriveKinematicsResidual(double sqrtWeightNonHolonomic, double sqrtWeightForwardDrive)
      : sqrtWeightNh_(sqrtWeightNonHolonomic), sqrtWeightForward_(sqrtWeightForwardDrive) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(double sqrtWeightNonHolonomic, double sqrtWeightForwardDrive) {
    return new ceres::AutoDiffCostFunction<DiffDriveKinematicsResidual, kResiduals, 3, 3>(new DiffDriveKinematicsResidual(sqrtWeightNonHolonomic, sqrtWeightForwardDrive));
  }

  template <typename T>
  bool operator()(const T* a, const T* b, T* residual) const {
    using std::cos;
    using std::sin;
    const T dx = b[0] - a[0];
    const T dy = b[1] - a[1];
    const T ca = cos(a[2]), sa = sin(a[2]);
    residual[0] = sqrtWeightNh_ * ((ca + cos(b[2])) * dy - (sa + sin(b[2])) * dx);
    residual[1] = sqrtWeightForward_ * penaltyBelow(ca * dx + sa * dy, 0.0, 0.0);
    return true;
  }

private:
  double sqrtWeightNh_, sqrtWeightForward_;
};

}  // namespace kinonav::residuals
