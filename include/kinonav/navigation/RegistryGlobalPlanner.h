#pragma once
/// \file
/// Any PlannerRegistry planner as the navigator's global planner.
///
/// - Control planners (kinodynamic_astar, sst, rrt, ...): the front end's problem from
///   makeControlSetup() on the current costmap (double integrator, centre below the inscribed cost,
///   KinodynamicObjective), started at the robot's position AND world-frame velocity, goal at rest.
///   Kinodynamic A* also gets the robot's current acceleration, so the new plan joins the executed
///   motion smoothly. The path becomes a Trajectory with toTrajectory().
/// - Geometric planners (grid_astar, rrtstar, ...): SE(2) with the centre-cost validity checker
///   (grid_astar plans on the costmap's cells directly), from the robot's pose; the
///   path is timed by TimeParameterization, which starts and ends at rest: a position-only front end
///   ignores the robot's velocity (the paper's Fig. 4 point). The timing's limits are those of the
///   parameter `model` (isotropic, the default: Kinodynamic A*'s double integrator, |v| <= max_vel_x
///   and |a_x|, |a_y| <= acc_lim_x; omni: the robot-frame limits, SpeedLimits::forModel), so that the
///   baseline is timed under the same model as the front end it is compared with.
///
/// Both kinds are held to the same hard constraint on the robot's centre (hardCostThreshold(),
/// settings.hard_constraint), so that only the front end differs between them. With
/// hard_constraint "footprint" an omni control planner instead holds the centre below "inscribed"
/// and the footprint at each state's planned yaw clear by hard_margin (exact: FootprintChecker with
/// the footprint grown by the margin); planners without a yaw (isotropic, geometric) keep
/// "circumscribed" then. The navigator's blocked check (sampleBlocked) holds a plan to the footprint
/// grown by half that margin, so that a lidar edge moving by a cell does not block a plan hugging
/// its margin. When the robot's
/// own position violates it, that plan relaxes it just enough for the robot's cell (never closer to
/// an obstacle than it is now; at most to 253, inscribed), and to 253 within the disc where the
/// robot's braking at its limits can end plus a cell diagonal (StartEscape: a robot still drifting
/// cannot keep "never closer than now" to the centimetre), and says so
/// (GlobalPlanResult::cost_threshold: the threshold every sample of the plan is below).
///
/// Planning model (control planners): the parameter `model` (isotropic | omni) selects the control
/// problem (ControlSetup); with omni, Kinodynamic A* plans within the robot's body-frame limits
/// from the robot's yaw and yaw rate to the goal yaw. The default is isotropic (see the .cpp).
///
/// Parameters: `rho` and `rho_c` set the control problem's objective (eq. 5, 13) and, like every
/// other key, are also handed to the planner's ParamSet when it declares them; unknown keys are an
/// InputError naming the planner. `goal_tolerance` [m] (default 0.1) and `goal_velocity_tolerance`
/// [m/s] (default 0.1) shape the goal region; `sample_period` [s] (default 0.05) the output.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/StartEscape.h"
#include "kinonav/navigation/GlobalPlanner.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/HardConstraint.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/robot/RobotModel.h"

#include <map>
#include <string>

namespace kinonav {

class RegistryGlobalPlanner : public GlobalPlanner {
public:
  /// Checks the name against the registry and the parameters against a planner instance (on an
  /// empty map), so bad settings fail before the run: InputError naming \p source.
  RegistryGlobalPlanner(RobotModel robot, GlobalPlannerSettings settings, const std::string& source = "planner");

  std::string name() const override { return settings_.name; }
  GlobalPlanResult plan(const GlobalPlanRequest& request) override;
  /// 253 for "inscribed"; for "circumscribed" the cost of a cell whose centre lies the
  /// circumscribed radius plus half a cell diagonal plus hard_margin from an obstacle cell's centre (costs fall with
  /// the distance, so a lower cost means farther). Throws InputError when the costmap's inflation
  /// radius does not reach that far (the cost there would be 0).
  std::uint8_t hardCostThreshold(const Costmap& costmap) const override;
  bool sampleBlocked(const Costmap& costmap, const TrajectorySample& s, int threshold,
                     const StartEscape& escape) const override;
  bool isKinodynamic() const { return control_; }
  /// Whether plans hold the oriented footprint ("footprint" with an omni control planner).
  bool holdsFootprint() const { return footprint_; }

private:
  GlobalPlanResult planControl(const GlobalPlanRequest& request, std::uint8_t threshold, const StartEscape& escape,
                               std::shared_ptr<const FootprintChecker> footprint,
                               std::shared_ptr<const FootprintChecker> escapeFootprint);
  GlobalPlanResult planGeometric(const GlobalPlanRequest& request, std::uint8_t threshold, const StartEscape& escape);

  RobotModel robot_;
  GlobalPlannerSettings settings_;
  bool control_ = false;
  std::map<std::string, std::string> plannerParams_;  ///< the keys the planner itself declares
  PlanningModel model_ = PlanningModel::Isotropic;  ///< of control planners
  double rho_ = 1.0, rhoC_ = 1.0;
  double goalTolerance_ = 0.1, goalVelocityTolerance_ = 0.1, samplePeriod_ = 0.05;
  TimingModel timingModel_ = TimingModel::Omni;  ///< geometric planners: the timing's limit model
  HardConstraint constraint_ = HardConstraint::Circumscribed;  ///< settings.hard_constraint, parsed
  bool footprint_ = false;    ///< plans hold the oriented footprint
  RobotModel planFootprint_;     ///< the robot with its footprint grown by hard_margin
  RobotModel blockedFootprint_;  ///< and by half of it, for the blocked check
  /// The blocked check's footprint checker, for the costmap of id blockedCostmap_.
  mutable std::shared_ptr<const FootprintChecker> blockedChecker_;
  mutable std::uint64_t blockedCostmap_ = 0;
};

}  // namespace kinonav
