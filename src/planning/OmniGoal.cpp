#include "kinonav/planning/OmniGoal.h"

#include "kinonav/common/Angles.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

OmniGoal::OmniGoal(const ompl::base::SpaceInformationPtr& si, const OmniGoalSpec& spec)
    : ompl::base::GoalSampleableRegion(si), spec_(spec) {
  if (si->getStateDimension() != 6) throw std::invalid_argument("OmniGoal: needs the 6-D omni state space");
  for (double t : {spec.position_tolerance, spec.yaw_tolerance, spec.velocity_tolerance, spec.yaw_rate_tolerance})
    if (!(t > 0.0)) throw std::invalid_argument("OmniGoal: tolerances must be > 0");
  if (!std::isfinite(spec.position_tolerance)) throw std::invalid_argument("OmniGoal: position tolerance must be finite");
  setThreshold(spec.position_tolerance);
}

double OmniGoal::distanceGoal(const ompl::base::State* st) const {
  const double* x = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const double scale = spec_.position_tolerance;
  double d = std::hypot(x[0] - spec_.x, x[1] - spec_.y);
  if (!spec_.yaw_free) d = std::max(d, std::fabs(angleDifference(x[2], spec_.yaw)) * scale / spec_.yaw_tolerance);
  if (!velocityFree()) {
    d = std::max(d, std::hypot(x[3], x[4]) * scale / spec_.velocity_tolerance);
    d = std::max(d, std::fabs(x[5]) * scale / spec_.yaw_rate_tolerance);
  }
  return d;
}

void OmniGoal::sampleGoal(ompl::base::State* st) const {
  double* x = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  x[0] = spec_.x;
  x[1] = spec_.y;
  x[2] = spec_.yaw_free ? 0.0 : normalizeAngle(spec_.yaw);
  x[3] = x[4] = x[5] = 0.0;
}

}  // namespace kinonav
