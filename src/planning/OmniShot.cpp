#include "kinonav/planning/OmniShot.h"

#include "kinonav/common/Angles.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

void OmniShot::controlAt(const double* x, double yaw, const OmniTarget& goal, double goalYaw, double T, double t,
                         double* u, double* bodyVelocity) const {
  // Per axis (x, y, yaw): the cubic p0 + v0 s + a0 s^2/2 + j s^3/6 of eq. 9 (fixed or free end velocity).
  const double p0[3] = {x[0], x[1], yaw}, v0[3] = {x[3], x[4], x[5]};
  const double p1[3] = {goal.x, goal.y, goalYaw}, v1[3] = {goal.vx, goal.vy, goal.wz};
  double a[3], v[3], p[3];
  for (int i = 0; i < 3; ++i) {
    double a0 = 0.0, jerk = 0.0;
    if (i == 2 && goal.yaw_free) {
      a0 = -v0[2] / T;  // any heading: bring the yaw rate to 0 evenly
    } else {
      const double d = p1[i] - p0[i] - v0[i] * T;
      if (goal.velocity_free) {
        a0 = 3.0 * d / (T * T);
        jerk = -3.0 * d / (T * T * T);
      } else {
        const double dv = v1[i] - v0[i];
        jerk = (-12.0 * d + 6.0 * T * dv) / (T * T * T);   // alpha (eq. 9)
        a0 = (6.0 * T * d - 2.0 * T * T * dv) / (T * T * T);  // beta (eq. 9)
      }
    }
    a[i] = a0 + jerk * t;
    v[i] = v0[i] + a0 * t + 0.5 * jerk * t * t;
    p[i] = p0[i] + v0[i] * t + 0.5 * a0 * t * t + jerk * t * t * t / 6.0;
  }
  // World to body: u = R^T a_w - wz S v_b, S v_b = (-v_by, v_bx).
  const double c = std::cos(p[2]), s = std::sin(p[2]);
  const double vbx = c * v[0] + s * v[1], vby = -s * v[0] + c * v[1];
  const double abx = c * a[0] + s * a[1], aby = -s * a[0] + c * a[1];
  u[0] = abx + v[2] * vby;
  u[1] = aby - v[2] * vbx;
  u[2] = a[2];
  if (bodyVelocity != nullptr) {
    bodyVelocity[0] = vbx;
    bodyVelocity[1] = vby;
    bodyVelocity[2] = v[2];
  }
}

bool OmniShot::plausible(const double* x, const OmniTarget& goal, double goalYawUnwrapped, double T,
                         double slack) const {
  const OmniLimits& l = motion_->limits();
  for (double f : {0.0, 0.25, 0.5, 0.75, 1.0}) {
    double u[3], vb[3];
    controlAt(x, x[2], goal, goalYawUnwrapped, T, f * T, u, vb);
    if (std::fabs(u[0]) > slack * l.acc_lim_x || std::fabs(u[1]) > slack * l.acc_lim_y ||
        std::fabs(u[2]) > slack * l.acc_lim_theta)
      return false;
    if (f > 0.0 && (vb[0] > slack * l.max_vel_x || -vb[0] > slack * l.max_vel_x_backwards + 1e-9 ||
                    std::fabs(vb[1]) > slack * l.max_vel_y + 1e-9 || std::fabs(vb[2]) > slack * l.max_vel_theta))
      return false;
  }
  return true;
}

bool OmniShot::run(const double* x, const OmniTarget& goal, double goalYawUnwrapped, double T, double piece,
                   const Step& step) const {
  const int pieces = std::max(1, static_cast<int>(std::lround(T / piece)));
  double cur[6], next[6];
  std::copy(x, x + 6, cur);
  double yaw = x[2];  // unwrapped along the shot
  for (int k = 0; k < pieces; ++k) {
    const double left = (pieces - k) * piece;
    double u[3];
    controlAt(cur, yaw, goal, goalYawUnwrapped, left, 0.5 * piece, u, nullptr);
    motion_->clampControl(u);
    if (!step(u, piece, next)) return false;
    yaw += angleDifference(next[2], cur[2]);
    std::copy(next, next + 6, cur);
  }
  return true;
}

}  // namespace kinonav
