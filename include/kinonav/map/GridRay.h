#pragma once
/// \file
/// The cells a ray crosses, in order (Amanatides & Woo's traversal): the lidar's beams and the
/// costmap's clearing both walk a grid this way.

#include "kinonav/map/GridGeometry.h"

#include <Eigen/Core>

namespace kinonav {

class GridRay {
public:
  /// A ray from world point \p origin along the unit vector \p direction (the zero vector: a ray
  /// that stays in the origin's cell). Starts in the cell that contains the origin.
  GridRay(const GridGeometry& grid, const Eigen::Vector2d& origin, const Eigen::Vector2d& direction);

  int cx() const { return cx_; }
  int cy() const { return cy_; }
  /// Ray parameter [m] at which the next step() enters its cell (infinity for the zero direction).
  double nextBoundary() const { return tMaxX_ < tMaxY_ ? tMaxX_ : tMaxY_; }
  /// Moves into the next cell along the ray; returns the ray parameter [m] at which it is entered.
  double step();

private:
  int cx_ = 0, cy_ = 0;
  int stepX_ = 0, stepY_ = 0;
  double tMaxX_, tMaxY_;      ///< [m] ray parameter at the next vertical / horizontal cell boundary
  double tDeltaX_, tDeltaY_;  ///< [m] ray parameter per cell along x / y
};

}  // namespace kinonav
