#pragma once
/// \file
/// OMPL state propagator of the omni planning model (OmniMotion): state space a 6-D
/// RealVectorStateSpace (x, y, yaw, vx, vy, wz; world-frame velocity), control space a 3-D
/// RealVectorControlSpace (body-frame acceleration ux, uy and yaw acceleration alpha). It also
/// carries the robot's body-frame limits, which Kinodynamic A* reads to plan within them.

#include "kinonav/planning/OmniMotion.h"

#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>

namespace kinonav {

class OmniPropagator : public ompl::control::StatePropagator {
public:
  /// Throws ompl::Exception unless the spaces are 6-D / 3-D real-vector spaces.
  OmniPropagator(const ompl::control::SpaceInformationPtr& si, const OmniLimits& limits);

  void propagate(const ompl::base::State* state, const ompl::control::Control* control, double duration,
                 ompl::base::State* result) const override;
  bool canPropagateBackward() const override { return false; }

  const OmniMotion& motion() const { return motion_; }

private:
  OmniMotion motion_;
};

/// The OmniPropagator of \p si, or nullptr when its propagator is another one.
const OmniPropagator* omniPropagatorOf(const ompl::control::SpaceInformation& si);

}  // namespace kinonav
