#pragma once
/// \file
/// Settings of the closed-loop navigator: goals, global planner, local planner (TEB over a
/// horizon of the global trajectory), controller and replanning policy.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace kinonav {

/// The robot's initial state; the velocity is in the body frame (x forward, y left).
struct StartState {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double vx = 0.0, vy = 0.0, wz = 0.0;
};

/// A goal pose the robot must reach (at rest) and hold for \p dwell seconds before the next one.
struct NavigationGoal {
  double x = 0.0, y = 0.0, yaw = 0.0;
  double dwell = 0.0;  ///< [s]
};

/// The global planner: any PlannerRegistry name. Kinodynamic planners plan over the double
/// integrator from the current position AND velocity; geometric ones (grid_astar, rrtstar, ...)
/// plan positions and are timed by TimeParameterization (starting from rest).
struct GlobalPlannerSettings {
  std::string name = "kinodynamic_astar";
  /// The hard collision constraint (paper sec. III-C): "circumscribed" (the paper's, the default:
  /// the centre farther than the circumscribed radius plus half a cell diagonal plus hard_margin
  /// from every obstacle cell: the footprint is clear at any heading), "footprint" (the centre below
  /// Nav2's 253 and the footprint at the planned yaw clear by hard_margin, exact; omni control
  /// planners only, the others keep "circumscribed"; slower in the loop:
  /// benchmarks/results/closed_loop_breakdown.md) or "inscribed" (Nav2's 253: clear of the
  /// inscribed disc only; the soft cost and the TEB keep the rest of the footprint away).
  std::string hard_constraint = "circumscribed";
  /// Extra clearance of the "circumscribed" and "footprint" constraints [m], for tracking errors.
  double hard_margin = 0.05;
  double time_limit = 1.0;                    ///< wall-clock budget of one plan [s]
  std::map<std::string, std::string> params;  ///< planner parameters, as OMPL ParamSet strings
};

/// Settings handed to TebOptimizer, by its own parameter names (values as strings; the names
/// and values are validated against the optimizer when the scenario is read).
using TebSettings = std::map<std::string, std::string>;

/// Turns the band into body-frame velocity commands (see BandTracker for both laws).
struct ControllerSettings {
  std::string law = "carrot";   ///< "carrot" (head for the band's pose one look-ahead later) or "feedforward"
  double lookahead = 0.5;       ///< carrot: how far ahead on the band [s]; feedforward: velocity look-ahead [s]
  double k_position = 1.0;      ///< feedforward: position error gain [1/s]
  double k_yaw = 1.5;           ///< feedforward: yaw error gain [1/s]
};

struct LocalPlannerSettings {
  std::string kind = "teb";        ///< "teb" (TebLocalPlanner) or "none" (PlanFollower: the plan as is)
  double horizon_distance = 10.0;  ///< length of global trajectory the band covers [m]
  double horizon_time = 0.0;       ///< and at most this long [s]; 0 = no time cap
  /// The band's end is kept until it is less than horizon_distance - horizon_step ahead, then
  /// moved to a full horizon ahead [m]; 0 = move it every cycle.
  double horizon_step = 5.0;
  double time_budget = 0.05;       ///< wall-clock budget of one TEB optimisation [s]
  /// Time the band at the robot's limits along the optimizer's geometry (TebLocalPlanner); false
  /// hands on the optimizer's own timing.
  bool retime = true;
  TebSettings teb;
  ControllerSettings controller;
};

/// The evasive manoeuvre (EvasionPlanner): when the robot must stop or wait (the plan is blocked
/// and cannot be replaced, or the local planner fails) while a moving obstacle's predicted path
/// will sweep its footprint, it drives to a nearby pose clear of every predicted sweep instead,
/// waits there and replans once the way is clear.
struct EvasionParams {
  bool enabled = true;
  double horizon = 6.0;          ///< constant-velocity prediction horizon [s]; the pose must be reached within it
  /// The pose stays clear of each obstacle's disc swept this long [s] (>= horizon): a pose just
  /// beyond where the obstacle will be at the horizon would soon be in its way again.
  double pose_horizon = 20.0;
  double search_radius = 3.0;    ///< candidate poses at most this far from where the robot comes to rest [m]
  double ring_step = 0.25;       ///< spacing of the candidate rings [m]
  double angle_step_deg = 15.0;  ///< spacing of the candidates on a ring [deg]
  double margin = 0.15;          ///< footprint clearance of the evasion pose to the swept discs [m]
  /// Footprint clearance of the manoeuvre (and of the wait there) to the predicted discs [m]; when
  /// the robot starts closer than this, it may not get any closer.
  double path_margin = 0.05;
  double static_margin = 0.05;   ///< footprint clearance of the evasion pose to the map's obstacles [m]
  double time_step = 0.05;       ///< sample spacing of the manoeuvre, and of its checks [s]
  /// The costmap updater's prediction_time [s]: grid cells within an obstacle's disc swept this
  /// long are its own marks, which the static check leaves to the (exact) space-time check.
  double marks_horizon = 1.0;
  /// Cost of a candidate = arrival time [s] + progress_weight * (added distance to the goal) /
  /// max_vel_x - clearance_weight * min(sweep clearance, clearance_cap) / max_vel_x.
  double progress_weight = 1.0;
  double clearance_weight = 1.0;
  double clearance_cap = 1.0;    ///< [m]
  double retry_period = 0.5;     ///< while waiting at the pose, replan at most this often [s]
  /// The evasion (pose and manoeuvre) also keeps clear of each obstacle's observed trail, where it
  /// may walk back at its observed speed (PredictedObstacle::reachableOnTrail).
  bool trails = true;
  /// Before evading, give way along the band: the same path walked later, slowed just enough
  /// that it keeps clear of every predicted disc and trail over the horizon (YieldTiming,
  /// Navigator). Off by default: it wins the demo's seeds but loses about 1 s in each walker
  /// scenario of benchmarks/closed_loop.yaml (benchmarks/results/closed_loop_breakdown.md).
  bool give_way = false;
};

struct NavigatorParams {
  double local_rate = 10.0;            ///< TEB, controller update, scan and costmap rate [Hz]
  double command_rate = 50.0;          ///< rate at which commands are evaluated and streamed [Hz]
  double replan_period = 0.0;          ///< replan at least this often [s]; 0 = only on events
  double deviation_tolerance = 0.5;    ///< replan when the robot is farther than this from the plan [m]
  double blocked_check_distance = 0.0; ///< check this much of the remaining plan for blockage [m]; 0 = all
  /// A plan sample on a costmap cell of at least this Nav2 cost blocks the plan; 0 = the global
  /// planner's own hard constraint (GlobalPlanner::hardCostThreshold).
  int blocked_cost = 0;
  double goal_tolerance_xy = 0.15;     ///< [m]
  double goal_tolerance_yaw = 0.15;    ///< [rad]
  double goal_tolerance_speed = 0.05;  ///< the robot counts as at rest below this speed [m/s]
  /// Progress checker (as Nav2's): when the robot has not moved progress_distance [m] within
  /// progress_timeout [s] while navigating, the local planner starts afresh and the global plan is
  /// replanned. 0 = off.
  double progress_timeout = 5.0;
  double progress_distance = 0.2;
  EvasionParams evasion;
};

}  // namespace kinonav
