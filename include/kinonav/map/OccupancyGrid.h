#pragma once
/// \file
/// A 2-D occupancy grid in the world frame, ROS-style: cell (0, 0) is the bottom-left cell, whose
/// lower-left corner is at the origin; cy grows with world y (image row 0 is the top row).

#include "kinonav/map/GridGeometry.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace kinonav {

enum class CellState : std::uint8_t { Free = 0, Occupied = 1, Unknown = 2 };

class OccupancyGrid {
public:
  OccupancyGrid() = default;
  /// \p resolution metres per cell; origin is the world position of the lower-left corner of cell (0, 0).
  OccupancyGrid(int width, int height, double resolution, double originX = 0.0, double originY = 0.0,
                CellState fill = CellState::Free);

  const GridGeometry& geometry() const { return geometry_; }
  int width() const { return geometry_.width; }
  int height() const { return geometry_.height; }
  double resolution() const { return geometry_.resolution; }
  double originX() const { return geometry_.originX; }
  double originY() const { return geometry_.originY; }
  double widthMeters() const { return geometry_.width * geometry_.resolution; }
  double heightMeters() const { return geometry_.height * geometry_.resolution; }

  bool inside(int cx, int cy) const { return geometry_.inside(cx, cy); }
  /// Cell state; outside the grid is Occupied.
  CellState at(int cx, int cy) const { return inside(cx, cy) ? cells_[geometry_.index(cx, cy)] : CellState::Occupied; }
  void set(int cx, int cy, CellState s) { cells_[geometry_.index(cx, cy)] = s; }
  const std::vector<CellState>& cells() const { return cells_; }

  /// Cell containing world point (x, y); returns false (and still sets the indices) when outside.
  bool worldToCell(double x, double y, int& cx, int& cy) const;
  /// World coordinates of the centre of cell (cx, cy).
  Eigen::Vector2d cellCenter(int cx, int cy) const;
  /// True when world point (x, y) lies inside the grid's extent.
  bool containsPoint(double x, double y) const;

  std::size_t count(CellState s) const;

  /// Where the grid came from (a path), for messages.
  std::string source;

private:
  GridGeometry geometry_;
  std::vector<CellState> cells_;
};

}  // namespace kinonav
