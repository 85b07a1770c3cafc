#pragma once
/// \file
/// A moving obstacle as the robot perceives it: a disc that keeps its estimated velocity
/// (constant-velocity prediction), and the trail it has been seen walking. A walker that turns
/// back (at the end of its track, or anywhere) is not foreseen by its velocity, which lags every
/// turn; its trail is where it may walk again: reachableOnTrail(t) bounds where it can be at t
/// when it goes back along the trail instead of keeping its velocity. CostmapUpdater produces
/// both from its lidar tracks (positions over time only); the EvasionPlanner keeps the robot
/// clear of where they are going.

#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace kinonav {

struct PredictedObstacle {
  int id = -1;                                          ///< track id (LaserScan::source)
  Eigen::Vector2d position = Eigen::Vector2d::Zero();   ///< disc centre at \p stamp, world frame
  Eigen::Vector2d velocity = Eigen::Vector2d::Zero();   ///< world frame [m/s]; zero while unknown
  double radius = 0.0;                                  ///< disc covering the whole obstacle [m]
  double stamp = 0.0;                                   ///< time of the observation [s]
  /// Disc centres observed over the trail window, oldest first, simplified to within
  /// trail_tolerance; ends at \p position. Empty: no trail (only the velocity is known).
  std::vector<Eigen::Vector2d> trail;
  double trail_tolerance = 0.0;  ///< how far the simplified trail may lie from the observed centres [m]
  double trail_speed = 0.0;      ///< the highest speed observed along the trail [m/s]

  /// Predicted centre at time \p t (constant velocity).
  Eigen::Vector2d positionAt(double t) const { return position + velocity * (t - stamp); }
  /// How far from \p position the obstacle may have gone along its trail by time \p t [m]: the
  /// trail's points within this distance of \p position are where it may be then.
  double reachableOnTrail(double t) const { return trail_speed * std::max(0.0, t - stamp); }
};

}  // namespace kinonav
