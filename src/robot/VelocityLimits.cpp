#include "kinonav/robot/VelocityLimits.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

bool clampToVelocityLimits(const RobotModel& robot, double& vx, double& vy, double& wz) {
  const double in[3] = {vx, vy, wz};
  if (!std::isfinite(vx)) vx = 0.0;
  if (!std::isfinite(vy)) vy = 0.0;
  if (!std::isfinite(wz)) wz = 0.0;
  vx = std::clamp(vx, -robot.max_vel_x_backwards, robot.max_vel_x);
  vy = std::clamp(vy, -robot.max_vel_y, robot.max_vel_y);
  wz = std::clamp(wz, -robot.max_vel_theta, robot.max_vel_theta);
  if (robot.max_vel_trans > 0.0) {
    const double speed = std::hypot(vx, vy);
    if (speed > robot.max_vel_trans) {
      // Scaling both axes by the same factor keeps the direction of travel (and both per-axis
      // limits, since the factor is < 1).
      const double k = robot.max_vel_trans / speed;
      vx *= k;
      vy *= k;
    }
  }
  // A non-finite input never compares equal, so it counts as clamped.
  return !(vx == in[0] && vy == in[1] && wz == in[2]);
}

}  // namespace kinonav
