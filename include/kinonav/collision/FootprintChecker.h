#pragma once
/// \file
/// Exact collision and distance checks of a robot footprint at a pose (x, y, yaw) against the
/// obstacles of a costmap's grid, with FCL.
///
/// What collides: the footprint polygon (a closed set) intersecting an obstacle cell (a closed
/// square: Occupied, and Unknown unless configured free) or reaching outside the map (the region
/// outside the grid is an obstacle).
///
/// Representation (why): occupied cells are merged into rectangles (run-length rows merged
/// vertically, see occupiedRectangles()) and inserted as fcl::Box objects into one
/// fcl::DynamicAABBTreeCollisionManager. Indoor and benchmark maps are mostly walls and blocks,
/// so the merge cuts the object count by one to two orders of magnitude, and a box-vs-footprint
/// test is exact at cell resolution. FCL's alternative, an octree (fcl::OcTree over octomap), is
/// built for sparse 3-D voxels: in 2-D it adds a dependency, a depth-first tree of cells of
/// every size and per-leaf tests, without being more exact. The map border is not boxed: a
/// footprint reaches outside the map exactly when one of its vertices does (the map is convex),
/// which is checked directly.
///
/// Footprint shapes: a rectangle aligned with the body axes becomes an fcl::Box, another convex
/// polygon an fcl::Convex prism, a circle (footprint_radius) an fcl::Sphere (exact in the plane
/// z = 0), a point robot a tiny sphere; a non-convex polygon is triangulated (ear clipping) into
/// convex prisms whose union is the polygon.
///
/// Fast path: the costmap's distance field d (exact Euclidean distance between cell centres)
/// bounds the distance D from the centre p to the obstacles: with c the centre of p's cell,
/// e = |p - c| <= h (h = half a cell diagonal) and r = resolution / 2,
///   d(c) - e - h <= D(p) <= d(c) + e - r.
/// The pose is free when the lower bound exceeds the circumscribed radius (the footprint lies
/// within it; at worst "circumscribed radius + one cell diagonal" from the field's value), and in
/// collision when the upper bound is below the inscribed radius (the inscribed disc lies inside
/// the footprint at every heading). Only poses in between go to FCL. The fast path never
/// changes an answer; stats() counts how often it decides.
///
/// Thread safety: all queries are const and may run concurrently (each builds its own FCL
/// query object; the statistics are atomic counters).

#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include <cstdint>
#include <memory>
#include <optional>

namespace kinonav {

struct FootprintCheckerOptions {
  /// Unknown cells are obstacles? Unset: as the costmap (CostmapParams::unknown_is_obstacle).
  std::optional<bool> unknown_is_obstacle;
  /// Decide clear-cut poses from the distance field (true) or always ask FCL (false, for tests).
  bool use_fast_path = true;
};

/// Query counters since construction or resetStats().
struct FootprintCheckerStats {
  std::uint64_t queries = 0;         ///< inCollision + signedDistance + clearance calls
  std::uint64_t out_of_map = 0;      ///< decided because the footprint leaves the map
  std::uint64_t fast_free = 0;       ///< decided free by the distance field
  std::uint64_t fast_collision = 0;  ///< decided in collision by the distance field
  std::uint64_t fcl_collide = 0;     ///< FCL broadphase collision queries
  std::uint64_t fcl_distance = 0;    ///< FCL broadphase distance queries
  /// Share of queries decided without FCL.
  double fastShare() const {
    return queries ? static_cast<double>(out_of_map + fast_free + fast_collision) / static_cast<double>(queries) : 0.0;
  }
};

class FootprintChecker {
public:
  /// Copies what it needs from \p costmap (grid geometry, distance field) and \p robot. Throws
  /// InputError (naming the robot file and field) for an invalid footprint.
  FootprintChecker(const Costmap& costmap, const RobotModel& robot, FootprintCheckerOptions options = {});
  ~FootprintChecker();
  FootprintChecker(const FootprintChecker&) = delete;
  FootprintChecker& operator=(const FootprintChecker&) = delete;

  /// True when the footprint at (x, y, yaw) touches an obstacle cell or leaves the map (also
  /// for a non-finite x, y or yaw).
  bool inCollision(double x, double y, double yaw) const;
  /// Distance [m] from the footprint at (x, y, yaw) to the nearest obstacle cell or the map
  /// border; 0 when in collision (no penetration depth is computed).
  double signedDistance(double x, double y, double yaw) const;
  /// min(signedDistance, maxDistance), cheaper: when the distance field proves the clearance is at
  /// least \p maxDistance, FCL is not asked. Meant for cost terms that ignore far obstacles.
  double clearance(double x, double y, double yaw, double maxDistance) const;

  const RobotModel& robot() const;
  double inscribedRadius() const;     ///< radius of the disc inside the footprint at every heading
  double circumscribedRadius() const; ///< radius of the disc containing the footprint
  std::size_t obstacleBoxCount() const;  ///< merged rectangles in the FCL broadphase
  std::size_t footprintPieceCount() const;  ///< convex pieces of the footprint
  bool unknownIsObstacle() const;

  FootprintCheckerStats stats() const;
  void resetStats();

  struct Impl;

private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace kinonav
