#pragma once
/// \file
/// The coarse cells of GeodesicDistance over one costmap: which are free (any costmap cell below
/// the threshold) and which of their edges the robot centre can cross (a free costmap cell on one
/// side touching one on the other, see GeodesicDistance.h), looked up when first asked and kept,
/// so that the grids of one solve (minimum time; time and soft cost) share that work.

#include "kinonav/map/Costmap.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace kinonav {

class CoarseCells {
public:
  /// Coarse cells of about \p cellSize metres (a whole number of costmap cells, at least one).
  /// Throws std::invalid_argument unless cellSize > 0. The costmap must outlive this.
  CoarseCells(const Costmap& costmap, std::uint8_t costThreshold, double cellSize);

  const Costmap& costmap() const { return *costmap_; }
  std::uint8_t threshold() const { return threshold_; }
  int factor() const { return factor_; }      ///< costmap cells per coarse cell side
  double cellSize() const { return cell_; }   ///< [m]
  int width() const { return width_; }
  int height() const { return height_; }

  /// Any costmap cell of coarse cell \p index (y * width + x) is below the threshold.
  bool free(int index) {
    std::uint8_t& o = occupancy_[static_cast<std::size_t>(index)];
    if (o == kUnknown) o = scanFree(index) ? kFree : kBlocked;
    return o == kFree;
  }
  /// The centre can cross the east (north) edge of coarse cell (x, y) to its neighbour; (x + 1, y)
  /// (resp. (x, y + 1)) must be a cell.
  bool eastOpen(int x, int y) {
    std::uint8_t& e = edges_[static_cast<std::size_t>(y) * width_ + x];
    if (!(e & 1)) e |= scanEdge(x, y, true) ? 3 : 1;
    return e & 2;
  }
  bool northOpen(int x, int y) {
    std::uint8_t& e = edges_[static_cast<std::size_t>(y) * width_ + x];
    if (!(e & 4)) e |= scanEdge(x, y, false) ? 12 : 4;
    return e & 8;
  }
  /// The axis step between neighbours (x, y) and (nx, ny) exists: its shared edge is open.
  bool axisOpen(int x, int y, int nx, int ny) {
    return x != nx ? eastOpen(std::min(x, nx), y) : northOpen(x, std::min(y, ny));
  }
  /// The diagonal step from (x, y) to the cell (x + sx, y + sy) (sx, sy = +-1) exists: through a
  /// side cell (both its edges open) or across the corner point.
  bool diagonalOpen(int x, int y, int sx, int sy);
  /// Costmap cell (x, y) below the threshold (outside the map is lethal).
  bool fineFree(int x, int y) const {
    return x >= 0 && y >= 0 && x < fineWidth_ && y < fineHeight_ &&
           fine_[static_cast<std::size_t>(y) * fineWidth_ + x] < threshold_;
  }

private:
  enum : std::uint8_t { kUnknown = 0, kFree = 1, kBlocked = 2 };
  bool scanFree(int index) const;
  bool scanEdge(int x, int y, bool east) const;

  const Costmap* costmap_;
  const std::uint8_t* fine_;  ///< costmap_->cells()
  int fineWidth_, fineHeight_;
  std::uint8_t threshold_;
  int factor_ = 1;
  double cell_ = 0.0;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> occupancy_;  ///< per coarse cell: unknown / free / blocked
  /// Per coarse cell, its east and north edges: bit 0 / 2 known, bit 1 / 3 open.
  std::vector<std::uint8_t> edges_;
};

}  // namespace kinonav
