#include "kinonav/navigation/BandTracker.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/robot/VelocityLimits.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

BandTracker::BandTracker(RobotModel robot, ControllerSettings settings)
    : robot_(std::move(robot)), settings_(std::move(settings)) {
  if (settings_.law != "carrot" && settings_.law != "feedforward")
    throw InputError("controller", "law", "expected 'carrot' or 'feedforward', got '" + settings_.law + "'");
}

BodyVelocity BandTracker::command(const TrajectorySample& state) const {
  if (band_.empty()) return {};
  const double t = state.t;
  if (settings_.law == "carrot") {
    const double T = std::max(settings_.lookahead, 1e-3);
    const TrajectorySample carrot = band_.sampleAt(t + T);  // clamped to the band's end: the goal
    const double vxWorld = (carrot.x - state.x) / T;
    const double vyWorld = (carrot.y - state.y) / T;
    double wz = angleDifference(carrot.yaw, state.yaw) / T;
    const Eigen::Vector2d body = PlaneRotation(state.yaw).toBody(vxWorld, vyWorld);  // eq. 22
    double vx = body.x(), vy = body.y();
    clampToVelocityLimits(robot_, vx, vy, wz);
    return {vx, vy, wz};
  }
  // Where the band wants the robot now, and the velocity it wants one lag time ahead.
  const TrajectorySample now = band_.sampleAt(t);
  TrajectorySample ahead = band_.sampleAt(t + settings_.lookahead);
  if (t + settings_.lookahead >= band_.endTime()) {  // past the end: hold the last pose at rest
    ahead.vx = ahead.vy = ahead.wz = 0.0;
  }
  const double vxWorld = ahead.vx + settings_.k_position * (now.x - state.x);
  const double vyWorld = ahead.vy + settings_.k_position * (now.y - state.y);
  double wz = ahead.wz + settings_.k_yaw * angleDifference(now.yaw, state.yaw);
  const Eigen::Vector2d body = PlaneRotation(state.yaw).toBody(vxWorld, vyWorld);  // eq. 22
  double vx = body.x(), vy = body.y();
  clampToVelocityLimits(robot_, vx, vy, wz);
  return {vx, vy, wz};
}

}  // namespace kinonav
