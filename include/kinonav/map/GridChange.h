#pragma once
/// \file
/// Where two grids of the same geometry differ, as a few boxes of cells: what an incremental
/// distance field or costmap recomputes around.

#include "kinonav/map/OccupancyGrid.h"

#include <vector>

namespace kinonav {

/// Cells x0..x1, y0..y1 (inclusive).
struct CellBox {
  int x0 = 0, y0 = 0, x1 = -1, y1 = -1;

  bool empty() const { return x1 < x0 || y1 < y0; }
  long long area() const { return empty() ? 0 : static_cast<long long>(x1 - x0 + 1) * (y1 - y0 + 1); }
  bool contains(int cx, int cy) const { return cx >= x0 && cx <= x1 && cy >= y0 && cy <= y1; }
  /// Grown by \p cells on every side.
  CellBox grown(int cells) const { return {x0 - cells, y0 - cells, x1 + cells, y1 + cells}; }
  /// Clipped to a width x height grid (may become empty).
  CellBox clipped(int width, int height) const;
  /// The smallest box holding both.
  CellBox united(const CellBox& other) const;
  /// Chebyshev gap in cells between the boxes (0 when they touch or overlap).
  int gap(const CellBox& other) const;
  bool operator==(const CellBox& o) const { return x0 == o.x0 && y0 == o.y0 && x1 == o.x1 && y1 == o.y1; }
};

/// Boxes that together hold every cell whose state differs between \p before and \p after (which
/// must have the same width and height): boxes closer than \p mergeGap cells are merged, so a few
/// clusters of changes give a few boxes. Empty when the grids are equal.
std::vector<CellBox> changedCellBoxes(const OccupancyGrid& before, const OccupancyGrid& after, int mergeGap);

/// Merges boxes (in place, empty ones dropped) while two of them grown by \p margin cover no more
/// cells as one box (their union grown by \p margin) than apart: the work per box is its area grown
/// by the margin, so overlapping and close boxes are done once.
void mergeWhereCheaper(std::vector<CellBox>& boxes, int margin);

}  // namespace kinonav
