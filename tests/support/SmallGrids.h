#pragma once
// Small occupancy grids for tests: a free grid of a size in metres, and boxes of occupied cells,
// given in cells or in metres (the few lines six test files used to write out by hand).

#include "kinonav/map/OccupancyGrid.h"

#include <algorithm>
#include <cmath>

namespace kinonav::test {

/// A free w x h metre grid of \p res metre cells with its origin at (x0, y0).
inline OccupancyGrid freeGrid(double w, double h, double res = 0.05, double x0 = 0.0, double y0 = 0.0) {
  return OccupancyGrid(static_cast<int>(std::lround(w / res)), static_cast<int>(std::lround(h / res)), res, x0, y0);
}

/// Marks the cells cx in [cx0, cx1), cy in [cy0, cy1) occupied; the part outside the grid is ignored.
inline void occupyCells(OccupancyGrid& grid, int cx0, int cy0, int cx1, int cy1) {
  for (int cy = std::max(cy0, 0); cy < std::min(cy1, grid.height()); ++cy)
    for (int cx = std::max(cx0, 0); cx < std::min(cx1, grid.width()); ++cx) grid.set(cx, cy, CellState::Occupied);
}

/// Marks the cells from index x0 / res up to (not including) x1 / res, truncated, and the same in y:
/// the metre box [x0, x1) x [y0, y1) of a grid whose origin is (0, 0).
inline void occupyRect(OccupancyGrid& grid, double x0, double y0, double x1, double y1) {
  const double r = grid.resolution();
  occupyCells(grid, static_cast<int>(x0 / r), static_cast<int>(y0 / r), static_cast<int>(x1 / r), static_cast<int>(y1 / r));
}

}  // namespace kinonav::test
