#pragma once
/// \file
/// Smooth signed clearance over an occupancy grid for the TEB obstacle term: the exact distance
/// field (map layer) sampled at cell centres and interpolated bicubically (ceres::BiCubicInterpolator),
/// so autodiff residuals get continuous gradients and poses pushed into an obstacle still feel a way out.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/DistanceField.h"
#include "kinonav/map/OccupancyGrid.h"

#include <ceres/cubic_interpolation.h>

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <vector>

namespace kinonav {

class ObstacleGrid {
public:
  /// Clearances above \p cap metres are stored as \p cap (nothing reacts that far away).
  explicit ObstacleGrid(const OccupancyGrid& grid, bool unknownIsObstacle = true, double cap = 5.0);
  /// Uses the costmap's grid and its unknown-cell policy.
  explicit ObstacleGrid(const Costmap& costmap, double cap = 5.0);
  /// The grid of \p costmap computed from \p previous, which was built from costmap's base
  /// (canUpdateTo): only the cells within reach of costmap.changedSinceBase() are recomputed, with
  /// the same values a fresh build gives.
  ObstacleGrid(const ObstacleGrid& previous, const Costmap& costmap);
  /// Whether \p costmap was computed from the costmap this grid was built from (or updated to), with
  /// the same unknown-cell policy and geometry.
  bool canUpdateTo(const Costmap& costmap) const;
  ObstacleGrid(const ObstacleGrid&) = delete;
  ObstacleGrid& operator=(const ObstacleGrid&) = delete;

  double resolution() const { return resolution_; }
  double cap() const { return cap_; }
  const OccupancyGrid& grid() const { return grid_; }
  /// Distances from cell centres to obstacle cell centres (the map edge counts as obstacle), exact up
  /// to cap + resolution and stored as that beyond.
  const DistanceField& field() const { return outside_; }
  bool unknownIsObstacle() const { return unknownIsObstacle_; }
  /// Whether cell (cx, cy) is an obstacle (outside the map is).
  bool isObstacle(int cx, int cy) const {
    const CellState s = grid_.at(cx, cy);
    return s == CellState::Occupied || (s == CellState::Unknown && unknownIsObstacle_);
  }

  /// Signed clearance [m] at world point (x, y): distance to the border of the nearest obstacle cell
  /// (centre distance - res/2, exact for walls along the grid axes), negative inside obstacles;
  /// outside the map counts as obstacle. Works with ceres::Jet.
  template <typename T>
  T clearance(const T& x, const T& y) const {
    const T col = (x - T(originX_)) * inverseResolution_ - T(0.5 - kPad);
    const T row = (y - T(originY_)) * inverseResolution_ - T(0.5 - kPad);
    T value;
    interpolator_->Evaluate(row, col, &value);
    return value;
  }
  /// Clearance with its gradient (d/dx, d/dy).
  double clearance(double x, double y, Eigen::Vector2d* gradient) const;

private:
  static constexpr int kPad = 2;  ///< rings of obstacle around the map
  using Grid = ceres::Grid2D<double, 1>;
  using Interpolator = ceres::BiCubicInterpolator<Grid>;

  /// Signed clearances of the grid cells in \p box (grid cell indices) from the two fields.
  void computeValues(const CellBox& box);
  void makeInterpolator();

  OccupancyGrid grid_;
  bool unknownIsObstacle_ = true;
  std::uint64_t costmapId_ = 0;  ///< the costmap this grid is up to date with (0: built from a bare grid)
  DistanceField outside_;
  OccupancyGrid inverted_;  ///< free cells as obstacles: the inside field's grid
  DistanceField inside_;    ///< distances from obstacle cells to free cells
  double resolution_ = 1.0, inverseResolution_ = 1.0, originX_ = 0.0, originY_ = 0.0, cap_ = 5.0;
  std::vector<double> values_;  // (height + 2 pad) rows x (width + 2 pad) columns
  std::unique_ptr<Grid> table_;
  std::unique_ptr<Interpolator> interpolator_;
};

}  // namespace kinonav
