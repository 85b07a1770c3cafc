#pragma once
/// \file
/// A goal for double-integrator problems: a position with a tolerance, and a velocity with its own
/// tolerance (or free). OMPL's GoalState would mix metres and metres per second in one distance.

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <Eigen/Core>

#include <limits>

namespace kinonav {

/// Satisfied when |p - p_goal| <= positionTolerance and |v - v_goal| <= velocityTolerance.
/// distanceGoal() = max(|p - p_goal|, |v - v_goal| * positionTolerance / velocityTolerance), so the
/// region's threshold is positionTolerance and "closest" ranks states by the worse of the two
/// relative errors. An infinite velocity tolerance leaves the end velocity free (the planner then
/// uses the free-end-velocity OBVP for its heuristic and shots); the velocity term is then dropped.
class DoubleIntegratorGoal : public ompl::base::GoalSampleableRegion {
public:
  /// Throws std::invalid_argument when the sizes do not match the 2n-dimensional space or a tolerance
  /// is not > 0 (positionTolerance must be finite).
  DoubleIntegratorGoal(const ompl::base::SpaceInformationPtr& si, const Eigen::VectorXd& position,
                       const Eigen::VectorXd& velocity, double positionTolerance,
                       double velocityTolerance = std::numeric_limits<double>::infinity());

  double distanceGoal(const ompl::base::State* st) const override;
  /// The goal state (position, velocity); always the same sample.
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override { return 1; }

  const Eigen::VectorXd& position() const { return position_; }
  const Eigen::VectorXd& velocity() const { return velocity_; }
  double positionTolerance() const { return getThreshold(); }
  double velocityTolerance() const { return velocityTolerance_; }
  bool velocityFree() const { return !(velocityTolerance_ < std::numeric_limits<double>::infinity()); }

private:
  Eigen::VectorXd position_, velocity_;
  double velocityTolerance_;
};

}  // namespace kinonav
