#pragma once
/// \file
/// A 2-D occupancy grid in the world frame, ROS-style: cell (0, 0) is the bottom-left cell, whose
/// lower-left corner is at the origin; cy grows with world y (image row 0 is the top row).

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

  int width() const { return width_; }
  int height() const { return height_; }
  double resolution() const { return resolution_; }
  double originX() const { return originX_; }
  double originY() const { return originY_; }
  double widthMeters() const { return width_ * resolution_; }
  double heightMeters() const { return height_ * resolution_; }

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width_ && cy < height_; }
  /// Cell state; outside the grid is Occupied.
  CellState at(int cx, int cy) const {
    return inside(cx, cy) ? cells_[static_cast<std::size_t>(cy) * width_ + cx] : CellState::Occupied;
  }
  void set(int cx, int cy, CellState s) { cells_[static_cast<std::size_t>(cy) * width_ + cx] = s; }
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
  int width_ = 0;
  int height_ = 0;
  double resolution_ = 1.0;
  double originX_ = 0.0;
  double originY_ = 0.0;
  std::vector<CellState> cells_;
};

}  // namespace kinonav
