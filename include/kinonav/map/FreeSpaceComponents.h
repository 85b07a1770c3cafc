#pragma once
/// \file
/// Connected components of the free cells of an occupancy grid (4-connected flood fill).

#include "kinonav/map/OccupancyGrid.h"

#include <cstddef>
#include <vector>

namespace kinonav {

/// Labels every free cell with its 4-connected component (edge-adjacent free cells share one).
/// Occupied and unknown cells get no label. Used to check that generated worlds stay connected
/// and to pick start/goal pairs that can reach each other.
class FreeSpaceComponents {
public:
  explicit FreeSpaceComponents(const OccupancyGrid& grid);

  /// Number of components (0 when there is no free cell).
  int count() const { return static_cast<int>(sizes_.size()); }
  /// Component of cell (cx, cy), or -1 when the cell is not free or outside the grid.
  int label(int cx, int cy) const {
    return (cx >= 0 && cy >= 0 && cx < width_ && cy < height_) ? labels_[static_cast<std::size_t>(cy) * width_ + cx] : -1;
  }
  /// Cells in component \p label.
  std::size_t size(int label) const { return sizes_[static_cast<std::size_t>(label)]; }
  /// The component with the most cells, or -1 when there is none.
  int largest() const;
  /// True when both cells are free and in the same component.
  bool connected(int ax, int ay, int bx, int by) const { return label(ax, ay) >= 0 && label(ax, ay) == label(bx, by); }

private:
  int width_ = 0;
  int height_ = 0;
  std::vector<int> labels_;
  std::vector<std::size_t> sizes_;
};

}  // namespace kinonav
