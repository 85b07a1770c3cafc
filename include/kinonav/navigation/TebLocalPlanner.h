#pragma once
/// \file
/// The TEB post-optimizer (TebOptimizer, omnidirectional or diff-drive model) as the navigator's
/// local planner: at every cycle it re-optimises the band over the horizon of the global trajectory
/// from the estimated state, warm-starting from the previous band (TebOptimizer::replan), against
/// the latest costmap. The band is handed on resampled every sample_period as a continuous motion.
///
/// Safety check: a band whose footprint (FootprintChecker, exact) collides with the costmap's
/// obstacles within `safety_horizon` seconds is a failure (the navigator then stops the robot and
/// the blocked plan is replanned); poses are only checked while the robot itself is clear, so a
/// robot already touching an inflated obstacle may still move away.

#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/robot/RobotModel.h"

#include <memory>

namespace kinonav {

class TebLocalPlanner : public LocalPlanner {
public:
  TebLocalPlanner(RobotModel robot, TebConfig config, double samplePeriod = 0.05, double safetyHorizon = 1.5);

  std::string name() const override;
  LocalPlanResult optimize(const LocalPlanRequest& request) override;
  void reset() override;
  const TebOptimizer& optimizer() const { return *teb_; }

private:
  RobotModel robot_;
  TebConfig config_;
  double samplePeriod_;
  double safetyHorizon_;
  std::unique_ptr<TebOptimizer> teb_;
  const Costmap* lastCostmap_ = nullptr;
};

}  // namespace kinonav
