#pragma once
/// \file
/// Goal of the omni planning model: a position, a yaw (or any yaw) and a velocity, each with its
/// own tolerance, on the 6-D state (x, y, yaw, vx, vy, wz). Yaw differences wrap around.

#include <ompl/base/goals/GoalSampleableRegion.h>

#include <limits>

namespace kinonav {

struct OmniGoalSpec {
  double x = 0.0, y = 0.0;
  double yaw = 0.0;
  bool yaw_free = true;              ///< any final heading
  double position_tolerance = 0.1;   ///< |p - p_goal| [m] (> 0)
  double yaw_tolerance = 0.1;        ///< |yaw - yaw_goal| wrapped [rad] (> 0)
  double velocity_tolerance = 0.1;   ///< |v| planar [m/s] (> 0; infinity = free end velocity)
  double yaw_rate_tolerance = 0.1;   ///< |wz| [rad/s] (> 0)
};

/// Satisfied when every error is within its tolerance; distanceGoal() = the largest error scaled
/// to metres (error * position_tolerance / its tolerance), so the threshold is position_tolerance.
/// The goal velocity is rest.
class OmniGoal : public ompl::base::GoalSampleableRegion {
public:
  /// Throws std::invalid_argument for a 6-D space mismatch or tolerances that are not > 0.
  OmniGoal(const ompl::base::SpaceInformationPtr& si, const OmniGoalSpec& spec);

  double distanceGoal(const ompl::base::State* st) const override;
  /// (x, y, yaw, 0, 0, 0); yaw 0 when it is free.
  void sampleGoal(ompl::base::State* st) const override;
  unsigned int maxSampleCount() const override { return 1; }

  const OmniGoalSpec& spec() const { return spec_; }
  bool velocityFree() const { return !(spec_.velocity_tolerance < std::numeric_limits<double>::infinity()); }

private:
  OmniGoalSpec spec_;
};

}  // namespace kinonav
