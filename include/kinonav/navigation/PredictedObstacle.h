#pragma once
/// \file
/// A moving obstacle as the robot perceives it: a disc that keeps its estimated velocity
/// (constant-velocity prediction). CostmapUpdater produces them from its lidar tracks; the
/// EvasionPlanner keeps the robot clear of where they are going.

#include <Eigen/Core>

namespace kinonav {

struct PredictedObstacle {
  int id = -1;                                          ///< track id (LaserScan::source)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   ///< disc centre at \p stamp, world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();   ///< world frame [m/s]; zero while unknown
  double radius = 0.0;                                  ///< disc covering the whole obstacle [m]
  double stamp = 0.0;                                   ///< time of the observation [s]

  /// Predicted centre at time \p t (constant velocity).
  Eigen::Vector2d positionAt(double t) const { return position + velocity * (t - stamp); }
};

}  // namespace kinonav
