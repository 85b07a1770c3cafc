#pragma once
/// \file
/// The "no back end" local planner: the band is the global trajectory over the horizon as it is,
/// ending with a turn on the spot to the goal heading. An ablation baseline for the TEB (scenario
/// `local_planner: {kind: none}`): the tracker then follows the front end's timing directly.

#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/robot/RobotModel.h"

namespace kinonav {

class PlanFollower : public LocalPlanner {
public:
  explicit PlanFollower(RobotModel robot) : robot_(std::move(robot)) {}
  std::string name() const override { return "plan_follower"; }
  LocalPlanResult optimize(const LocalPlanRequest& request) override;

private:
  RobotModel robot_;
};

}  // namespace kinonav
