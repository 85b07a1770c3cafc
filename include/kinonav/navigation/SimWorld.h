#pragma once
/// \file
/// The hidden "true" world of a simulation: the known map plus its differences (obstacles added,
/// regions removed) and the moving obstacles. The robot never reads it directly; only the lidar
/// and the collision referee do.

#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/navigation/MovingObstacle.h"
#include "kinonav/navigation/Shape.h"

#include <Eigen/Core>

#include <vector>

namespace kinonav {

/// What the cells marked Unknown in the known map really contain.
enum class UnknownTruth { Occupied, Free };

class SimWorld {
public:
  SimWorld() = default;
  /// The true grid starts as \p known with its Unknown cells resolved by \p unknownCells.
  explicit SimWorld(OccupancyGrid known, UnknownTruth unknownCells = UnknownTruth::Occupied);

  /// Cells whose centre lies in \p shape become occupied in the true world.
  void addObstacle(const Shape& shape);
  /// Cells whose centre lies in \p shape become free in the true world.
  void removeRegion(const Shape& shape);
  void addMovingObstacle(MovingObstacle obstacle);

  const OccupancyGrid& knownMap() const { return known_; }
  /// The true static world: only Free and Occupied cells.
  const OccupancyGrid& trueGrid() const { return truth_; }
  const std::vector<MovingObstacle>& movingObstacles() const { return moving_; }
  const std::vector<Shape>& addedShapes() const { return added_; }
  const std::vector<Shape>& removedShapes() const { return removed_; }
  UnknownTruth unknownTruth() const { return unknownTruth_; }

  /// Exact test of a world-frame footprint polygon against the true world at time \p t: occupied
  /// cells (squares; outside the grid counts as occupied) and the moving obstacles. Touching counts.
  bool footprintCollides(const std::vector<Eigen::Vector2d>& footprint, double t) const;
  /// Exact distance from the footprint to the nearest true obstacle at time \p t, capped at
  /// \p maxDistance (returned when nothing is closer); 0 in collision.
  double clearance(const std::vector<Eigen::Vector2d>& footprint, double t, double maxDistance) const;

private:
  /// Distance to the nearest occupied cell within \p maxDistance (static part only).
  double staticClearance(const std::vector<Eigen::Vector2d>& footprint, double maxDistance) const;
  void paint(const Shape& shape, CellState state);

  OccupancyGrid known_;
  OccupancyGrid truth_;
  UnknownTruth unknownTruth_ = UnknownTruth::Occupied;
  std::vector<Shape> added_;
  std::vector<Shape> removed_;
  std::vector<MovingObstacle> moving_;
};

}  // namespace kinonav
