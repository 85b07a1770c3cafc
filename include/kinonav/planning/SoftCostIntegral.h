#pragma once
/// \file
/// The soft collision cost integral of eq. 17-18, integral F(p(t)) |v(t)| dt, sampled: one place for
/// the sampling rule that the objective (primitives, OBVP cubics), Kinodynamic A* (a user's
/// propagator) and the trajectory metrics (timed samples) share.

#include "kinonav/map/Costmap.h"

#include <cmath>
#include <limits>

namespace kinonav {

/// Samples for a motion of \p duration at speeds up to \p maxSpeed on \p costmap: I_c =
/// ceil(v_max tau / R) + 1, both ends included, at least 2 (eq. 17).
int softCostSampleCount(const Costmap& costmap, double maxSpeed, double duration);

/// Trapezoid sum of F(p_i) |v_i| over \p count equally spaced samples (eq. 18): weights 1/2 at
/// both ends and 1 between, so that consecutive motions do not count their shared point twice.
/// Times the samples' spacing it is the integral (callers multiply, so that rho_c * sum * dt
/// keeps one rounding order). \p at(i, px, py, speed) gives sample i's position and speed.
/// \p firstSoftCost, when not NaN, is F at sample 0 as the caller already knows it (motions from
/// one state share it): the same sum without looking it up again.
template <typename SampleAt>
double softCostSampleSum(const Costmap& costmap, int count, SampleAt at,
                         double firstSoftCost = std::numeric_limits<double>::quiet_NaN()) {
  double sum = 0.0;
  for (int i = 0; i < count; ++i) {
    double px = 0.0, py = 0.0, speed = 0.0;
    at(i, px, py, speed);
    const double w = (i == 0 || i == count - 1) ? 0.5 : 1.0;
    const double F = i == 0 && !std::isnan(firstSoftCost) ? firstSoftCost : costmap.softCost(px, py);
    sum += w * F * speed;  // eq. 18: F(p_i) |v_i|
  }
  return sum;
}

/// The same integral over samples at arbitrary times (a timed trajectory): the trapezoid rule
/// sum_k (r_{k-1} + r_k) / 2 (t_k - t_{k-1}) of the rates r_k = F(p_k) |v_k|. \p at(i, t, px, py,
/// speed) gives sample i.
template <typename TimedSampleAt>
double softCostTrapezoid(const Costmap& costmap, int count, TimedSampleAt at) {
  if (count < 2) return 0.0;
  double t0 = 0.0, px = 0.0, py = 0.0, speed = 0.0, integral = 0.0;
  at(0, t0, px, py, speed);
  double previousRate = costmap.softCost(px, py) * speed;
  for (int k = 1; k < count; ++k) {
    double t = 0.0;
    at(k, t, px, py, speed);
    const double rate = costmap.softCost(px, py) * speed;
    integral += 0.5 * (previousRate + rate) * (t - t0);
    previousRate = rate;
    t0 = t;
  }
  return integral;
}

}  // namespace kinonav
