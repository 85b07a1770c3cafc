#pragma once
/// \file
/// Velocity limits of one band segment in the robot frame (eq. 21-23), plus the total-speed bound.

#include "kinonav/optimization/residuals/Penalties.h"
#include "kinonav/optimization/residuals/SegmentVelocity.h"

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

/// Bounds (magnitudes) and sqrt-weights of the velocity hinges.
struct VelocityBounds {
  double max_vel_x = 0.0;            ///< forward
  double max_vel_x_backwards = 0.0;  ///< backward (magnitude)
  double max_vel_y = 0.0;            ///< lateral
  double max_vel_theta = 0.0;        ///< yaw rate
  double max_vel_trans = 0.0;        ///< total planar speed; <= 0 disables the term
  double epsilon = 0.0;              ///< hinge margin
  double sqrt_weight_x = 1.0, sqrt_weight_y = 1.0, sqrt_weight_theta = 1.0, sqrt_weight_trans = 1.0;
};

/// Residuals (vx, vy, omega, |v|) of the segment pose a -> pose b over dt:
///   vx in [-max_vel_x_backwards, max_vel_x], |vy| <= max_vel_y, |omega| <= max_vel_theta and
///   sqrt(vx^2 + vy^2) <= max_vel_trans (the per-axis box alone makes diagonals sqrt(2) faster).
/// Parameter blocks: pose a (3), pose b (3), dt (1).
struct VelocityResidual {
  static constexpr int kResiduals = 4;
  explicit VelocityResidual(const VelocityBounds& bounds) : b_(bounds) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const VelocityBounds& bounds) {
    return new ceres::AutoDiffCostFunction<VelocityResidual, kResiduals, 3, 3, 1>(new VelocityResidual(bounds));
  }

  template <typename T>
  bool operator()(const T* a, const T* b, const T* dt, T* residual) const {
    residuals(segmentVelocity(a, b, dt[0]), residual);
    return true;
  }

  /// The residuals from an already computed segment velocity (shared by SegmentTermsResidual).
  template <typename T>
  void residuals(const SegmentVelocity<T>& v, T* residual) const {
    residual[0] = b_.sqrt_weight_x * penaltyInterval(v.vx, b_.max_vel_x_backwards, b_.max_vel_x, b_.epsilon);
    residual[1] = b_.sqrt_weight_y * penaltySymmetric(v.vy, b_.max_vel_y, b_.epsilon);
    residual[2] = b_.sqrt_weight_theta * penaltySymmetric(v.omega, b_.max_vel_theta, b_.epsilon);
    residual[3] = T(0.0);
    if (b_.max_vel_trans > 0.0) {
      // Compare squares first: sqrt has no derivative at 0 and is only needed above the bound.
      const double bound = shrunkBound(b_.max_vel_trans, b_.epsilon);
      const T speedSq = v.vx * v.vx + v.vy * v.vy;
      if (speedSq > T(bound * bound)) {
        using std::sqrt;
        residual[3] = b_.sqrt_weight_trans * (sqrt(speedSq) - T(bound));
      }
    }
  }

private:
  VelocityBounds b_;
};

}  // namespace kinonav::residuals
