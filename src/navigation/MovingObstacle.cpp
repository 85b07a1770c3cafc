#include "kinonav/navigation/MovingObstacle.h"

#include "kinonav/common/InputError.h"

#include <cmath>

namespace kinonav {

MovingObstacle MovingObstacle::constantVelocity(std::string name, Shape shapeAtOrigin, const Eigen::Vector2d& start,
                                                const Eigen::Vector2d& velocity) {
  if (!start.allFinite() || !velocity.allFinite())
    throw InputError("moving obstacle '" + name + "': start and velocity must be finite");
  MovingObstacle m;
  m.name_ = std::move(name);
  m.body_ = std::move(shapeAtOrigin);
  m.start_ = start;
  m.velocity_ = velocity;
  m.speed_ = velocity.norm();
  return m;
}

MovingObstacle MovingObstacle::bouncing(std::string name, Shape shapeAtOrigin, std::vector<Eigen::Vector2d> waypoints,
                                        double speed) {
  if (waypoints.size() < 2)
    throw InputError("moving obstacle '" + name + "': needs at least 2 waypoints, got " + std::to_string(waypoints.size()));
  if (!std::isfinite(speed) || !(speed > 0.0))
    throw InputError("moving obstacle '" + name + "': speed must be > 0, got " + std::to_string(speed));
  MovingObstacle m;
  m.name_ = std::move(name);
  m.body_ = std::move(shapeAtOrigin);
  m.cumulative_.push_back(0.0);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const double len = (waypoints[i] - waypoints[i - 1]).norm();
    if (!std::isfinite(len) || !(len > 0.0))
      throw InputError("moving obstacle '" + m.name_ + "': waypoints " + std::to_string(i - 1) + " and " +
                       std::to_string(i) + " coincide or are not finite");
    m.cumulative_.push_back(m.cumulative_.back() + len);
  }
  m.waypoints_ = std::move(waypoints);
  m.start_ = m.waypoints_.front();
  m.speed_ = speed;
  return m;
}

void MovingObstacle::alongPath(double s, Eigen::Vector2d& position, Eigen::Vector2d& direction) const {
  const double length = cumulative_.back();
  double u = std::fmod(std::max(0.0, s), 2.0 * length);
  double sign = 1.0;
  if (u > length) {  // on the way back
    u = 2.0 * length - u;
    sign = -1.0;
  }
  std::size_t i = 1;
  while (i + 1 < cumulative_.size() && cumulative_[i] < u) ++i;
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double w = (u - cumulative_[i - 1]) / seg;
  position = waypoints_[i - 1] + w * (waypoints_[i] - waypoints_[i - 1]);
  direction = sign * (waypoints_[i] - waypoints_[i - 1]) / seg;
}

Eigen::Vector2d MovingObstacle::positionAt(double t) const {
  if (!isBouncing()) return start_ + velocity_ * t;
  Eigen::Vector2d p, d;
  alongPath(speed_ * t, p, d);
  return p;
}

Eigen::Vector2d MovingObstacle::velocityAt(double t) const {
  if (!isBouncing()) return velocity_;
  Eigen::Vector2d p, d;
  alongPath(speed_ * t, p, d);
  return speed_ * d;
}

}  // namespace kinonav
