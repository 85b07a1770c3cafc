#pragma once
/// \file
/// The front end's OMPL control problem for one of our robots on a costmap (paper §III), in one of
/// two planning models: "isotropic", the paper's (state x, y, vx, vy; control ax, ay; exact
/// double-integrator propagation; 0.75 m/s in any direction, +-acc_lim_x per axis), or "omni" (state
/// x, y, yaw, vx, vy, wz; control the body-frame acceleration and the yaw acceleration;
/// OmniPropagator; the robot file's body-frame limits). Both with the centre-on-costmap hard
/// constraint and the KinodynamicObjective.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/StartEscape.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/planning/KinodynamicObjective.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/control/SimpleSetup.h>

#include <map>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

namespace kinonav {

/// Kinodynamic A*'s planning model (see KinodynamicAStar's class comment).
enum class PlanningModel { Isotropic, Omni };
const char* toString(PlanningModel model);
/// "isotropic" or "omni"; anything else is an InputError naming \p source and \p field.
PlanningModel planningModelFromString(const std::string& text, const std::string& source, const std::string& field);
/// Takes "model" out of a planner's parameter map (it selects the problem, not a planner
/// setting); \p fallback when absent. Bad values are InputErrors naming \p source and "model".
PlanningModel takePlanningModel(std::map<std::string, std::string>& params, PlanningModel fallback,
                                const std::string& source);

struct ControlSetupParams {
  /// Isotropic is the paper's model and the default of this low-level builder, of the navigation
  /// global planner and of the benchmarks (a planner's `model: omni` selects omni there); the CLI
  /// (`kinonav plan`) chooses omni for kinodynamic_astar unless told otherwise.
  PlanningModel model = PlanningModel::Isotropic;
  double rho = 1.0;    ///< time weight of eq. 5 (> 0)
  /// Soft collision weight of eq. 13 (>= 0; 0 = no soft cost). 5 with C_max = 1 keeps the footprint
  /// off the obstacles on the bundled maps at little extra time (rho_c = 1 lets corners touch).
  double rho_c = 5.0;
  /// Hard constraint: the robot centre's cell cost must be below this (253 = inscribed: the
  /// footprint's inscribed disc is clear).
  std::uint8_t cost_threshold = costs::kInscribed;
  /// Near a start inside the hard constraint, the threshold there (none by default).
  StartEscape escape;
  /// Omni model only: the footprint of this checker (on the same costmap) at each state's yaw must be
  /// clear as well (outside the escape disc); null = the centre alone. An InputError for the
  /// isotropic model, which has no yaw.
  std::shared_ptr<const FootprintChecker> footprint;
  /// With footprint: the footprint held inside the escape disc (DoubleIntegratorValidityOptions).
  std::shared_ptr<const FootprintChecker> escape_footprint;
  /// OMPL's propagation step [s] and control durations in steps, for OMPL's own control planners
  /// (SST, RRT, KPIECE); Kinodynamic A* uses its own tau.
  double propagation_step = 0.1;
  unsigned int min_control_steps = 1;
  unsigned int max_control_steps = 10;
};

/// One planning query: start state and goal pose (at rest).
struct ControlQuery {
  double start_x = 0.0, start_y = 0.0;
  double start_yaw = 0.0;                  ///< omni: the start heading [rad]
  double start_vx = 0.0, start_vy = 0.0;   ///< world-frame start velocity [m/s]
  double start_wz = 0.0;                   ///< omni: the start yaw rate [rad/s]
  double goal_x = 0.0, goal_y = 0.0;
  std::optional<double> goal_yaw;          ///< omni: the final heading (none = any)
  double position_tolerance = 0.1;         ///< [m]
  double velocity_tolerance = 0.1;         ///< [m/s] (and [rad/s] for the omni yaw rate)
  double yaw_tolerance = 0.1;              ///< omni [rad]
};

/// A SimpleSetup and the pieces callers need to see. The same interface as GeometricSetup: the
/// problem (simple, costmap, robot), its start and goal, and planners by name that are ready to
/// solve it (each takes what it needs from the problem in setup(), see ProblemContext).
struct ControlSetup {
  PlanningModel model = PlanningModel::Isotropic;
  ompl::control::SimpleSetupPtr simple;
  std::shared_ptr<const Costmap> costmap;
  RobotModel robot;  ///< the robot the problem is for (also in the validity checker's ProblemContext)
  std::shared_ptr<KinodynamicObjective> objective;
  double max_speed = 0.0;         ///< total speed bound: max_vel_x (isotropic), the limit box's largest (omni) [m/s]
  double max_acceleration = 0.0;  ///< per-axis acceleration bound = acc_lim_x [m/s^2]

  /// Start and goal for either model (the isotropic model plans position only: it ignores the
  /// yaws and the yaw rate). Positions outside the map are InputErrors naming \p source.
  void setQuery(const ControlQuery& query, const std::string& source = "start/goal") const;

  /// Start (x, y, vx, vy) and a goal position at rest (DoubleIntegratorGoal) with the given
  /// tolerances. Positions outside the map are InputErrors naming \p source ("command line", a
  /// file, ...); collisions are left to the planner to report. A start speed above max_speed is
  /// accepted (Kinodynamic A* brings it back under the limit).
  void setStartAndGoal(double sx, double sy, double svx, double svy, double gx, double gy,
                       double positionTolerance = 0.1, double velocityTolerance = 0.1,
                       const std::string& source = "start/goal") const;
  /// Planner \p name from PlannerRegistry::instance() for this problem with \p params applied
  /// (InputErrors as PlannerRegistry::allocate). Not set on `simple`.
  ompl::base::PlannerPtr allocatePlanner(const std::string& name,
                                         const std::map<std::string, std::string>& params = {}) const;
};

/// Builds the problem of params.model. Isotropic: state space bounds = the map's extent and +-max_vel_x per velocity axis,
/// control bounds +-acc_lim_x per axis, DoubleIntegratorPropagator, DoubleIntegratorValidityChecker
/// (centre cost < cost_threshold, speed <= max_vel_x), state validity resolution set so that
/// OMPL's longest unchecked segment equals the costmap resolution, and a KinodynamicObjective with
/// rho, rho_c and the costmap. Omni: yaw in [-pi, pi], world velocity within the limit box's
/// largest planar speed, yaw rate within max_vel_theta, controls within acc_lim_x, acc_lim_y,
/// acc_lim_theta, OmniPropagator, the same checker (speed bound the largest planar speed) and
/// objective. No planner is set. Throws InputError naming the robot file for
/// missing limits and the parameter for bad parameters.
ControlSetup makeControlSetup(std::shared_ptr<const Costmap> costmap, const RobotModel& robot,
                              const ControlSetupParams& params = {});

}  // namespace kinonav
