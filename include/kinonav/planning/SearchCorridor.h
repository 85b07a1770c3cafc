#pragma once
/// \file
/// A corridor around a path's centre line: the square cells (of size `cell`) whose centres lie
/// within `radius` of the polyline through the path's planar positions, over a bounded region.
/// Kinodynamic A*'s anytime corridor rounds (anytime_corridor_radius) restrict their open list to
/// the nodes whose positions it contains.

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kinonav {

class SearchCorridor {
public:
  /// Marks the cells of size \p cell (> 0) over [xLow, xHigh] x [yLow, yHigh] whose centres are
  /// within \p radius (>= 0) of the polyline through \p xy (x0, y0, x1, y1, ...; one point is a disc).
  void build(const std::vector<double>& xy, double radius, double cell, double xLow, double yLow, double xHigh,
             double yHigh);
  /// Drops the corridor (contains() is false everywhere).
  void clear();
  /// The cell of (x, y) is marked (false outside the region; cells are [x0 + i cell, x0 + (i + 1) cell)).
  bool contains(double x, double y) const {
    if (!(x >= x0_ && y >= y0_)) return false;
    const auto i = static_cast<std::size_t>((x - x0_) / cell_), j = static_cast<std::size_t>((y - y0_) / cell_);
    return i < nx_ && j < ny_ && mask_[j * nx_ + i] != 0;
  }
  bool empty() const { return marked_ == 0; }
  /// Marked cells.
  std::size_t cells() const { return marked_; }

private:
  double x0_ = 0.0, y0_ = 0.0, cell_ = 1.0;
  std::size_t nx_ = 0, ny_ = 0, marked_ = 0;
  std::vector<std::uint8_t> mask_;
};

}  // namespace kinonav
