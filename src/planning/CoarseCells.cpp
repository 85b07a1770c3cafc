#include "kinonav/planning/CoarseCells.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

CoarseCells::CoarseCells(const Costmap& costmap, std::uint8_t costThreshold, double cellSize)
    : costmap_(&costmap),
      fine_(costmap.cells()),
      fineWidth_(costmap.grid().width()),
      fineHeight_(costmap.grid().height()),
      threshold_(costThreshold) {
  if (!(cellSize > 0.0) || !std::isfinite(cellSize)) throw std::invalid_argument("GeodesicDistance: cell size must be > 0");
  factor_ = std::max(1, static_cast<int>(std::lround(cellSize / costmap.resolution())));
  cell_ = factor_ * costmap.resolution();
  width_ = (fineWidth_ + factor_ - 1) / factor_;
  height_ = (fineHeight_ + factor_ - 1) / factor_;
  const std::size_t cells = static_cast<std::size_t>(width_) * height_;
  occupancy_.assign(cells, kUnknown);
  edges_.assign(cells, 0);
}

bool CoarseCells::scanFree(int index) const {
  // Outside the grid is lethal: only the part of the coarse cell inside it is read.
  const int cx = index % width_, cy = index / width_;
  const int x0 = cx * factor_, x1 = std::min((cx + 1) * factor_, fineWidth_);
  for (int y = cy * factor_; y < std::min((cy + 1) * factor_, fineHeight_); ++y) {
    const std::uint8_t* row = fine_ + static_cast<std::size_t>(y) * fineWidth_;
    for (int x = x0; x < x1; ++x)
      if (row[x] < threshold_) return true;
  }
  return false;
}

bool CoarseCells::scanEdge(int x, int y, bool east) const {
  // A fine cell next to the edge on this side touches one next to it on the other, by a side or a
  // corner, both in the span of this coarse row (column): a crossing at the coarse corner is a
  // diagonal step's. Along the edge: i; across it: the last line u - 1 of this cell, u of the next.
  const int u = ((east ? x : y) + 1) * factor_;
  const int i0 = (east ? y : x) * factor_, i1 = ((east ? y : x) + 1) * factor_ - 1;
  const auto at = [&](int across, int along) { return east ? fineFree(across, along) : fineFree(along, across); };
  for (int i = i0; i <= i1; ++i)
    if (at(u - 1, i))
      for (int j = std::max(i0, i - 1); j <= std::min(i1, i + 1); ++j)
        if (at(u, j)) return true;
  return false;
}

bool CoarseCells::diagonalOpen(int x, int y, int sx, int sy) {
  // Through a side cell: (x, y) -> (x + sx, y) -> (x + sx, y + sy), or via (x, y + sy).
  const int ex = sx > 0 ? x : x - 1;  // the column whose east edge a step in x crosses
  const int ny = sy > 0 ? y : y - 1;  // the row whose north edge a step in y crosses
  if ((eastOpen(ex, y) && northOpen(x + sx, ny)) || (northOpen(x, ny) && eastOpen(ex, y + sy))) return true;
  // Across the corner point: the fine cells of both coarse cells that touch it.
  const int X = (sx > 0 ? x + 1 : x) * factor_, Y = (sy > 0 ? y + 1 : y) * factor_;
  return fineFree(sx > 0 ? X - 1 : X, sy > 0 ? Y - 1 : Y) && fineFree(sx > 0 ? X : X - 1, sy > 0 ? Y : Y - 1);
}

}  // namespace kinonav
