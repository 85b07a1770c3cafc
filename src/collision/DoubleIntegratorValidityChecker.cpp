#include "kinonav/collision/DoubleIntegratorValidityChecker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav {

namespace {
const double* values(const ompl::base::State* state) {
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}
}  // namespace

DoubleIntegratorValidityChecker::DoubleIntegratorValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                                 std::shared_ptr<const Costmap> costmap,
                                                                 DoubleIntegratorValidityOptions options)
    : ompl::base::StateValidityChecker(si), costmap_(std::move(costmap)), options_(options) {
  if (!si) throw std::invalid_argument("DoubleIntegratorValidityChecker: no space information");
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  if (!space || space->getDimension() != 4)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: needs a 4-D RealVectorStateSpace (x, y, vx, vy), got '" +
                                si->getStateSpace()->getName() + "' of dimension " +
                                std::to_string(si->getStateSpace()->getDimension()));
  if (!costmap_) throw std::invalid_argument("DoubleIntegratorValidityChecker: no costmap");
  if (options_.cost_threshold < 1)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: cost_threshold must be in [1, 255], got 0");
  if (!std::isfinite(options_.max_speed) || options_.max_speed < 0.0)
    throw std::invalid_argument("DoubleIntegratorValidityChecker: max_speed must be finite and >= 0, got " +
                                std::to_string(options_.max_speed));
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool DoubleIntegratorValidityChecker::positionAndSpeedValid(double x, double y, double vx, double vy) const {
  if (options_.max_speed > 0.0 && !(vx * vx + vy * vy <= options_.max_speed * options_.max_speed)) return false;
  return costmap_->cost(x, y) < options_.cost_threshold;
}

bool DoubleIntegratorValidityChecker::isValid(const ompl::base::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const double* v = values(state);
  return positionAndSpeedValid(v[0], v[1], v[2], v[3]);
}

bool DoubleIntegratorValidityChecker::isValid(const ompl::base::State* state, double& dist) const {
  dist = clearance(state);
  return isValid(state);
}

double DoubleIntegratorValidityChecker::clearance(const ompl::base::State* state) const {
  const double* v = values(state);
  return costmap_->distance(v[0], v[1]);
}

}  // namespace kinonav
