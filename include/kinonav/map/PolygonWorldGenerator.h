#pragma once
/// \file
/// Random worlds of irregular polygon obstacles inside a walled rectangle, like the paper's
/// ~30 m x 30 m simulation map (§V-B). Seeded: the same parameters and seed give the same map on
/// every platform (own uniform sampling on std::mt19937_64, no implementation-defined
/// distributions).

#include "kinonav/map/OccupancyGrid.h"

#include <Eigen/Core>

#include <cstdint>
#include <string>
#include <vector>

namespace kinonav {

struct PolygonWorldParams {
  double width = 30.0;               ///< [m] outer size in x, walls included
  double height = 30.0;              ///< [m] outer size in y, walls included
  double resolution = 0.05;          ///< [m] cell size
  double wall_thickness = 0.2;       ///< [m] the walls around the rectangle
  int obstacle_count = 40;           ///< obstacles to place (fewer when no room is left; see PolygonWorld::placed)
  double min_obstacle_radius = 0.6;  ///< [m] smallest circumradius of an obstacle
  double max_obstacle_radius = 3.2;  ///< [m] largest circumradius (sizes are log-uniform in between)
  /// [m] least free distance between two obstacles and between an obstacle and a wall, so that
  /// the free space stays connected and passable for a robot narrower than this.
  double min_gap = 1.2;
  double nonconvex_fraction = 0.5;   ///< share of obstacles that are non-convex (star-shaped) polygons
  /// [m] radius of the two discs kept free in the lower-left and upper-right corners (start and
  /// goal areas); their centres are wall_thickness + radius + 0.5 m from both walls. 0 = none.
  double corner_clear_radius = 1.5;
  int placement_attempts = 300;      ///< tries per obstacle before it is given up
  std::uint64_t seed = 1;

  /// Throws InputError naming the field when a value makes no sense.
  void validate() const;
};

/// One obstacle in world coordinates (counter-clockwise vertices).
struct PolygonObstacle {
  std::vector<Eigen::Vector2d> vertices;
  bool convex = true;
};

struct PolygonWorld {
  OccupancyGrid grid;                      ///< origin (0, 0), walls occupied, the rest free
  std::vector<PolygonObstacle> obstacles;  ///< in placement order
  int requested = 0;                       ///< obstacle_count asked for
  int placed = 0;                          ///< obstacles that found room
  int layouts_tried = 1;                   ///< layouts generated until the free space was connected
  std::size_t cells_filled_by_repair = 0;  ///< free cells of stray pockets turned occupied (normally 0)
  std::vector<Eigen::Vector2d> clear_zone_centres;  ///< the corner discs kept free
};

class PolygonWorldGenerator {
public:
  explicit PolygonWorldGenerator(PolygonWorldParams params);  ///< validates \p params
  const PolygonWorldParams& params() const { return params_; }

  /// Generates the world. Obstacles are kept min_gap apart (exact polygon distances), so the free
  /// space is connected by construction; a 4-connected flood fill verifies it on the grid, a
  /// disconnected layout is regenerated (up to 10 times) and, failing that, stray pockets are
  /// filled so that exactly one free component remains.
  PolygonWorld generate() const;

  /// A short description for file headers: "polygon world 30x30 m, 0.05 m cells, 45 obstacles, gap 1.2 m, seed 1".
  std::string describe() const;

private:
  PolygonWorldParams params_;
};

}  // namespace kinonav
