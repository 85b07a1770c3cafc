#include "kinonav/navigation/BandTracker.h"

#include "kinonav/common/Angles.h"
#include "kinonav/robot/VelocityLimits.h"

#include <cmath>

namespace kinonav {

BandTracker::BandTracker(RobotModel robot, ControllerSettings settings)
    : robot_(std::move(robot)), settings_(settings) {}

BodyVelocity BandTracker::command(const TrajectorySample& state) const {
  if (band_.empty()) return {};
  const double t = state.t;
  // Where the band wants the robot now, and the velocity it wants one lag time ahead.
  const TrajectorySample now = band_.sampleAt(t);
  TrajectorySample ahead = band_.sampleAt(t + settings_.lookahead);
  if (t + settings_.lookahead >= band_.endTime()) {  // past the end: hold the last pose at rest
    ahead.vx = ahead.vy = ahead.wz = 0.0;
  }
  const double vxWorld = ahead.vx + settings_.k_position * (now.x - state.x);
  const double vyWorld = ahead.vy + settings_.k_position * (now.y - state.y);
  double wz = ahead.wz + settings_.k_yaw * angleDifference(now.yaw, state.yaw);
  const double c = std::cos(state.yaw), s = std::sin(state.yaw);
  double vx = c * vxWorld + s * vyWorld;  // world -> body (eq. 22)
  double vy = -s * vxWorld + c * vyWorld;
  clampToVelocityLimits(robot_, vx, vy, wz);
  return {vx, vy, wz};
}

}  // namespace kinonav
