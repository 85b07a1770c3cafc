#include "kinonav/planning/OmniHeuristic.h"

#include "kinonav/common/Angles.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

OmniHeuristic::OmniHeuristic(double rho, double maxPlanarSpeed, double maxYawRate)
    : rho_(rho), vPlanar_(maxPlanarSpeed), wMax_(maxYawRate) {
  if (!(rho > 0.0) || !(maxPlanarSpeed > 0.0) || !(maxYawRate > 0.0))
    throw std::invalid_argument("OmniHeuristic: rho and the speed limits must be > 0");
}

double OmniHeuristic::planarMinDuration(const double* x, const OmniTarget& g, double minPlanarDuration) const {
  return std::max(minPlanarDuration, std::hypot(g.x - x[0], g.y - x[1]) / vPlanar_);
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
  const double other = d - (d > 0.0 ? 2.0 : -2.0) * M_PI;
  double best = std::min(axes3(x, g, d, tPlanar).cost, axes3(x, g, other, tPlanar).cost);
  // Every farther equivalent turns at least 2 pi + |d|.
  best = std::min(best, axes2(x, g, std::max(tPlanar, (2.0 * M_PI + std::fabs(d)) / wMax_)).cost);
  return best;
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
