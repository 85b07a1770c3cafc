#pragma once
/// \file
/// An obstacle of the simulated world that moves at constant speed: along a straight line, or back
/// and forth along a polyline of waypoints (bouncing at both ends).

#include "kinonav/navigation/Shape.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav {

class MovingObstacle {
public:
  /// Straight-line motion: the body (\p shapeAtOrigin, given around (0, 0)) sits at
  /// \p start + \p velocity * t.
  static MovingObstacle constantVelocity(std::string name, Shape shapeAtOrigin, const Eigen::Vector2d& start,
                                         const Eigen::Vector2d& velocity);
  /// Ping-pong along \p waypoints (>= 2, first = position at t = 0) at \p speed [m/s] > 0.
  static MovingObstacle bouncing(std::string name, Shape shapeAtOrigin, std::vector<Eigen::Vector2d> waypoints,
                                 double speed);

  const std::string& name() const { return name_; }
  const Shape& body() const { return body_; }
  const std::vector<Eigen::Vector2d>& waypoints() const { return waypoints_; }
  bool isBouncing() const { return !waypoints_.empty(); }

  /// Position of the body's reference point (the origin of body()) at time \p t >= 0.
  Eigen::Vector2d positionAt(double t) const;
  /// World-frame velocity at \p t (piecewise constant).
  Eigen::Vector2d velocityAt(double t) const;
  /// The body placed at positionAt(t).
  Shape shapeAt(double t) const { return body_.translated(positionAt(t)); }

private:
  /// Position and direction at arc length \p s along the out-and-back path.
  void alongPath(double s, Eigen::Vector2d& position, Eigen::Vector2d& direction) const;

  std::string name_;
  Shape body_;
  Eigen::Vector2d start_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d velocity_ = Eigen::Vector2d::Zero();
  std::vector<Eigen::Vector2d> waypoints_;
  std::vector<double> cumulative_;  ///< arc length at each waypoint
  double speed_ = 0.0;
};

}  // namespace kinonav
