#pragma once
// Fine RK4 integration of the omni model's body-frame dynamics under a constant body control, for
// the shot tests: checks the velocity limits at every sub-step and counts yaw travelled and yaw-rate
// reversals.

#include "kinonav/planning/OmniMotion.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace kinonav::test {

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
  auto f = [&](const double* z, double* d) {
    d[0] = std::cos(z[2]) * z[3] - std::sin(z[2]) * z[4];
    d[1] = std::sin(z[2]) * z[3] + std::cos(z[2]) * z[4];
    d[2] = z[5];
    d[3] = u[0];
    d[4] = u[1];
    d[5] = u[2];
  };
  const double tol = 1.01;
  for (int k = 0; k < steps; ++k) {
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    double* z = s.z;
    const double yaw0 = z[2];
    f(z, k1);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k1[i];
    f(tmp, k2);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + 0.5 * h * k2[i];
    f(tmp, k3);
    for (int i = 0; i < 6; ++i) tmp[i] = z[i] + h * k3[i];
    f(tmp, k4);
    for (int i = 0; i < 6; ++i) z[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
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

}  // namespace kinonav::test
