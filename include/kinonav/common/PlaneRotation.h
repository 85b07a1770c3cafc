#pragma once
/// \file
/// The rotation R(yaw) of the plane between the world frame and the robot's body frame (REP-103:
/// x forward, y left), with its cosine and sine computed once for several vectors.

#include <Eigen/Core>

#include <cmath>

namespace kinonav {

class PlaneRotation {
public:
  explicit PlaneRotation(double yaw) : c_(std::cos(yaw)), s_(std::sin(yaw)) {}

  /// R(yaw)^T (x, y): a world-frame vector in the body frame (eq. 22).
  Eigen::Vector2d toBody(double x, double y) const { return {c_ * x + s_ * y, -s_ * x + c_ * y}; }
  Eigen::Vector2d toBody(const Eigen::Vector2d& world) const { return toBody(world.x(), world.y()); }
  /// R(yaw) (x, y): a body-frame vector in the world frame.
  Eigen::Vector2d toWorld(double x, double y) const { return {c_ * x - s_ * y, s_ * x + c_ * y}; }
  Eigen::Vector2d toWorld(const Eigen::Vector2d& body) const { return toWorld(body.x(), body.y()); }
  /// (x, y) + R(yaw) (bx, by): the world position of body point (bx, by) of a body at (x, y).
  Eigen::Vector2d placeAt(double x, double y, double bx, double by) const {
    return {x + c_ * bx - s_ * by, y + s_ * bx + c_ * by};
  }

  double cos() const { return c_; }
  double sin() const { return s_; }

private:
  double c_, s_;
};

}  // namespace kinonav
