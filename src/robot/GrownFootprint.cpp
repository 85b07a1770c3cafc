#include "kinonav/robot/GrownFootprint.h"

#include <algorithm>

namespace kinonav {

RobotModel grownFootprint(const RobotModel& robot, double margin) {
  RobotModel grown = robot;
  if (robot.footprint.size() < 3) {
    grown.footprint.clear();
    grown.footprint_radius = robot.footprint_radius + margin;
    return grown;
  }
  const std::vector<Eigen::Vector2d>& p = robot.footprint;
  const std::size_t n = p.size();
  double area2 = 0.0;  // twice the signed area: > 0 counter-clockwise
  for (std::size_t i = 0; i < n; ++i) area2 += p[i].x() * p[(i + 1) % n].y() - p[(i + 1) % n].x() * p[i].y();
  const double side = area2 > 0.0 ? 1.0 : -1.0;
  auto outward = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d d = (b - a).normalized();
    return Eigen::Vector2d(side * d.y(), -side * d.x());
  };
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d n1 = outward(p[(i + n - 1) % n], p[i]), n2 = outward(p[i], p[(i + 1) % n]);
    // The vertex where both edges, moved by the margin, meet: m (n1 + n2) / (1 + n1 . n2).
    grown.footprint[i] = p[i] + margin * (n1 + n2) / std::max(1e-9, 1.0 + n1.dot(n2));
  }
  return grown;
}

}  // namespace kinonav
