#include "kinonav/optimization/ObstacleGrid.h"

#include "kinonav/map/DistanceField.h"

#include <algorithm>

namespace kinonav {

ObstacleGrid::ObstacleGrid(const Costmap& costmap, double cap)
    : ObstacleGrid(costmap.grid(), costmap.params().unknown_is_obstacle, cap) {}

ObstacleGrid::ObstacleGrid(const OccupancyGrid& grid, bool unknownIsObstacle, double cap)
    : grid_(grid),
      unknownIsObstacle_(unknownIsObstacle),
      resolution_(grid.resolution()),
      inverseResolution_(1.0 / grid.resolution()),
      originX_(grid.originX()),
      originY_(grid.originY()),
      cap_(cap) {
  const int w = grid.width(), h = grid.height();
  // Outside: distance to obstacle cell centres (the map's edge counts as obstacle).
  DistanceFieldOptions outsideOptions;
  outsideOptions.unknown_is_obstacle = unknownIsObstacle;
  outsideOptions.border_is_obstacle = true;
  outside_ = DistanceField(grid, outsideOptions);
  const DistanceField& outside = outside_;
  // Inside: distance to free cell centres, from the inverted grid.
  OccupancyGrid inverted(w, h, grid.resolution(), grid.originX(), grid.originY(), CellState::Free);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx)
      if (!isObstacle(cx, cy)) inverted.set(cx, cy, CellState::Occupied);
  DistanceFieldOptions insideOptions;
  insideOptions.border_is_obstacle = false;
  const DistanceField inside(inverted, insideOptions);

  const int W = w + 2 * kPad, H = h + 2 * kPad;
  const double half = 0.5 * resolution_;
  values_.assign(static_cast<std::size_t>(W) * H, 0.0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const int cx = c - kPad, cy = r - kPad;
      double v;
      if (!grid.inside(cx, cy)) {
        // Padding rings: obstacle, one and two cells deep.
        const int depth = std::max({-cx, -cy, cx - (w - 1), cy - (h - 1)});
        v = -(depth - 0.5) * resolution_;
      } else if (isObstacle(cx, cy)) {
        v = -std::min(inside.cellDistance(cx, cy) - half, cap);
      } else {
        v = std::min(outside.cellDistance(cx, cy) - half, cap);
      }
      values_[static_cast<std::size_t>(r) * W + c] = v;
    }
  table_ = std::make_unique<Grid>(values_.data(), 0, H, 0, W);
  interpolator_ = std::make_unique<Interpolator>(*table_);
}

double ObstacleGrid::clearance(double x, double y, Eigen::Vector2d* gradient) const {
  const double col = (x - originX_) * inverseResolution_ - (0.5 - kPad);
  const double row = (y - originY_) * inverseResolution_ - (0.5 - kPad);
  double value, dRow, dCol;
  interpolator_->Evaluate(row, col, &value, &dRow, &dCol);
  if (gradient) *gradient = Eigen::Vector2d(dCol * inverseResolution_, dRow * inverseResolution_);
  return value;
}

}  // namespace kinonav
