#pragma once
// Support of the omni model's tests: fine RK4 integration of the body-frame dynamics under a
// constant body control (with the velocity limits checked at every sub-step), and random start
// states within the limits.

#include "kinonav/planning/OmniMotion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinonav::test {

/// One RK4 step of h on z = (x, y, yaw, vbx, vby, wz): x' = R(yaw) v_b, yaw' = wz, v_b' = u, wz' = alpha.
inline void rk4BodyStep(double* z, const double* u, double h) {
  const auto f = [&](const double* s, double* d) {
    d[0] = std::cos(s[2]) * s[3] - std::sin(s[2]) * s[4];
    d[1] = std::sin(s[2]) * s[3] + std::cos(s[2]) * s[4];
    d[2] = s[5];
    d[3] = u[0];
    d[4] = u[1];
    d[5] = u[2];
  };
  double k1[6], k2[6], k3[6], k4[6], tmp[6];
  f(z, k1);
  for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k1[i];
  f(tmp, k2);
  for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k2[i];
  f(tmp, k3);
  for (int i = 0; i < 6; ++i) tmp[i] = z[i] + h * k3[i];
  f(tmp, k4);
  for (int i = 0; i < 6; ++i) z[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
}

/// RK4 on z = (x, y, yaw, vbx, vby, wz) under a constant body control; checks the velocity limits
/// at every sub-step and accumulates the yaw travelled.
struct Integrated {
  double z[6];
  double yawTravelled = 0.0;
  int reversals = 0;
  int lastSign = 0;
};

inline void integrateChecked(Integrated& s, const double* u, double t, const OmniLimits& l) {
  const int steps = std::max(1, static_cast<int>(std::ceil(t / 0.005)));
  const double h = t / steps;
  const double tol = 1.01;
  for (int k = 0; k < steps; ++k) {
    double* z = s.z;
    const double yaw0 = z[2];
    rk4BodyStep(z, u, h);
    s.yawTravelled += std::fabs(z[2] - yaw0);
    const int sign = z[5] > 0.05 ? 1 : (z[5] < -0.05 ? -1 : 0);
    if (sign != 0 && s.lastSign != 0 && sign != s.lastSign) ++s.reversals;
    if (sign != 0) s.lastSign = sign;
    ASSERT_LE(z[3], tol * l.max_vel_x);
    ASSERT_LE(-z[3], tol * l.max_vel_x_backwards + 1e-9);
    ASSERT_LE(std::fabs(z[4]), tol * l.max_vel_y + 1e-9);
    ASSERT_LE(std::hypot(z[3], z[4]), tol * l.max_vel_trans);
    ASSERT_LE(std::fabs(z[5]), tol * l.max_vel_theta);
  }
}

/// A random moving start at the origin: heading uniform, forward body velocity in
/// [\p minForward, max_vel_x], lateral within max_vel_y, both within max_vel_trans, yaw rate within
/// max_vel_theta; written as the state \p x (world velocity) and its body velocity \p vbx, \p vby.
inline void randomMovingStart(std::mt19937& rng, const OmniLimits& l, double minForward, double* x, double& vbx,
                              double& vby) {
  std::uniform_real_distribution<double> U(0.0, 1.0), Y(-M_PI, M_PI);
  x[0] = x[1] = 0.0;
  x[2] = Y(rng);
  vbx = minForward + U(rng) * (l.max_vel_x - minForward);
  vby = (2.0 * U(rng) - 1.0) * l.max_vel_y;
  const double n = std::hypot(vbx, vby);
  if (n > l.max_vel_trans) vbx *= l.max_vel_trans / n, vby *= l.max_vel_trans / n;
  x[5] = (2.0 * U(rng) - 1.0) * l.max_vel_theta;
  x[3] = std::cos(x[2]) * vbx - std::sin(x[2]) * vby;
  x[4] = std::sin(x[2]) * vbx + std::cos(x[2]) * vby;
}

}  // namespace kinonav::test
