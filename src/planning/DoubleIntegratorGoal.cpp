#include "kinonav/planning/DoubleIntegratorGoal.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav {

DoubleIntegratorGoal::DoubleIntegratorGoal(const ompl::base::SpaceInformationPtr& si, const Eigen::VectorXd& position,
                                           const Eigen::VectorXd& velocity, double positionTolerance,
                                           double velocityTolerance)
    : ompl::base::GoalSampleableRegion(si), position_(position), velocity_(velocity),
      velocityTolerance_(velocityTolerance) {
  const unsigned int dim = si->getStateDimension();
  if (dim % 2 != 0 || position.size() != static_cast<Eigen::Index>(dim / 2) || velocity.size() != position.size())
    throw std::invalid_argument("DoubleIntegratorGoal: position and velocity must have n = " + std::to_string(dim / 2) +
                                " values");
  if (!std::isfinite(positionTolerance) || !(positionTolerance > 0.0))
    throw std::invalid_argument("DoubleIntegratorGoal: position tolerance must be finite and > 0, got " +
                                std::to_string(positionTolerance));
  if (!(velocityTolerance > 0.0))
    throw std::invalid_argument("DoubleIntegratorGoal: velocity tolerance must be > 0 (infinity = free), got " +
                                std::to_string(velocityTolerance));
  setThreshold(positionTolerance);
}

double DoubleIntegratorGoal::distanceGoal(const ompl::base::State* st) const {
  const double* x = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const Eigen::Index n = position_.size();
  double dp2 = 0.0, dv2 = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    dp2 += (x[i] - position_[i]) * (x[i] - position_[i]);
    dv2 += (x[n + i] - velocity_[i]) * (x[n + i] - velocity_[i]);
  }
  const double dp = std::sqrt(dp2);
  if (velocityFree()) return dp;
  return std::max(dp, std::sqrt(dv2) * getThreshold() / velocityTolerance_);
}

void DoubleIntegratorGoal::sampleGoal(ompl::base::State* st) const {
  double* x = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const Eigen::Index n = position_.size();
  for (Eigen::Index i = 0; i < n; ++i) {
    x[i] = position_[i];
    x[n + i] = velocity_[i];
  }
}

}  // namespace kinonav
