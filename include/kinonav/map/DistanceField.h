#pragma once
/// \file
/// Exact Euclidean distance transform of an occupancy grid (Felzenszwalb-Huttenlocher, O(cells)).

#include "kinonav/map/OccupancyGrid.h"

#include <Eigen/Core>

#include <vector>

namespace kinonav {

struct DistanceFieldOptions {
  bool unknown_is_obstacle = true;  ///< unknown cells count as obstacles (planning default)
  bool border_is_obstacle = true;   ///< the ring of cells just outside the grid counts as obstacle
};

/// Distance in metres from each cell centre to the centre of the nearest obstacle cell
/// (0 in obstacle cells). Out-of-map queries return 0.
class DistanceField {
public:
  DistanceField() = default;
  explicit DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options = {});

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  double resolution() const { return geometry_.resolution; }
  /// Distance at cell (cx, cy) [m]; 0 outside.
  double cellDistance(int cx, int cy) const { return geometry_.inside(cx, cy) ? dist_[geometry_.index(cx, cy)] : 0.0; }
  /// Distance of the cell containing world point (x, y) [m]; 0 outside the map.
  double distance(double x, double y) const;
  /// Bilinear interpolation between cell centres, with its gradient (d/dx, d/dy) if requested; 0 outside.
  double interpolate(double x, double y, Eigen::Vector2d* gradient = nullptr) const;

private:
  GridGeometry geometry_;
  std::vector<float> dist_;
};

}  // namespace kinonav
