#include "kinonav/planning/OmniPropagator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

namespace kinonav {

OmniPropagator::OmniPropagator(const ompl::control::SpaceInformationPtr& si, const OmniLimits& limits)
    : ompl::control::StatePropagator(si), motion_(limits) {
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si->getStateSpace().get());
  const auto* controls = dynamic_cast<const ompl::control::RealVectorControlSpace*>(si->getControlSpace().get());
  if (space == nullptr || space->getDimension() != OmniMotion::kStateDim || controls == nullptr ||
      controls->getDimension() != OmniMotion::kControlDim)
    throw ompl::Exception("OmniPropagator: needs a 6-D RealVectorStateSpace (x, y, yaw, vx, vy, wz) and a 3-D "
                          "RealVectorControlSpace (ux, uy, alpha)");
}

void OmniPropagator::propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                               ompl::base::State* result) const {
  const double* x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  double* out = result->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  OmniMotion::integrate(x, u, duration, out);
}

const OmniPropagator* omniPropagatorOf(const ompl::control::SpaceInformation& si) {
  return dynamic_cast<const OmniPropagator*>(si.getStatePropagator().get());
}

}  // namespace kinonav
