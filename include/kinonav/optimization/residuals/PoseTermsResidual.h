#pragma once
/// \file
/// Every per-pose term in one residual block: the attraction to the initial path and the obstacle
/// clearance of each footprint circle, sharing the pose's heading cosine and sine.

#include "kinonav/optimization/residuals/ObstacleResidual.h"
#include "kinonav/optimization/residuals/PathAttractionResidual.h"

#include <ceres/autodiff_cost_function.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace kinonav::residuals {

/// Residuals: [attraction (2) when given] then 2 per circle. Parameter block: pose (3). The count is
/// dynamic (ceres::AutoDiffCostFunction<PoseTermsResidual, ceres::DYNAMIC, 3>, made by Create()).
struct PoseTermsResidual {
  PoseTermsResidual(std::optional<PathAttractionResidual> attraction, std::vector<ObstacleResidual> circles)
      : attraction_(std::move(attraction)), circles_(std::move(circles)) {}

  int residualCount() const { return (attraction_ ? 2 : 0) + 2 * static_cast<int>(circles_.size()); }

  /// The cost function of these terms, or nullptr when there are none (no attraction, no circle);
  /// Ceres owns what it returns.
  static ceres::CostFunction* Create(std::optional<PathAttractionResidual> attraction,
                                     std::vector<ObstacleResidual> circles) {
    auto terms = std::make_unique<PoseTermsResidual>(std::move(attraction), std::move(circles));
    const int count = terms->residualCount();
    if (count == 0) return nullptr;
    return new ceres::AutoDiffCostFunction<PoseTermsResidual, ceres::DYNAMIC, 3>(terms.release(), count);
  }

  template <typename T>
  bool operator()(const T* pose, T* residual) const {
    using std::cos;
    using std::sin;
    int k = 0;
    if (attraction_) {
      (*attraction_)(pose, residual);
      k = 2;
    }
    if (!circles_.empty()) {
      const T c = cos(pose[2]);
      const T s = sin(pose[2]);
      for (const ObstacleResidual& circle : circles_) {
        circle.residuals(pose, c, s, residual + k);
        k += 2;
      }
    }
    return true;
  }

private:
  std::optional<PathAttractionResidual> attraction_;
  std::vector<ObstacleResidual> circles_;
};

}  // namespace kinonav::residuals
