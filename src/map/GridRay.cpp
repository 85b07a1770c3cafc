#include "kinonav/map/GridRay.h"

#include <cmath>
#include <limits>

namespace kinonav {

GridRay::GridRay(const GridGeometry& grid, const Eigen::Vector2d& origin, const Eigen::Vector2d& direction) {
  const double res = grid.resolution;
  const double gx = grid.gridX(origin.x()), gy = grid.gridY(origin.y());  // origin in cell units
  cx_ = static_cast<int>(std::floor(gx));
  cy_ = static_cast<int>(std::floor(gy));
  const double inf = std::numeric_limits<double>::infinity();
  const Eigen::Vector2d& dir = direction;
  stepX_ = dir.x() > 0.0 ? 1 : (dir.x() < 0.0 ? -1 : 0);
  stepY_ = dir.y() > 0.0 ? 1 : (dir.y() < 0.0 ? -1 : 0);
  tMaxX_ = stepX_ > 0 ? (cx_ + 1 - gx) * res / dir.x() : (stepX_ < 0 ? (gx - cx_) * res / -dir.x() : inf);
  tMaxY_ = stepY_ > 0 ? (cy_ + 1 - gy) * res / dir.y() : (stepY_ < 0 ? (gy - cy_) * res / -dir.y() : inf);
  tDeltaX_ = stepX_ != 0 ? res / std::fabs(dir.x()) : inf;
  tDeltaY_ = stepY_ != 0 ? res / std::fabs(dir.y()) : inf;
}

double GridRay::step() {
  if (tMaxX_ < tMaxY_) {
    const double t = tMaxX_;
    cx_ += stepX_;
    tMaxX_ += tDeltaX_;
    return t;
  }
  const double t = tMaxY_;
  cy_ += stepY_;
  tMaxY_ += tDeltaY_;
  return t;
}

}  // namespace kinonav
