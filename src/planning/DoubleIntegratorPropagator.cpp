#include "kinonav/planning/DoubleIntegratorPropagator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>

namespace kinonav {

unsigned int doubleIntegratorDimension(const ompl::control::SpaceInformation& si) {
  const auto* space = dynamic_cast<const ompl::base::RealVectorStateSpace*>(si.getStateSpace().get());
  if (space == nullptr)
    throw ompl::Exception("double integrator: the state space must be a RealVectorStateSpace (n positions, n velocities)");
  const auto* controls = dynamic_cast<const ompl::control::RealVectorControlSpace*>(si.getControlSpace().get());
  if (controls == nullptr)
    throw ompl::Exception("double integrator: the control space must be a RealVectorControlSpace (accelerations)");
  const unsigned int dim = space->getDimension();
  if (dim == 0 || dim % 2 != 0)
    throw ompl::Exception("double integrator: state dimension must be 2n, got " + std::to_string(dim));
  if (controls->getDimension() != dim / 2)
    throw ompl::Exception("double integrator: control dimension must be n = " + std::to_string(dim / 2) + ", got " +
                          std::to_string(controls->getDimension()));
  return dim / 2;
}

DoubleIntegratorPropagator::DoubleIntegratorPropagator(const ompl::control::SpaceInformationPtr& si)
    : ompl::control::StatePropagator(si), n_(doubleIntegratorDimension(*si)) {}

void DoubleIntegratorPropagator::propagate(const ompl::base::State* state, const ompl::control::Control* control,
                                           double duration, ompl::base::State* result) const {
  const double* x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const double* u = control->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
  double* out = result->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  integrate(x, u, duration, n_, out);
}

}  // namespace kinonav
