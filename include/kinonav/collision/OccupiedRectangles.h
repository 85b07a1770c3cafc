#pragma once
/// \file
/// Occupied cells of a grid merged into few axis-aligned rectangles, so that a collision
/// broadphase holds hundreds of boxes instead of tens of thousands of cells.

#include "kinonav/map/OccupancyGrid.h"

#include <vector>

namespace kinonav {

/// Cells [x0, x1) x [y0, y1) of a grid.
struct CellRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int area() const { return (x1 - x0) * (y1 - y0); }
};

/// Covers exactly the obstacle cells (Occupied, and Unknown when \p unknownIsObstacle) with
/// disjoint rectangles: each row is split into runs of obstacle cells, and a run continues the
/// rectangle above it when that rectangle spans exactly the same columns. O(cells).
std::vector<CellRect> occupiedRectangles(const OccupancyGrid& grid, bool unknownIsObstacle);

}  // namespace kinonav
