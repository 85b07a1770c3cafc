#pragma once
/// \file
/// The range of grid geometry kinonav accepts: resolution, origin and extent of an occupancy
/// grid. Every loader checks a map against these limits before it allocates anything, and
/// OccupancyGrid refuses to be built outside them, so that every layer above can convert world
/// coordinates to cells, sizes to cell counts and extents to state-space bounds without
/// overflowing (a 12 x 9 map at 5e307 m per cell has an infinite width in metres).

#include <cstddef>
#include <optional>
#include <string>

namespace kinonav {

/// Size and placement of a grid: width x height cells of `resolution` metres, the lower-left corner
/// of cell (0, 0) at (originX, originY); cy grows with world y. OccupancyGrid and DistanceField
/// share it.
struct GridGeometry {
  int width = 0;
  int height = 0;
  double resolution = 1.0;  ///< [m/cell]
  double originX = 0.0;     ///< [m]
  double originY = 0.0;     ///< [m]

  bool inside(int cx, int cy) const { return cx >= 0 && cy >= 0 && cx < width && cy < height; }
  /// Row-major index of cell (cx, cy) inside the grid.
  std::size_t index(int cx, int cy) const { return static_cast<std::size_t>(cy) * width + cx; }
  /// World x, y in cell units from the origin: cell cx spans [cx, cx + 1).
  double gridX(double x) const { return (x - originX) / resolution; }
  double gridY(double y) const { return (y - originY) / resolution; }
};

struct GridGeometryLimits {
  static constexpr double kMinResolution = 1e-3;  ///< [m/cell] 1 mm
  static constexpr double kMaxResolution = 1e2;   ///< [m/cell] 100 m
  static constexpr double kMaxAbsOrigin = 1e6;    ///< [m] |origin x|, |origin y| (1000 km)
  static constexpr double kMaxExtent = 1e5;       ///< [m] width and height in metres (100 km)
  /// [m] |x|, |y| of any world point a file may give (scenario poses, shapes, waypoints): the
  /// farthest corner a map within the limits can have.
  static constexpr double kMaxAbsCoordinate = kMaxAbsOrigin + kMaxExtent;
};

/// What is wrong with a grid geometry: the field it belongs to ("resolution", "origin", or
/// "width" / "height" for the extent) and a message that shows the value.
struct GridGeometryProblem {
  std::string field;
  std::string message;
};

/// Resolution finite and within [kMinResolution, kMaxResolution].
std::optional<GridGeometryProblem> checkResolution(double resolution);
/// Origin finite and within ±kMaxAbsOrigin on both axes.
std::optional<GridGeometryProblem> checkOrigin(double originX, double originY);
/// A world point: finite and within ±kMaxAbsCoordinate on both axes (field "point").
std::optional<GridGeometryProblem> checkWorldPoint(double x, double y);
/// A length (a size, a radius): finite, > 0 and at most kMaxExtent (field "length").
std::optional<GridGeometryProblem> checkWorldLength(double length);
/// All of the above plus width, height > 0, width·resolution, height·resolution ≤ kMaxExtent and
/// width·height within the map cell budget (InputLimits::max_map_cells, field "width").
std::optional<GridGeometryProblem> checkGridGeometry(int width, int height, double resolution, double originX,
                                                     double originY);

}  // namespace kinonav
