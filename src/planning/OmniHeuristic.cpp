#include "kinonav/planning/OmniHeuristic.h"

#include "kinonav/common/Angles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

OmniHeuristic::OmniHeuristic(double rho, const OmniLimits& limits)
    : rho_(rho), vPlanar_(limits.maxPlanarSpeed()), wMax_(limits.max_vel_theta) {
  if (!(rho > 0.0) || !(vPlanar_ > 0.0) || !(wMax_ > 0.0))
    throw std::invalid_argument("OmniHeuristic: rho and the speed limits must be > 0");
  // h(beta): support of the body velocity box along a direction beta off the heading; on [0, pi/2]
  // A cos + B sin, on [pi/2, pi] C |cos| + B sin, each a sinusoid with its maximum at atan2(B, A)
  // resp. pi - atan2(B, C); capped at max_vel_trans.
  const double A = limits.max_vel_x, B = limits.max_vel_y, C = limits.max_vel_x_backwards;
  const auto h = [&](double beta) {
    const double c = std::cos(beta), s = std::fabs(std::sin(beta));
    const double v = (c >= 0.0 ? A * c : -C * c) + B * s;
    return limits.max_vel_trans > 0.0 ? std::min(v, limits.max_vel_trans) : v;
  };
  const double step = M_PI / kBins;
  integral_[0] = 0.0;
  for (int k = 0; k < kBins; ++k) {
    const double b = k * step;
    double best = std::max(h(b), h(M_PI));
    for (double cand : {std::atan2(B, A), 0.5 * M_PI, M_PI - std::atan2(B, C)})
      if (cand >= b) best = std::max(best, h(cand));
    envelope_[k] = best;
    integral_[k + 1] = integral_[k] + best * step;
  }
}

double OmniHeuristic::envelopeIntegral(double b) const {
  const double step = M_PI / kBins;
  const int k = std::clamp(static_cast<int>(b / step), 0, kBins - 1);
  return integral_[k] + envelope_[k] * (std::min(b, M_PI) - k * step);
}

double OmniHeuristic::envelopeIntegralInverse(double y) const {
  if (y <= 0.0) return 0.0;
  const int k = std::clamp(static_cast<int>(std::upper_bound(integral_.begin(), integral_.end(), y) - integral_.begin()) - 1,
                           0, kBins - 1);
  return k * (M_PI / kBins) + (y - integral_[k]) / envelope_[k];
}

double OmniHeuristic::turnDuration(double distance, double offset) const {
  const double G = envelopeIntegral(offset);
  const double vmax = envelope_[0];
  if (distance * wMax_ >= G) return offset / wMax_ + (distance - G / wMax_) / vmax;
  // The distance is covered before the turn ends: from offset down to beta' with G(offset) - G(beta') = w d.
  return (offset - envelopeIntegralInverse(G - wMax_ * distance)) / wMax_;
}

double OmniHeuristic::headingMinDuration(double distance, double startOffset, double goalOffset) const {
  if (!(distance > 0.0)) return 0.0;
  const double G0 = envelopeIntegral(startOffset), Gg = envelopeIntegral(goalOffset);
  if (distance * wMax_ > G0 + Gg)  // the two turns cannot overlap
    return (startOffset + goalOffset) / wMax_ + (distance - (G0 + Gg) / wMax_) / envelope_[0];
  return std::max(turnDuration(distance, startOffset), turnDuration(distance, goalOffset));
}

double OmniHeuristic::planarMinDuration(const double* x, const OmniTarget& g, double minPlanarDuration) const {
  const double dx = g.x - x[0], dy = g.y - x[1];
  const double d = std::sqrt(dx * dx + dy * dy);
  double t = std::max(minPlanarDuration, d / vPlanar_);
  if (d > 1e-9) {
    const double direction = std::atan2(dy, dx);
    const double b0 = std::fabs(angleDifference(x[2], direction));
    const double bg = g.yaw_free ? 0.0 : std::fabs(angleDifference(g.yaw, direction));
    t = std::max(t, headingMinDuration(d, b0, bg));
  }
  return t;
}

ObvpResult OmniHeuristic::axes3(const double* x, const OmniTarget& g, double turn, double minDuration) const {
  const double p0[3] = {x[0], x[1], 0.0}, v0[3] = {x[3], x[4], x[5]};
  const double p1[3] = {g.x, g.y, turn}, v1[3] = {g.vx, g.vy, g.wz};
  const double T = std::max(minDuration, std::fabs(turn) / wMax_);
  return g.velocity_free ? obvpFreeVelocity(p0, v0, p1, 3, rho_, T) : obvp(p0, v0, p1, v1, 3, rho_, T);
}

ObvpResult OmniHeuristic::axes2(const double* x, const OmniTarget& g, double minDuration) const {
  const double p1[2] = {g.x, g.y}, v1[2] = {g.vx, g.vy};
  return g.velocity_free ? obvpFreeVelocity(x, x + 3, p1, 2, rho_, minDuration)
                         : obvp(x, x + 3, p1, v1, 2, rho_, minDuration);
}

double OmniHeuristic::lowerBound(const double* x, const OmniTarget& g, double minPlanarDuration) const {
  const double tPlanar = planarMinDuration(x, g, minPlanarDuration);
  if (g.yaw_free) return axes2(x, g, tPlanar).cost;
  const double d = angleDifference(g.yaw, x[2]);
  // Every equivalent but the two nearest turns at least 2 pi + |d|: bounded by the 2-axis OBVP.
  const double tFar = std::max(tPlanar, (2.0 * M_PI + std::fabs(d)) / wMax_);
  const double far = axes2(x, g, tFar).cost;
  // When the turn does not raise T_min the 2-axis bound is the least of all: at every T the 3-axis
  // cost is the 2-axis cost plus the yaw's, over a subset of the durations.
  if (tFar == tPlanar) return far;
  const double other = d - (d > 0.0 ? 2.0 : -2.0) * M_PI;
  return std::min({far, axes3(x, g, d, tPlanar).cost, axes3(x, g, other, tPlanar).cost});
}

ObvpResult OmniHeuristic::nearestObvp(const double* x, const OmniTarget& g, double minPlanarDuration,
                                      double& goalYawUnwrapped) const {
  const double tPlanar = planarMinDuration(x, g, minPlanarDuration);
  const double d = g.yaw_free ? 0.0 : angleDifference(g.yaw, x[2]);
  goalYawUnwrapped = x[2] + d;
  if (g.yaw_free) return axes2(x, g, tPlanar);
  return axes3(x, g, d, tPlanar);
}

}  // namespace kinonav
