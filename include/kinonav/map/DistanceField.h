#pragma once
/// \file
/// Exact Euclidean distance transform of an occupancy grid (Felzenszwalb-Huttenlocher, O(cells)),
/// optionally bounded at a horizon so that a change of a few cells is recomputed near them only.

#include "kinonav/map/GridChange.h"
#include "kinonav/map/OccupancyGrid.h"

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace kinonav {

struct DistanceFieldOptions {
  bool unknown_is_obstacle = true;  ///< unknown cells count as obstacles (planning default)
  bool border_is_obstacle = true;   ///< the ring of cells just outside the grid counts as obstacle
  /// [m] distances beyond it are stored as it. Finite, it bounds how far a change of one cell can
  /// reach, which is what lets update() recompute only the cells near a change.
  double max_distance = std::numeric_limits<double>::infinity();
};

/// Distance in metres from each cell centre to the centre of the nearest obstacle cell
/// (0 in obstacle cells), at most options.max_distance. Out-of-map queries return 0.
class DistanceField {
public:
  DistanceField() = default;
  explicit DistanceField(const OccupancyGrid& grid, DistanceFieldOptions options = {});

  /// Brings the field up to date with \p grid (same geometry as the field's), whose cells differ
  /// from the grid the field was computed from only inside \p changed; every value equals what the
  /// constructor computes from \p grid. Only cells whose obstacle status flipped count (the old
  /// status is a stored 0): a new obstacle lowers the cells within max_distance of it to their
  /// distance from it where that is smaller; a removed one changes only the cells it was nearest to
  /// (their stored value equals their distance from it), which are recomputed exactly from the
  /// obstacles within max_distance of them. Returns boxes that hold every cell whose value changed.
  /// Throws std::invalid_argument when max_distance is infinite (a change could then reach every
  /// cell) or the geometry differs.
  std::vector<CellBox> update(const OccupancyGrid& grid, const std::vector<CellBox>& changed);
  /// Copies \p other's values in \p box (clipped to the grid) over this field's; same geometry and
  /// options (else std::invalid_argument).
  void assign(const DistanceField& other, const CellBox& box);
  /// The cells whose values a change inside \p changed can alter: those within max_distance of it,
  /// clipped to the grid. Needs a finite max_distance.
  CellBox affectedBy(const CellBox& changed) const;
  /// How many cells a change reaches: max_distance in cells, plus one.
  int reachCells() const;
  const DistanceFieldOptions& options() const { return options_; }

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
  /// The exact transform over the cells of \p window (clipped to the grid), from the obstacles in
  /// it and, where it reaches the grid's edge, the border ring; written (capped) into \p target.
  void transform(const OccupancyGrid& grid, const CellBox& window, const CellBox& target);
  bool isObstacle(CellState s) const {
    return s == CellState::Occupied || (s == CellState::Unknown && options_.unknown_is_obstacle);
  }
  /// The value a single obstacle gives at offset (dx, dy) cells, |dx|, |dy| <= reachCells(): the
  /// stored (float, capped) distance, as transform() writes it. Shared by copies; built with a
  /// finite max_distance.
  struct Offsets {
    int reach = 0;
    std::vector<float> value;  ///< (2 reach + 1)^2, row-major from (-reach, -reach)
  };
  DistanceFieldOptions options_;
  GridGeometry geometry_;
  std::vector<float> dist_;
  std::shared_ptr<const Offsets> offsets_;
};

}  // namespace kinonav
