#include "kinonav/optimization/ObstacleGrid.h"

#include "kinonav/map/DistanceField.h"

#include <algorithm>
#include <stdexcept>

namespace kinonav {

ObstacleGrid::ObstacleGrid(const Costmap& costmap, double cap)
    : ObstacleGrid(costmap.grid(), costmap.params().unknown_is_obstacle, cap) {
  costmapId_ = costmap.id();
}

ObstacleGrid::ObstacleGrid(const OccupancyGrid& grid, bool unknownIsObstacle, double cap)
    : grid_(grid),
      unknownIsObstacle_(unknownIsObstacle),
      resolution_(grid.resolution()),
      inverseResolution_(1.0 / grid.resolution()),
      originX_(grid.originX()),
      originY_(grid.originY()),
      cap_(cap) {
  const int w = grid.width(), h = grid.height();
  // Both fields only need to be exact up to cap + half a cell (the values clamp there); bounded a
  // cell beyond, they can be updated locally when the costmap changes in a few places.
  const double horizon = cap_ + resolution_;
  // Outside: distance to obstacle cell centres (the map's edge counts as obstacle).
  outside_ = DistanceField(grid, DistanceFieldOptions{unknownIsObstacle, true, horizon});
  // Inside: distance to free cell centres, from the inverted grid.
  inverted_ = OccupancyGrid(w, h, grid.resolution(), grid.originX(), grid.originY(), CellState::Free);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx)
      if (!isObstacle(cx, cy)) inverted_.set(cx, cy, CellState::Occupied);
  inside_ = DistanceField(inverted_, DistanceFieldOptions{true, false, horizon});

  const int W = w + 2 * kPad, H = h + 2 * kPad;
  values_.assign(static_cast<std::size_t>(W) * H, 0.0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c) {
      const int cx = c - kPad, cy = r - kPad;
      if (grid.inside(cx, cy)) continue;
      // Padding rings: obstacle, one and two cells deep.
      const int depth = std::max({-cx, -cy, cx - (w - 1), cy - (h - 1)});
      values_[static_cast<std::size_t>(r) * W + c] = -(depth - 0.5) * resolution_;
    }
  computeValues(CellBox{0, 0, w - 1, h - 1});
  makeInterpolator();
}

ObstacleGrid::ObstacleGrid(const ObstacleGrid& previous, const Costmap& costmap)
    : grid_(costmap.grid()),
      unknownIsObstacle_(previous.unknownIsObstacle_),
      costmapId_(costmap.id()),
      outside_(previous.outside_),
      inverted_(previous.inverted_),
      inside_(previous.inside_),
      resolution_(previous.resolution_),
      inverseResolution_(previous.inverseResolution_),
      originX_(previous.originX_),
      originY_(previous.originY_),
      cap_(previous.cap_),
      values_(previous.values_) {
  if (!previous.canUpdateTo(costmap))
    throw std::invalid_argument("ObstacleGrid: the costmap was not computed from this grid's costmap");
  const std::vector<CellBox>& changed = costmap.changedSinceBase();
  for (const CellBox& box : changed)
    for (int cy = box.y0; cy <= box.y1; ++cy)
      for (int cx = box.x0; cx <= box.x1; ++cx)
        inverted_.set(cx, cy, isObstacle(cx, cy) ? CellState::Free : CellState::Occupied);
  // A value changes only with one of the two fields (an obstacle flip changes both at its cell).
  std::vector<CellBox> dirty = outside_.update(grid_, changed);
  const std::vector<CellBox> insideDirty = inside_.update(inverted_, changed);
  dirty.insert(dirty.end(), insideDirty.begin(), insideDirty.end());
  mergeWhereCheaper(dirty, 0);
  for (const CellBox& box : dirty) computeValues(box);
  makeInterpolator();
}

bool ObstacleGrid::canUpdateTo(const Costmap& costmap) const {
  const OccupancyGrid& g = costmap.grid();
  return costmapId_ != 0 && costmap.baseId() == costmapId_ &&
         costmap.params().unknown_is_obstacle == unknownIsObstacle_ && g.width() == grid_.width() &&
         g.height() == grid_.height() && g.resolution() == resolution_ && g.originX() == originX_ &&
         g.originY() == originY_;
}

void ObstacleGrid::computeValues(const CellBox& box) {
  const int W = grid_.width() + 2 * kPad;
  const double half = 0.5 * resolution_;
  for (int cy = box.y0; cy <= box.y1; ++cy)
    for (int cx = box.x0; cx <= box.x1; ++cx) {
      const double v = isObstacle(cx, cy) ? -std::min(inside_.cellDistance(cx, cy) - half, cap_)
                                          : std::min(outside_.cellDistance(cx, cy) - half, cap_);
      values_[static_cast<std::size_t>(cy + kPad) * W + (cx + kPad)] = v;
    }
}

void ObstacleGrid::makeInterpolator() {
  const int H = grid_.height() + 2 * kPad, W = grid_.width() + 2 * kPad;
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
