#include "kinonav/collision/SE2ValidityChecker.h"

#include <ompl/base/spaces/SE2StateSpace.h>

#include <stdexcept>

namespace kinonav {

namespace {
const ompl::base::SE2StateSpace::StateType* se2(const ompl::base::State* state) {
  return state->as<ompl::base::SE2StateSpace::StateType>();
}
}  // namespace

SE2ValidityChecker::SE2ValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                       std::shared_ptr<const FootprintChecker> checker,
                                       std::shared_ptr<const Costmap> costmap)
    : ompl::base::StateValidityChecker(si), ProblemContextCarrier({std::move(costmap), costs::kLethal, false, {}}),
      checker_(std::move(checker)) {
  if (!si) throw std::invalid_argument("SE2ValidityChecker: no space information");
  if (!dynamic_cast<const ompl::base::SE2StateSpace*>(si->getStateSpace().get()))
    throw std::invalid_argument("SE2ValidityChecker: needs an SE2StateSpace, got '" + si->getStateSpace()->getName() + "'");
  if (!checker_) throw std::invalid_argument("SE2ValidityChecker: no footprint checker");
  context_.robot = checker_->robot();
  specs_.clearanceComputationType = ompl::base::StateValidityCheckerSpecs::EXACT;
}

bool SE2ValidityChecker::isValid(const ompl::base::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  const auto* s = se2(state);
  return !checker_->inCollision(s->getX(), s->getY(), s->getYaw());
}

bool SE2ValidityChecker::isValid(const ompl::base::State* state, double& dist) const {
  dist = clearance(state);
  return dist > 0.0 && si_->satisfiesBounds(state);
}

double SE2ValidityChecker::clearance(const ompl::base::State* state) const {
  const auto* s = se2(state);
  return checker_->signedDistance(s->getX(), s->getY(), s->getYaw());
}

}  // namespace kinonav
