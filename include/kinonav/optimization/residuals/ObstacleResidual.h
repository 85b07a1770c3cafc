#pragma once
/// \file
/// Obstacle clearance of one footprint circle at one band pose: hinge below min_obstacle_dist
/// (strong) and below inflation_dist (weak), on the smooth signed clearance of ObstacleGrid.

#include "kinonav/optimization/ObstacleGrid.h"
#include "kinonav/optimization/residuals/Penalties.h"

#include <ceres/autodiff_cost_function.h>

#include <cmath>

namespace kinonav::residuals {

struct ObstacleTerm {
  double min_obstacle_dist = 0.0;
  double inflation_dist = 0.0;
  double epsilon = 0.0;
  double sqrt_weight_obstacle = 1.0;
  double sqrt_weight_inflation = 0.0;
};

/// Circle of radius r centred at (cx, cy) in the body frame. Clearance = clearance(centre) - r.
/// Parameter block: pose (3).
struct ObstacleResidual {
  static constexpr int kResiduals = 2;
  ObstacleResidual(const ObstacleGrid* grid, double cx, double cy, double radius, const ObstacleTerm& term)
      : grid_(grid), cx_(cx), cy_(cy), radius_(radius), term_(term) {}
  /// The cost function of this residual; Ceres owns what it returns.
  static ceres::CostFunction* Create(const ObstacleGrid* grid, double cx, double cy, double radius, const ObstacleTerm& term) {
    return new ceres::AutoDiffCostFunction<ObstacleResidual, kResiduals, 3>(new ObstacleResidual(grid, cx, cy, radius, term));
  }

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    using std::cos;
    using std::sin;
    residuals(pose, cos(pose[2]), sin(pose[2]), residual);
    return true;
  }

  /// With the pose's heading cosine and sine already computed (shared by PoseTermsResidual).
  template <typename T>
  void residuals(const T* pose, const T& c, const T& s, T* residual) const {
    const T x = pose[0] + c * cx_ - s * cy_;
    const T y = pose[1] + s * cx_ + c * cy_;
    const T clearance = grid_->clearance(x, y) - T(radius_);
    residual[0] = term_.sqrt_weight_obstacle * penaltyBelow(clearance, term_.min_obstacle_dist, term_.epsilon);
    residual[1] = term_.sqrt_weight_inflation * penaltyBelow(clearance, term_.inflation_dist, term_.epsilon);
  }

private:
  const ObstacleGrid* grid_;
  double cx_, cy_, radius_;
  ObstacleTerm term_;
};

}  // namespace kinonav::residuals
