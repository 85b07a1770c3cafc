#include "kinonav/planning/AnalyticExpansion.h"

#include "kinonav/planning/DoubleIntegratorShot.h"
#include "kinonav/planning/OmniArcShot.h"
#include "kinonav/planning/OmniLineShot.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniShot.h"

#include <algorithm>
#include <cmath>

namespace kinonav {

namespace {
constexpr double kEps = 1e-9;
constexpr unsigned int kMaxDim = 16;
/// The omni shot is tried for these multiples of the OBVP's duration (the first that works).
constexpr double kShotStretch[] = {1.0, 1.4, 2.0};
/// Slack of the shot's cheap pre-check against the limits (its pieces are clamped and checked exactly).
constexpr double kShotSlack = 1.05;

double planarSpeed(const double* x) { return std::sqrt(x[3] * x[3] + x[4] * x[4]); }
}  // namespace

void AnalyticExpansion::reset(ShotChecker checker, ShotLimits limits, const GoalAdapter& goal,
                              std::vector<GoalTarget> targets) {
  checker_ = std::move(checker);
  limits_ = std::move(limits);
  goal_ = &goal;
  targets_ = std::move(targets);
  omni_ = nullptr;
  omniHeuristic_ = nullptr;
  omniTargets_.clear();
}

void AnalyticExpansion::resetOmni(ShotChecker checker, ShotLimits limits, const OmniMotion& motion,
                                  const OmniHeuristic& heuristic, std::vector<OmniTarget> targets) {
  checker_ = std::move(checker);
  limits_ = std::move(limits);
  goal_ = nullptr;
  targets_.clear();
  omni_ = &motion;
  omniHeuristic_ = &heuristic;
  omniTargets_ = std::move(targets);
}

ShotResult AnalyticExpansion::shoot(const double* from, double costBudget) const {
  ShotResult result;
  if (omni_ != nullptr)
    shootOmni(from, costBudget, result);
  else
    shootIsotropic(from, result);
  return result;
}

double AnalyticExpansion::lineShotStep() const {
  return limits_.stepSize > 0.0 ? limits_.stepSize : 0.25 * limits_.tau;
}

void AnalyticExpansion::shootIsotropic(const double* from, ShotResult& result) const {
  const unsigned int n = limits_.n;
  for (const GoalTarget& t : targets_) {
    const double* g = t.state.data();
    double d2 = 0.0;
    for (unsigned int i = 0; i < n; ++i) d2 += (g[i] - from[i]) * (g[i] - from[i]);
    if (std::sqrt(d2) > limits_.shotDistance) continue;
    shootAt(from, t, result);
  }
  // A region without goal states: aim at its nearest state at rest (GoalAdapter::project).
  if (targets_.empty() && goal_->isRegion() && goal_->distance(from) <= limits_.shotDistance) {
    GoalTarget t;
    t.state.assign(2 * n, 0.0);
    if (goal_->project(from, t.state.data()) && checker_.validState(t.state.data())) shootAt(from, t, result);
  }
}

void AnalyticExpansion::shootAt(const double* from, const GoalTarget& t, ShotResult& result) const {
  const unsigned int n = limits_.n;
  ++result.tried;
  const DoubleIntegratorShotProblem problem{n, limits_.rho, limits_.tau, limits_.stepSize, limits_.uLow.data(),
                                            limits_.uHigh.data()};
  ShotSegment segment;
  double cur[2 * kMaxDim], piece = 0.0;
  std::copy(from, from + 2 * n, cur);
  const bool ok = runDoubleIntegratorShot(problem, from, t.state.data(), t.freeVelocity, piece,
                                          [&](const double* u, double duration, double* next) {
                                            double cost = 0.0;
                                            if (!checker_.motion(cur, u, duration, next, cost)) return false;
                                            segment.pieces.insert(segment.pieces.end(), next, next + 2 * n);
                                            segment.pieces.insert(segment.pieces.end(), u, u + n);
                                            segment.pieces.push_back(cost);
                                            std::copy(next, next + 2 * n, cur);
                                            return true;
                                          });
  if (!ok) return;
  bool satisfied = false;
  segment.goalDistance = checker_.goalDistance(cur, satisfied);
  if (!satisfied) return;  // e.g. a user's propagator that is not an exact double integrator
  segment.durations.assign(segment.pieces.size() / (3 * n + 1), piece);
  result.segments.push_back(std::move(segment));
}

bool AnalyticExpansion::checkPieces(const double* from, const std::vector<OmniPiece>& plan, std::vector<double>& ends,
                                    std::vector<double>& costs) const {
  ends.clear();
  costs.clear();
  if (plan.empty()) return false;
  ends.reserve(6 * plan.size());  // one allocation each
  costs.reserve(plan.size());
  double cur[6], next[6];
  std::copy(from, from + 6, cur);
  for (const OmniPiece& p : plan) {
    double cost = 0.0;
    if (!checker_.motion(cur, p.u, p.duration, next, cost)) return false;
    ends.insert(ends.end(), next, next + 6);
    costs.push_back(cost);
    std::copy(next, next + 6, cur);
  }
  return true;
}

bool AnalyticExpansion::addPlan(const double* from, const std::vector<OmniPiece>& plan, ShotResult& result) const {
  ++result.tried;
  std::vector<double> ends, costs;
  if (!checkPieces(from, plan, ends, costs)) return false;
  const double* cur = &ends[ends.size() - 6];
  ShotSegment segment;  // per piece: end state (6), control (3), cost; its duration
  segment.pieces.reserve(10 * plan.size());
  segment.durations.reserve(plan.size());
  for (std::size_t k = 0; k < plan.size(); ++k) {
    segment.pieces.insert(segment.pieces.end(), &ends[6 * k], &ends[6 * k] + 6);
    segment.pieces.insert(segment.pieces.end(), plan[k].u, plan[k].u + 3);
    segment.pieces.push_back(costs[k]);
    segment.durations.push_back(plan[k].duration);
  }
  bool satisfied = false;
  segment.goalDistance = checker_.goalDistance(cur, satisfied);
  if (!satisfied) return false;
  result.segments.push_back(std::move(segment));
  return true;
}

double AnalyticExpansion::planEffortTime(const double* from, const std::vector<OmniPiece>& plan, double stopAbove) const {
  double cur[6], next[6], sum = 0.0;
  std::copy(from, from + 6, cur);
  for (const OmniPiece& p : plan) {
    const OmniFrame f = OmniFrame::of(cur);
    sum += OmniMotion::effort(cur, f, p.u, p.duration) + limits_.rho * p.duration;  // eq. 8
    if (sum > stopAbove) break;
    OmniMotion::integrate(cur, f, p.u, p.duration, next);
    std::copy(next, next + 6, cur);
  }
  return sum;
}

bool AnalyticExpansion::overBudget(const double* from, const std::vector<OmniPiece>& plan, double costBudget,
                                   ShotResult& result) const {
  if (costBudget == std::numeric_limits<double>::infinity()) return false;
  // The checker's cost adds rho_c times the soft cost (>= 0) to the same sum; the margin covers
  // its own rounding.
  const double slack = 1e-9 * (1.0 + std::fabs(costBudget));
  if (!(planEffortTime(from, plan, costBudget + slack) > costBudget + slack)) return false;
  ++result.tried;
  ++result.overBudget;
  return true;
}

bool AnalyticExpansion::lineShot(const double* from, const OmniTarget& t, double costBudget, ShotResult& result) const {
  const OmniLineShot shot(*omni_, lineShotStep());
  std::vector<OmniPiece> plan;
  const bool moving = planarSpeed(from) > kEps;
  for (const bool keepSpeed : {true, false}) {
    if (!keepSpeed && !moving) break;  // at rest both are the same
    if (!shot.plan(from, t, keepSpeed, plan)) continue;
    if (overBudget(from, plan, costBudget, result)) return false;
    if (addPlan(from, plan, result)) return true;
  }
  return false;
}

bool AnalyticExpansion::arcShot(const double* from, const OmniTarget& t, double costBudget, ShotResult& result) const {
  const OmniArcShot shot(*omni_, lineShotStep());
  std::vector<OmniPiece> plan;
  for (double f : OmniArcShot::kSpeedFractions) {
    if (!shot.plan(from, t, f * shot.walkingSpeed(), plan)) continue;
    if (overBudget(from, plan, costBudget, result)) return false;
    if (addPlan(from, plan, result)) return true;
  }
  return false;
}

void AnalyticExpansion::shootOmni(const double* from, double costBudget, ShotResult& result) const {
  const OmniShot shot(*omni_);
  const double piece = limits_.omniPiece;
  for (const OmniTarget& t : omniTargets_) {
    const double distance = std::hypot(t.x - from[0], t.y - from[1]);
    if (distance <= limits_.lineShotDistance && checker_.lineOfSight(from, t.x, t.y)) {
      result.goalInSight = true;
      if (limits_.arcShots) arcShot(from, t, costBudget, result);
      lineShot(from, t, costBudget, result);
    }
    if (distance > limits_.shotDistance) continue;
    ++result.tried;
    double goalYaw = 0.0;
    const ObvpResult r = omniHeuristic_->nearestObvp(from, t, 0.0, goalYaw);
    if (!(r.T > kEps)) continue;  // already there: the goal test of the node decides
    // The shot's pieces, checked like primitives and recorded as nodes' values.
    std::vector<double> pieces;  // per piece: end state (6), control (3), cost
    double cur[6];
    const OmniShot::Step step = [&](const double* u, double duration, double* next) {
      double cost = 0.0;
      if (!checker_.motion(cur, u, duration, next, cost)) return false;
      pieces.insert(pieces.end(), next, next + 6);
      pieces.insert(pieces.end(), u, u + 3);
      pieces.push_back(cost);
      std::copy(next, next + 6, cur);
      return true;
    };
    // A shot that reached the goal: its pieces as a segment.
    const auto reached = [&] {
      bool satisfied = false;
      const double dist = checker_.goalDistance(cur, satisfied);
      if (!satisfied) return false;
      ShotSegment segment;
      segment.pieces = pieces;
      segment.durations.assign(pieces.size() / 10, piece);
      segment.goalDistance = dist;
      result.segments.push_back(std::move(segment));
      return true;
    };
    bool done = false;
    for (double stretch : kShotStretch) {
      const double T = piece * std::max(1.0, std::round(stretch * r.T / piece));
      if (!shot.plausible(from, t, goalYaw, T, kShotSlack)) continue;
      pieces.clear();
      std::copy(from, from + 6, cur);
      const bool ok = shot.run(from, t, goalYaw, T, piece, step);
      if (!ok) continue;
      if (!reached()) continue;
      done = true;
      break;
    }
    if (done || t.yaw_free) continue;
    // Two stages: to the goal position at rest with any heading, then turn on the spot (the centre
    // stays on the valid goal). Slower than one cubic, but it reaches goals whose heading the
    // approach cannot bring along (next to walls, against the direction of travel).
    OmniTarget anyYaw = t;
    anyYaw.yaw_free = true;
    double unused = 0.0;
    const ObvpResult ra = omniHeuristic_->nearestObvp(from, anyYaw, 0.0, unused);
    for (double stretch : kShotStretch) {
      const double Ta = piece * std::max(1.0, std::round(stretch * ra.T / piece));
      if (!(ra.T > kEps) || !shot.plausible(from, anyYaw, from[2], Ta, kShotSlack)) continue;
      pieces.clear();
      std::copy(from, from + 6, cur);
      if (!shot.run(from, anyYaw, from[2], Ta, piece, step)) continue;
      double yawGoalB = 0.0;
      const ObvpResult rb = omniHeuristic_->nearestObvp(cur, t, 0.0, yawGoalB);
      double mid[6];
      std::copy(cur, cur + 6, mid);
      bool ok = false;
      for (double stretchB : kShotStretch) {
        const double Tb = piece * std::max(1.0, std::round(stretchB * rb.T / piece));
        const std::size_t keep = pieces.size();
        std::copy(mid, mid + 6, cur);
        if (shot.plausible(mid, t, yawGoalB, Tb, kShotSlack) && shot.run(mid, t, yawGoalB, Tb, piece, step)) {
          ok = true;
          break;
        }
        pieces.resize(keep);
      }
      if (!ok) continue;
      if (!reached()) continue;
      break;
    }
  }
}

}  // namespace kinonav
