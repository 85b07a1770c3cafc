#include "kinonav/planning/GoalAdapter.h"

#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/OmniGoal.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

namespace ob = ompl::base;

namespace kinonav {

namespace {
/// Draws per wanted target from a region whose samples may be invalid.
constexpr unsigned int kDrawsPerTarget = 8;
/// Newton steps of project().
constexpr int kProjectSteps = 12;
/// Finite-difference step of project()'s gradient [position units].
constexpr double kGradientStep = 1e-4;
}  // namespace

GoalAdapter::~GoalAdapter() {
  if (scratch_ != nullptr) si_->freeState(scratch_);
}

void GoalAdapter::reset(const ob::SpaceInformationPtr& si, const ob::Goal* goal, unsigned int n, double tolerance) {
  if (scratch_ != nullptr && si != si_) {
    si_->freeState(scratch_);
    scratch_ = nullptr;
  }
  si_ = si;
  if (scratch_ == nullptr) scratch_ = si_->allocState();
  goal_ = goal;
  n_ = n;
  region_ = dynamic_cast<const ob::GoalRegion*>(goal);
  explicit_ = goal->hasType(ob::GOAL_STATE) || goal->hasType(ob::GOAL_STATES) ||
              dynamic_cast<const DoubleIntegratorGoal*>(goal) != nullptr || dynamic_cast<const OmniGoal*>(goal) != nullptr;
  threshold_ = tolerance > 0.0 ? tolerance : (region_ != nullptr ? region_->getThreshold() : 0.0);
}

void GoalAdapter::write(const double* x) const {
  std::copy(x, x + 2 * n_, scratch_->as<ob::RealVectorStateSpace::StateType>()->values);
}

std::vector<GoalTarget> GoalAdapter::sampleTargets(ob::State* scratch, unsigned int maxTargets,
                                                   const std::function<bool(const double*)>& valid,
                                                   const std::vector<double>& velLow,
                                                   const std::vector<double>& velHigh) const {
  std::vector<GoalTarget> targets;
  const auto* sampleable = dynamic_cast<const ob::GoalSampleableRegion*>(goal_);
  if (sampleable == nullptr) return targets;
  double* values = scratch->as<ob::RealVectorStateSpace::StateType>()->values;
  if (explicit_) {
    // The goal's own states; the search drops invalid ones and reports an invalid goal if none is left.
    const auto* diGoal = dynamic_cast<const DoubleIntegratorGoal*>(sampleable);
    const unsigned int count = std::min(sampleable->maxSampleCount(), maxTargets);
    for (unsigned int k = 0; k < count; ++k) {
      sampleable->sampleGoal(scratch);
      GoalTarget t;
      t.state.assign(values, values + 2 * n_);
      t.freeVelocity = diGoal != nullptr && diGoal->velocityFree();
      targets.push_back(std::move(t));
    }
    return targets;
  }
  if (!sampleable->canSample()) return targets;
  const unsigned int wanted = std::min(sampleable->maxSampleCount(), maxTargets);
  for (unsigned int draw = 0; draw < wanted * kDrawsPerTarget && targets.size() < wanted; ++draw) {
    sampleable->sampleGoal(scratch);
    GoalTarget t;
    t.state.assign(values, values + 2 * n_);
    if (!valid(t.state.data())) continue;
    // Free end velocity when the region accepts the sample at rest and at both velocity corners.
    std::vector<double> probe = t.state;
    bool free = true;
    for (int corner = 0; corner < 3 && free; ++corner)
      for (unsigned int i = 0; i < n_; ++i) {
        probe[n_ + i] = corner == 0 ? 0.0 : (corner == 1 ? velLow[i] : velHigh[i]);
        if (i + 1 == n_) free = distance(probe.data()) <= threshold_;
      }
    t.freeVelocity = free;
    targets.push_back(std::move(t));
  }
  return targets;
}

double GoalAdapter::distance(const double* x) const {
  write(x);
  return region_->distanceGoal(scratch_);
}

double GoalAdapter::regionLowerBoundTime(const double* x, double speed) const {
  return std::max(0.0, distance(x) - threshold_) / speed;
}

bool GoalAdapter::project(const double* x, double* target) const {
  std::copy(x, x + n_, target);
  std::fill(target + n_, target + 2 * n_, 0.0);
  // Aim halfway into the region, so that a shot that ends within a hair of the target is inside.
  const double aim = 0.5 * threshold_;
  double grad[32];
  for (int step = 0; step < kProjectSteps; ++step) {
    const double d = distance(target);
    if (d <= aim) return true;
    double g2 = 0.0;
    for (unsigned int i = 0; i < n_; ++i) {
      const double keep = target[i];
      target[i] = keep + kGradientStep;
      const double up = distance(target);
      target[i] = keep - kGradientStep;
      const double down = distance(target);
      target[i] = keep;
      grad[i] = (up - down) / (2.0 * kGradientStep);
      g2 += grad[i] * grad[i];
    }
    if (!(g2 > 1e-12)) return false;  // flat: distanceGoal does not depend on the position here
    const double scale = (d - aim) / g2;  // Newton step for d(target) = aim
    for (unsigned int i = 0; i < n_; ++i) target[i] -= scale * grad[i];
  }
  return distance(target) <= threshold_;
}

}  // namespace kinonav
