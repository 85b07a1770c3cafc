#include "kinonav/planning/KinodynamicHeuristic.h"

#include "kinonav/planning/Obvp.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

void KinodynamicHeuristic::reset(HeuristicLimits limits) {
  limits_ = std::move(limits);
  geodesic_.reset();
  softGeodesic_.reset();
  softAloneGeodesic_.reset();
  geodesicSpeed_ = 0.0;
}

bool KinodynamicHeuristic::buildGeodesic(const GeodesicProblem& p) {
  geodesic_.reset();
  softGeodesic_.reset();
  softAloneGeodesic_.reset();
  if (p.costmap == nullptr || !(p.speed > 0.0)) return false;
  geodesicSpeed_ = p.speed;
  slackTime_ = p.slackTime;
  slackCost_ = limits_.rho * p.slackTime;
  // Time per metre in speed-bound metres (1 in every direction without a velocity set's gauge).
  GeodesicCostRate timeRate;
  if (p.axisTime > 0.0) {
    timeRate.per_metre = p.axisTime * p.speed;
    timeRate.diagonal_per_metre = p.diagonalTime * p.speed;
    timeRate.grid_ratio = p.gridRatio;
  }
  geodesic_ = std::make_unique<GeodesicDistance>(*p.costmap, p.costThreshold, p.cellSize, timeRate);
  if (!geodesic_->setGoal(p.goalX, p.goalY, p.startX, p.startY)) {
    geodesic_.reset();
    return false;
  }
  if (p.rhoC >= 0.0) {
    GeodesicCostRate softRate{limits_.rho / geodesicSpeed_, p.rhoC};
    if (p.axisTime > 0.0) {
      // Time at the gauge's rates (exact on the grid: ratio gridRatio), the soft part at ratio 1.0824
      // through its rate (a grid path is at most that much longer than a straight one).
      softRate.per_metre = limits_.rho * p.axisTime;
      softRate.diagonal_per_metre = limits_.rho * p.diagonalTime;
      softRate.soft_per_metre = p.rhoC * p.gridRatio / kGridRatio8;
      softRate.grid_ratio = p.gridRatio;
    }
    softGeodesic_ = std::make_unique<GeodesicDistance>(geodesic_->cells(), softRate);  // the same cells
    softGeodesic_->setGoal(p.goalX, p.goalY, p.startX, p.startY);
  }
  problem_ = p;
  return true;
}

double KinodynamicHeuristic::minimumTime(double x, double y) {
  if (!geodesic_) return 0.0;
  const double d = geodesic_->lowerBound(x, y);
  if (d == GeodesicDistance::kUnreachable) return kUnreachable;
  return std::max(0.0, d / geodesicSpeed_ - slackTime_);
}

double KinodynamicHeuristic::timeAndSoftCost(double x, double y) {
  if (!softGeodesic_) return 0.0;
  const double bound = softGeodesic_->lowerBound(x, y);
  return bound == GeodesicDistance::kUnreachable ? kUnreachable : std::max(0.0, bound - slackCost_);
}

bool KinodynamicHeuristic::buildSoftAlone() {
  if (!softGeodesic_ || softAloneGeodesic_ || !(problem_.rhoC > 0.0)) return false;
  // rho_c F per metre, at ratio 1.0824 like the soft part of the time-plus-soft grid.
  softAloneGeodesic_ = std::make_unique<GeodesicDistance>(geodesic_->cells(), GeodesicCostRate{0.0, problem_.rhoC});
  softAloneGeodesic_->setGoal(problem_.goalX, problem_.goalY, problem_.startX, problem_.startY);
  return true;
}

double KinodynamicHeuristic::softCost(double x, double y) {
  if (!softAloneGeodesic_) return 0.0;
  return softAloneGeodesic_->lowerBound(x, y);  // no time in it: the time slack does not apply
}

double KinodynamicHeuristic::minimumDuration(const double* x, const double* g, double minimumTime) const {
  const unsigned int n = limits_.n;
  double tMin = minimumTime, dp2 = 0.0;
  for (unsigned int i = 0; i < n; ++i) {
    const double d = g[i] - x[i];
    dp2 += d * d;
    if (limits_.speedCap[i] > 0.0) tMin = std::max(tMin, std::fabs(d) / limits_.speedCap[i]);
  }
  if (limits_.maxSpeed > 0.0) tMin = std::max(tMin, std::sqrt(dp2) / limits_.maxSpeed);
  return tMin;
}

double KinodynamicHeuristic::obvpBound(const double* x, const std::vector<GoalTarget>& targets,
                                       double minimumTime) const {
  const unsigned int n = limits_.n;
  double best = kUnreachable;
  for (const GoalTarget& t : targets) {
    const double* g = t.state.data();
    const double tMin = minimumDuration(x, g, minimumTime);
    const ObvpResult r = t.freeVelocity ? obvpFreeVelocity(x, x + n, g, n, limits_.rho, tMin)
                                        : obvp(x, x + n, g, g + n, n, limits_.rho, tMin);
    best = std::min(best, r.cost);
  }
  return best;
}

double KinodynamicHeuristic::regionBound(const GoalAdapter& goal, const double* x) const {
  if (!goal.isRegion() || !(limits_.speedCapNorm > 0.0)) return 0.0;
  return limits_.rho * goal.regionLowerBoundTime(x, limits_.speedCapNorm);  // rho T <= the cost (eq. 5)
}

}  // namespace kinonav
