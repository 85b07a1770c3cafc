#include "kinonav/collision/PointValidityChecker.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <stdexcept>
#include <string>

namespace kinonav {

namespace {
const double* values(const ompl::base::State* state) {
  return state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}
}  // namespace

PointValidityChecker::PointValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                           std::shared_ptr<const Costmap> costmap, std::uint8_t costThreshold)
    : ompl::base::StateValidityChecker(si), ProblemContextCarrier({costmap, costThreshold, true, {}}),
      costmap_(std::move(costmap)), threshold_(costThreshold) {
  if (!si) throw std::invalid_argument("PointValidityChecker: no space information");
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  if (!space || space->getDimension() != 2)
    throw std::invalid_argument("PointValidityChecker: needs a 2-D RealVectorStateSpace (x, y), got '" +
                                si->getStateSpace()->getName() + "' of dimension " +
                                std::to_string(si->getStateSpace()->getDimension()));
  if (!costmap_) throw std::invalid_argument("PointValidityChecker: no costmap");
  if (threshold_ < 1) throw std::invalid_argument("PointValidityChecker: cost threshold must be in [1, 255], got 0");
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::APPROXIMATE;
}

bool PointValidityChecker::isValid(const ompl::base::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const double* v = values(state);
  return costmap_->cost(v[0], v[1]) < threshold_;
}

bool PointValidityChecker::isValid(const ompl::base::State* state, double& dist) const {
  dist = clearance(state);
  return isValid(state);
}

double PointValidityChecker::clearance(const ompl::base::State* state) const {
  const double* v = values(state);
  return costmap_->distance(v[0], v[1]);
}

}  // namespace kinonav
