#include "kinonav/navigation/EvasionManoeuvre.h"

#include "kinonav/common/Angles.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinonav {

namespace {

constexpr double kEps = 1e-9;

/// Largest speed along the body-frame unit direction \p u within the per-axis limits (and the
/// total planar speed limit); 0 when the robot cannot move that way.
double speedLimitAlong(const RobotModel& r, const Eigen::Vector2d& u) {
  double v = std::numeric_limits<double>::infinity();
  if (u.x() > kEps) v = std::min(v, r.max_vel_x / u.x());
  if (u.x() < -kEps) v = std::min(v, r.max_vel_x_backwards / -u.x());
  if (std::fabs(u.y()) > kEps) v = std::min(v, r.max_vel_y / std::fabs(u.y()));
  if (r.max_vel_trans > 0.0) v = std::min(v, r.max_vel_trans);
  return std::isfinite(v) ? v : 0.0;
}

/// One body axis of a shift: to \p distance from \p speed, within the axis's limits.
struct ShiftLimits {
  double forward, backward, side;
};

ShiftLimits shiftLimits(const RobotModel& robot, bool lateral) {
  ShiftLimits l{robot.max_vel_x, robot.max_vel_x_backwards, robot.max_vel_y};
  if (robot.max_vel_trans > 0.0) {  // both axes at their limits stay within the planar limit
    const double cap = lateral ? std::sqrt(std::max(0.0, robot.max_vel_trans * robot.max_vel_trans - l.side * l.side))
                               : robot.max_vel_trans;
    l.forward = std::min(l.forward, cap);
    l.backward = std::min(l.backward, cap);
    l.side = std::min(l.side, robot.max_vel_trans);
  }
  return l;
}

}  // namespace

const char* toString(Manoeuvre manoeuvre) {
  switch (manoeuvre) {
    case Manoeuvre::Brake: return "brake";
    case Manoeuvre::Shift: return "shift";
    case Manoeuvre::TurnAndWalk: return "turn_and_walk";
  }
  return "?";
}

Eigen::Vector2d worldToBody(const Eigen::Vector2d& world, double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * world.x() + s * world.y(), -s * world.x() + c * world.y()};
}

double accelLimitAlong(const RobotModel& r, const Eigen::Vector2d& u) {
  double a = std::numeric_limits<double>::infinity();
  if (std::fabs(u.x()) > 1e-9) a = std::min(a, r.acc_lim_x / std::fabs(u.x()));
  if (std::fabs(u.y()) > 1e-9) a = std::min(a, r.acc_lim_y / std::fabs(u.y()));
  return std::isfinite(a) ? a : 0.0;
}

ManoeuvreStart::ManoeuvreStart(const RobotModel& robot, const TrajectorySample& start_, const TrajectorySample& rest_)
    : start(start_), rest(rest_), alpha(robot.acc_lim_theta) {
  yawBrakeTime = std::fabs(start.wz) / alpha;
  yawBrakeSign = start.wz >= 0.0 ? 1.0 : -1.0;
  const double tw = yawBrakeTime;
  shiftYaw = normalizeAngle(start.yaw + start.wz * tw - 0.5 * yawBrakeSign * alpha * tw * tw);
}

std::pair<double, double> ManoeuvreStart::yawAt(double t) const {
  const double tau = std::min(t - start.t, yawBrakeTime);
  return {normalizeAngle(start.yaw + start.wz * tau - 0.5 * yawBrakeSign * alpha * tau * tau),
          tau < yawBrakeTime ? start.wz - yawBrakeSign * alpha * tau : 0.0};
}

TrajectorySample EvasionManoeuvre::atRest(double t) const {
  TrajectorySample s;
  s.t = t;
  s.x = from_.rest.x;
  s.y = from_.rest.y;
  s.yaw = from_.rest.yaw;
  return s;
}

ShiftManoeuvre::ShiftManoeuvre(const RobotModel& robot, const ManoeuvreStart& from, const Eigen::Vector2d& target)
    : EvasionManoeuvre(from),
      x_(0.0, 0.0, 0.0, 0.0, 0.0),
      y_(0.0, 0.0, 0.0, 0.0, 0.0),
      cos_(std::cos(from.shiftYaw)),
      sin_(std::sin(from.shiftYaw)) {
  const TrajectorySample& start = from.start;
  const Eigen::Vector2d v0 = worldToBody(Eigen::Vector2d(start.vx, start.vy), from.shiftYaw);
  const Eigen::Vector2d d = worldToBody(target - Eigen::Vector2d(start.x, start.y), from.shiftYaw);
  const ShiftLimits l = shiftLimits(robot, std::fabs(d.y()) > kEps || std::fabs(v0.y()) > kEps);
  x_ = TimeOptimalProfile(d.x(), v0.x(), l.forward, l.backward, robot.acc_lim_x);
  y_ = TimeOptimalProfile(d.y(), v0.y(), l.side, l.side, robot.acc_lim_y);
  arrival_ = start.t + std::max({x_.total(), y_.total(), from.yawBrakeTime});
}

TrajectorySample ShiftManoeuvre::sampleAt(double t) const {
  TrajectorySample s = atRest(t);
  const TrajectorySample& start = from_.start;
  double bx, bvx, bax, by, bvy, bay;
  x_.at(t - start.t, bx, bvx, bax);
  y_.at(t - start.t, by, bvy, bay);
  s.x = start.x + cos_ * bx - sin_ * by;
  s.y = start.y + sin_ * bx + cos_ * by;
  s.vx = cos_ * bvx - sin_ * bvy;
  s.vy = sin_ * bvx + cos_ * bvy;
  s.ax = cos_ * bax - sin_ * bay;
  s.ay = sin_ * bax + cos_ * bay;
  std::tie(s.yaw, s.wz) = from_.yawAt(t);
  return s;
}

TurnAndWalkManoeuvre::TurnAndWalkManoeuvre(const RobotModel& robot, const ManoeuvreStart& from,
                                           const Eigen::Vector2d& target)
    : EvasionManoeuvre(from) {
  const Eigen::Vector2d d = target - Eigen::Vector2d(from.rest.x, from.rest.y);
  const double length = d.norm();
  direction_ = d / length;
  finalYaw_ = std::atan2(direction_.y(), direction_.x());
  turn_ = angleDifference(finalYaw_, from.rest.yaw);
  rotation_.emplace(std::fabs(turn_), robot.max_vel_theta, robot.acc_lim_theta);
  walk_.emplace(length, speedLimitAlong(robot, Eigen::Vector2d(1.0, 0.0)), robot.acc_lim_x);
  walkStart_ = from.rest.t + rotation_->total();
  arrival_ = from.rest.t + rotation_->total() + walk_->total();
}

TrajectorySample TurnAndWalkManoeuvre::sampleAt(double t) const {
  TrajectorySample s = atRest(t);
  const TrajectorySample& rest = from_.rest;
  if (t < walkStart_) {
    double a = 0.0, w = 0.0, dw = 0.0;
    rotation_->at(t - rest.t, a, w, dw);
    const double sign = turn_ >= 0.0 ? 1.0 : -1.0;
    s.yaw = normalizeAngle(rest.yaw + sign * a);
    s.wz = sign * w;
  } else {
    double along = 0.0, v = 0.0, acc = 0.0;
    walk_->at(t - walkStart_, along, v, acc);
    s.yaw = finalYaw_;
    s.x = rest.x + direction_.x() * along;
    s.y = rest.y + direction_.y() * along;
    s.vx = direction_.x() * v;
    s.vy = direction_.y() * v;
    s.ax = direction_.x() * acc;
    s.ay = direction_.y() * acc;
  }
  return s;
}

}  // namespace kinonav
