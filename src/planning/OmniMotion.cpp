#include "kinonav/planning/OmniMotion.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/QueryCheck.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {

constexpr double kEps = 1e-9;
/// 3-point Gauss-Legendre on [0, 1]: exact for polynomials of degree <= 5.
constexpr double kNode[3] = {0.5 - 0.38729833462074168852, 0.5, 0.5 + 0.38729833462074168852};
constexpr double kWeight[3] = {5.0 / 18.0, 8.0 / 18.0, 5.0 / 18.0};
/// Largest turn over one quadrature sub-interval [rad].
constexpr double kMaxTurnPerStep = 0.5;

void requireLimit(const RobotModel& robot, double value, const char* field, bool positive) {
  const std::string source = robot.source.empty() ? "robot '" + robot.name + "'" : robot.source;
  if (!std::isfinite(value) || (positive ? !(value > 0.0) : value < 0.0))
    throw InputError(source, field,
                     std::string("must be ") + (positive ? "> 0" : ">= 0") + " for the omni planning model, got " +
                         numberText(value));
}

}  // namespace

OmniLimits OmniLimits::fromRobot(const RobotModel& robot) {
  requireLimit(robot, robot.max_vel_x, "max_vel_x", true);
  requireLimit(robot, robot.max_vel_x_backwards, "max_vel_x_backwards", false);
  requireLimit(robot, robot.max_vel_y, "max_vel_y", false);
  requireLimit(robot, robot.max_vel_theta, "max_vel_theta", true);
  requireLimit(robot, robot.max_vel_trans, "max_vel_trans", false);
  requireLimit(robot, robot.acc_lim_x, "acc_lim_x", true);
  requireLimit(robot, robot.acc_lim_y, "acc_lim_y", robot.max_vel_y > 0.0);
  requireLimit(robot, robot.acc_lim_theta, "acc_lim_theta", true);
  OmniLimits l;
  l.max_vel_x = robot.max_vel_x;
  l.max_vel_x_backwards = robot.max_vel_x_backwards;
  l.max_vel_y = robot.max_vel_y;
  l.max_vel_theta = robot.max_vel_theta;
  l.max_vel_trans = robot.max_vel_trans;
  l.acc_lim_x = robot.acc_lim_x;
  l.acc_lim_y = robot.acc_lim_y;
  l.acc_lim_theta = robot.acc_lim_theta;
  return l;
}

double OmniLimits::maxPlanarSpeed() const {
  const double box = std::hypot(std::max(max_vel_x, max_vel_x_backwards), max_vel_y);
  return max_vel_trans > 0.0 ? std::min(box, max_vel_trans) : box;
}

OmniMotion::OmniMotion(const OmniLimits& limits) : limits_(limits) {}

void OmniMotion::bodyVelocity(const double* x, double& vbx, double& vby) {
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  vbx = c * x[3] + s * x[4];
  vby = -s * x[3] + c * x[4];
}

void OmniMotion::integrate(const double* x, const double* u, double t, double* out) {
  double vbx0 = 0.0, vby0 = 0.0;
  bodyVelocity(x, vbx0, vby0);
  const double yaw0 = x[2], w0 = x[5];
  const double w1 = w0 + u[2] * t;
  // |wz| is largest at an end (affine): the turn over the motion is at most max(|w0|, |w1|) t.
  const int steps = std::max(1, static_cast<int>(std::ceil(std::max(std::fabs(w0), std::fabs(w1)) * t / kMaxTurnPerStep)));
  const double h = t / steps;
  double px = x[0], py = x[1];
  for (int k = 0; k < steps; ++k)
    for (int j = 0; j < 3; ++j) {
      const double s = (k + kNode[j]) * h;
      const double yaw = yaw0 + w0 * s + 0.5 * u[2] * s * s;
      const double vbx = vbx0 + u[0] * s, vby = vby0 + u[1] * s;
      const double c = std::cos(yaw), sn = std::sin(yaw);
      px += kWeight[j] * h * (c * vbx - sn * vby);
      py += kWeight[j] * h * (sn * vbx + c * vby);
    }
  const double yaw1 = yaw0 + w0 * t + 0.5 * u[2] * t * t;
  const double vbx1 = vbx0 + u[0] * t, vby1 = vby0 + u[1] * t;
  const double c = std::cos(yaw1), sn = std::sin(yaw1);
  out[0] = px;
  out[1] = py;
  out[2] = normalizeAngle(yaw1);
  out[3] = c * vbx1 - sn * vby1;
  out[4] = sn * vbx1 + c * vby1;
  out[5] = w1;
}

void OmniMotion::sampleBetween(const double* x0, const double* x1, double t, double s, double* out) {
  const double r = s / t, r2 = r * r, r3 = r2 * r;
  // Hermite basis on [0, 1] and its derivative.
  const double h00 = 2 * r3 - 3 * r2 + 1, h10 = r3 - 2 * r2 + r, h01 = -2 * r3 + 3 * r2, h11 = r3 - r2;
  const double d00 = (6 * r2 - 6 * r) / t, d10 = 3 * r2 - 4 * r + 1, d01 = (-6 * r2 + 6 * r) / t, d11 = 3 * r2 - 2 * r;
  for (int i = 0; i < 2; ++i) {
    out[i] = h00 * x0[i] + h10 * t * x0[3 + i] + h01 * x1[i] + h11 * t * x1[3 + i];
    out[3 + i] = d00 * x0[i] + d10 * x0[3 + i] + d01 * x1[i] + d11 * x1[3 + i];
  }
  const double alpha = (x1[5] - x0[5]) / t;
  out[2] = normalizeAngle(x0[2] + x0[5] * s + 0.5 * alpha * s * s);
  out[5] = x0[5] + alpha * s;
}

void OmniMotion::worldAcceleration(const double* x, const double* u, double& ax, double& ay) {
  double vbx = 0.0, vby = 0.0;
  bodyVelocity(x, vbx, vby);
  const double bx = u[0] - x[5] * vby, by = u[1] + x[5] * vbx;  // a_b + wz S v_b
  const double c = std::cos(x[2]), s = std::sin(x[2]);
  ax = c * bx - s * by;
  ay = s * bx + c * by;
}

double OmniMotion::effort(const double* x, const double* u, double t) {
  if (!(t > 0.0)) return 0.0;
  double vbx0 = 0.0, vby0 = 0.0;
  bodyVelocity(x, vbx0, vby0);
  // |a_w|^2 = (ux - wz v_by)^2 + (uy + wz v_bx)^2: degree 4 in s, so 3-point Gauss-Legendre is exact.
  double sum = 0.0;
  for (int j = 0; j < 3; ++j) {
    const double s = kNode[j] * t;
    const double w = x[5] + u[2] * s;
    const double bx = u[0] - w * (vby0 + u[1] * s), by = u[1] + w * (vbx0 + u[0] * s);
    sum += kWeight[j] * (bx * bx + by * by);
  }
  return sum * t + u[2] * u[2] * t;
}

OmniVelocityExcess OmniMotion::excess(const double* x) const {
  double vbx = 0.0, vby = 0.0;
  bodyVelocity(x, vbx, vby);
  return excess(vbx, vby, x[5]);
}

OmniVelocityExcess OmniMotion::excess(double vbx, double vby, double wz) const {
  OmniVelocityExcess e;
  e.value[0] = std::max(0.0, vbx - limits_.max_vel_x);
  e.value[1] = std::max(0.0, -vbx - limits_.max_vel_x_backwards);
  e.value[2] = std::max(0.0, std::fabs(vby) - limits_.max_vel_y);
  e.value[3] = std::max(0.0, std::fabs(wz) - limits_.max_vel_theta);
  if (limits_.max_vel_trans > 0.0) e.value[4] = std::max(0.0, std::hypot(vbx, vby) - limits_.max_vel_trans);
  return e;
}

namespace {
bool excessAllowed(const OmniVelocityExcess& e, const OmniVelocityExcess& start) {
  for (int i = 0; i < 5; ++i)
    if (e.value[i] > kEps && !(e.value[i] < start.value[i])) return false;
  return true;
}
}  // namespace

bool OmniMotion::velocityAllowed(const double* from, const double* u, double t) const {
  double vbx = 0.0, vby = 0.0;
  bodyVelocity(from, vbx, vby);
  const OmniVelocityExcess e = excess(vbx + u[0] * t, vby + u[1] * t, from[5] + u[2] * t);
  bool anyOver = false;
  for (double v : e.value) anyOver = anyOver || v > kEps;
  return !anyOver || excessAllowed(e, excess(vbx, vby, from[5]));
}

bool OmniMotion::velocityAllowed(const double* from, const double* end) const {
  const OmniVelocityExcess e = excess(end);
  bool anyOver = false;
  for (double v : e.value) anyOver = anyOver || v > kEps;
  if (!anyOver) return true;
  const OmniVelocityExcess s = excess(from);
  for (int i = 0; i < 5; ++i)
    if (e.value[i] > kEps && !(e.value[i] < s.value[i])) return false;
  return true;
}

bool OmniMotion::controlAllowed(const double* u) const {
  const double lim[3] = {limits_.acc_lim_x, limits_.acc_lim_y, limits_.acc_lim_theta};
  for (int i = 0; i < 3; ++i)
    if (std::fabs(u[i]) > lim[i] * (1.0 + kEps) + kEps) return false;
  return true;
}

void OmniMotion::clampControl(double* u) const {
  const double lim[3] = {limits_.acc_lim_x, limits_.acc_lim_y, limits_.acc_lim_theta};
  for (int i = 0; i < 3; ++i) u[i] = std::clamp(u[i], -lim[i], lim[i]);
}

}  // namespace kinonav
