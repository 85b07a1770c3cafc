#include "kinonav/robot/SimulatedQuadruped.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/NumberChecks.h"
#include "kinonav/common/PlaneRotation.h"
#include "kinonav/robot/VelocityLimits.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav {

SimulatedQuadruped::SimulatedQuadruped(RobotModel robot, SimulatedQuadrupedParams params, PlanarPose start)
    : robot_(std::move(robot)), params_(params), pose_(start), rng_(params.seed) {
  requireNonNegative(params_.time_constant, "SimulatedQuadruped", "time_constant");
  requireNonNegative(params_.linear_noise, "SimulatedQuadruped", "linear_noise");
  requireNonNegative(params_.angular_noise, "SimulatedQuadruped", "angular_noise");
  if (!std::isfinite(params_.max_substep) || !(params_.max_substep > 0.0))
    throw std::invalid_argument("SimulatedQuadruped: max_substep must be > 0");
  pose_.yaw = normalizeAngle(pose_.yaw);
}

void SimulatedQuadruped::setCommand(double vx, double vy, double wz) {
  clampToVelocityLimits(robot_, vx, vy, wz);
  cmd_[0] = vx;
  cmd_[1] = vy;
  cmd_[2] = wz;
}

void SimulatedQuadruped::reset(PlanarPose pose, double vx, double vy, double wz) {
  pose_ = pose;
  pose_.yaw = normalizeAngle(pose_.yaw);
  vel_[0] = vx;
  vel_[1] = vy;
  vel_[2] = wz;
}

void SimulatedQuadruped::trackingRate(double rate[3]) const {
  const double acc[3] = {robot_.acc_lim_x, robot_.acc_lim_y, robot_.acc_lim_theta};
  const double T = params_.time_constant;
  for (int k = 0; k < 3; ++k) {
    const double err = cmd_[k] - vel_[k];
    // With T = 0 the base accelerates at its limit until it reaches the command.
    const double r = T > 0.0 ? err / T : (err > 0.0 ? acc[k] : (err < 0.0 ? -acc[k] : 0.0));
    rate[k] = std::clamp(r, -acc[k], acc[k]);
  }
}

void SimulatedQuadruped::step(double dt) {
  if (!std::isfinite(dt) || dt < 0.0) throw std::invalid_argument("SimulatedQuadruped::step: dt must be >= 0");
  if (dt == 0.0) return;
  const auto n = static_cast<long>(std::ceil(dt / params_.max_substep - 1e-9));
  const double h = dt / static_cast<double>(std::max(1L, n));
  for (long i = 0; i < std::max(1L, n); ++i) substep(h);
  time_ += dt;
}

void SimulatedQuadruped::substep(double h) {
  const double acc[3] = {robot_.acc_lim_x, robot_.acc_lim_y, robot_.acc_lim_theta};
  const double T = params_.time_constant;
  double mean[3];  // mean velocity over the sub-step, per axis
  for (int k = 0; k < 3; ++k) {
    const double err = cmd_[k] - vel_[k];
    // Exact first-order response over h, v <- c + (v - c) e^{-h/T}; the change is then capped at
    // acc_lim * h, which is exact while the limit holds for the whole sub-step.
    const double decay = T > 0.0 ? -std::expm1(-h / T) : 1.0;  // 1 - e^{-h/T}
    const double unlimited = err * decay;
    const double limit = acc[k] * h;
    if (std::fabs(unlimited) <= limit) {
      // Integral of the exponential: c h - (c - v0) T (1 - e^{-h/T}).
      mean[k] = T > 0.0 ? cmd_[k] - err * T * decay / h : vel_[k] + 0.5 * unlimited;
      vel_[k] += unlimited;
    } else {
      const double dv = std::clamp(unlimited, -limit, limit);
      mean[k] = vel_[k] + 0.5 * dv;  // a ramp
      vel_[k] += dv;
    }
  }
  if (params_.linear_noise > 0.0 || params_.angular_noise > 0.0) {
    const double s = std::sqrt(h);
    vel_[0] += params_.linear_noise * s * normal_(rng_);
    vel_[1] += params_.linear_noise * s * normal_(rng_);
    vel_[2] += params_.angular_noise * s * normal_(rng_);
    // The disturbance never pushes the base beyond what it can do.
    clampToVelocityLimits(robot_, vel_[0], vel_[1], vel_[2]);
  }
  // Exact SE(2) exponential of the sub-step's mean body twist: exact for straight motion and
  // for a constant twist, second order in h otherwise.
  const double vx = mean[0], vy = mean[1], w = mean[2];
  const double th = w * h;
  double a, b;  // sin(th)/w and (1 - cos(th))/w, by series near th = 0
  if (std::fabs(th) < 1e-6) {
    a = h * (1.0 - th * th / 6.0);
    b = h * (th / 2.0);
  } else {
    a = std::sin(th) / w;
    const double half = std::sin(0.5 * th);
    b = 2.0 * half * half / w;  // 1 - cos(th) without cancellation
  }
  const double dxb = a * vx - b * vy;
  const double dyb = b * vx + a * vy;
  const Eigen::Vector2d step = PlaneRotation(pose_.yaw).toWorld(dxb, dyb);
  pose_.x += step.x();
  pose_.y += step.y();
  pose_.yaw = normalizeAngle(pose_.yaw + th);
}

Odometry SimulatedQuadruped::odometry() const {
  Odometry o;
  o.stamp = time_;
  o.x = pose_.x;
  o.y = pose_.y;
  o.yaw = pose_.yaw;
  o.yaw_rate = vel_[2];
  o.vx_body = vel_[0];
  o.vy_body = vel_[1];
  const Eigen::Vector2d velocityWorld = PlaneRotation(pose_.yaw).toWorld(vel_[0], vel_[1]);
  o.vx_world = velocityWorld.x();
  o.vy_world = velocityWorld.y();
  double rate[3];
  trackingRate(rate);
  // Body-frame acceleration of a rotating frame: dv_b/dt + w x v_b.
  o.ax = rate[0] - vel_[2] * vel_[1];
  o.ay = rate[1] + vel_[2] * vel_[0];
  return o;
}

}  // namespace kinonav
