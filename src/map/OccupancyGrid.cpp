#include "kinonav/map/OccupancyGrid.h"

#include "kinonav/map/GridGeometry.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, double originX, double originY, CellState fill)
    : geometry_{width, height, resolution, originX, originY} {
  // Loaders report these as InputErrors first; here they keep every grid safe by construction.
  if (const auto problem = checkGridGeometry(width, height, resolution, originX, originY))
    throw std::invalid_argument("OccupancyGrid: " + problem->field + ": " + problem->message);
  cells_.assign(static_cast<std::size_t>(width) * height, fill);
}

bool OccupancyGrid::worldToCell(double x, double y, int& cx, int& cy) const {
  const double fx = std::floor(geometry_.gridX(x));
  const double fy = std::floor(geometry_.gridY(y));
  // Clamp before converting so far-away points cannot overflow int.
  cx = static_cast<int>(std::clamp(fx, -1.0, static_cast<double>(geometry_.width)));
  cy = static_cast<int>(std::clamp(fy, -1.0, static_cast<double>(geometry_.height)));
  return std::isfinite(fx) && std::isfinite(fy) && inside(cx, cy);
}

Eigen::Vector2d OccupancyGrid::cellCenter(int cx, int cy) const {
  const GridGeometry& g = geometry_;
  return {g.originX + (cx + 0.5) * g.resolution, g.originY + (cy + 0.5) * g.resolution};
}

bool OccupancyGrid::containsPoint(double x, double y) const {
  int cx = 0, cy = 0;
  return worldToCell(x, y, cx, cy);
}

std::size_t OccupancyGrid::count(CellState s) const {
  return static_cast<std::size_t>(std::count(cells_.begin(), cells_.end(), s));
}

}  // namespace kinonav
