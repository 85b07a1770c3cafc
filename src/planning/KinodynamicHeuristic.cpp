#include "kinonav/planning/KinodynamicHeuristic.h"

#include "kinonav/planning/Obvp.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

void KinodynamicHeuristic::reset(HeuristicLimits limits) {
  limits_ = std::move(limits);
  geodesic_ = softGeodesic_ = softAloneGeodesic_ = nullptr;
  active_ = nullptr;
  geodesicSpeed_ = 0.0;
}

KinodynamicHeuristic::GridSet& KinodynamicHeuristic::gridSet(const GeodesicProblem& p) {
  // A costmap is never changed in place (a new one has a new id()), so its coarse cells' look-ups
  // and its grids' per-cell rates stay valid while the object and id are the same.
  const std::uint64_t id = p.costmap->id();
  for (const auto& set : kept_)
    if (set->costmap == p.costmap && set->costmapId == id && set->threshold == p.costThreshold &&
        set->cellSize == p.cellSize) {
      set->lastUse = ++uses_;
      return *set;
    }
  if (kept_.size() >= kKeptCellSizes)
    kept_.erase(std::min_element(kept_.begin(), kept_.end(),
                                 [](const auto& a, const auto& b) { return a->lastUse < b->lastUse; }));
  auto set = std::make_unique<GridSet>();
  set->costmap = p.costmap;
  set->costmapId = id;
  set->threshold = p.costThreshold;
  set->cellSize = p.cellSize;
  set->cells = std::make_shared<CoarseCells>(*p.costmap, p.costThreshold, p.cellSize);
  set->lastUse = ++uses_;
  kept_.push_back(std::move(set));
  return *kept_.back();
}

GeodesicDistance* KinodynamicHeuristic::restart(GridSet& set, Role role, const GeodesicCostRate& rate) {
  std::unique_ptr<GeodesicDistance>& grid = set.grids[role];
  if (!grid || !(grid->rate() == rate)) {
    grid = std::make_unique<GeodesicDistance>(set.cells, rate);  // the set's cells: look-ups shared
    ++gridsAllocated_;
  }
  // setGoal forgets the last search (in time proportional to what it touched): the values are a new grid's.
  const GeodesicProblem& p = problem_;
  return grid->setGoal(p.goalX, p.goalY, p.startX, p.startY) ? grid.get() : nullptr;
}

bool KinodynamicHeuristic::buildGeodesic(const GeodesicProblem& p) {
  geodesic_ = softGeodesic_ = softAloneGeodesic_ = nullptr;
  active_ = nullptr;
  if (p.costmap == nullptr || !(p.speed > 0.0)) return false;
  problem_ = p;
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
  GridSet& set = gridSet(p);
  geodesic_ = restart(set, kTime, timeRate);
  if (geodesic_ == nullptr) return false;
  active_ = &set;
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
    softGeodesic_ = restart(set, kTimeAndSoft, softRate);  // the same cells; its goal cell is free
  }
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
  softAloneGeodesic_ = restart(*active_, kSoftAlone, GeodesicCostRate{0.0, problem_.rhoC});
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
