#pragma once
/// \file
/// The front end's OMPL control problem for one of our robots on a costmap (paper §III): state
/// (x, y, vx, vy), control (ax, ay), exact double-integrator propagation, the centre-on-costmap
/// hard constraint and the KinodynamicObjective.

#include "kinonav/map/Costmap.h"
#include "kinonav/planning/KinodynamicObjective.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/control/SimpleSetup.h>

#include <cstdint>
#include <memory>

namespace kinonav {

class KinodynamicAStar;

struct ControlSetupParams {
  double rho = 1.0;    ///< time weight of eq. 5 (> 0)
  /// Soft collision weight of eq. 13 (>= 0; 0 = no soft cost). 5 with C_max = 1 keeps the footprint
  /// off the obstacles on the bundled maps at little extra time (rho_c = 1 lets corners touch).
  double rho_c = 5.0;
  /// Hard constraint: the robot centre's cell cost must be below this (253 = inscribed: the
  /// footprint's inscribed disc is clear).
  std::uint8_t cost_threshold = costs::kInscribed;
  /// OMPL's propagation step [s] and control durations in steps, for OMPL's own control planners
  /// (SST, RRT, KPIECE); Kinodynamic A* uses its own tau.
  double propagation_step = 0.1;
  unsigned int min_control_steps = 1;
  unsigned int max_control_steps = 10;
};

/// A SimpleSetup and the pieces callers need to see.
struct ControlSetup {
  ompl::control::SimpleSetupPtr simple;
  std::shared_ptr<const Costmap> costmap;
  std::shared_ptr<KinodynamicObjective> objective;
  double max_speed = 0.0;         ///< total speed bound = the robot's max_vel_x [m/s]
  double max_acceleration = 0.0;  ///< per-axis acceleration bound = acc_lim_x [m/s^2]

  /// Start (x, y, vx, vy) and a goal position at rest (DoubleIntegratorGoal) with the given
  /// tolerances. Positions outside the map are InputErrors naming \p source ("command line", a
  /// file, ...); collisions are left to the planner to report. A start speed above max_speed is
  /// accepted (Kinodynamic A* brings it back under the limit).
  void setStartAndGoal(double sx, double sy, double svx, double svy, double gx, double gy,
                       double positionTolerance = 0.1, double velocityTolerance = 0.1,
                       const std::string& source = "start/goal") const;
  /// Sets on \p planner what it cannot read from the SpaceInformation: the total speed bound and
  /// the collision resolution (the costmap resolution, the condition after eq. 14).
  void configure(KinodynamicAStar& planner) const;
};

/// Builds the problem: state space bounds = the map's extent and +-max_vel_x per velocity axis,
/// control bounds +-acc_lim_x per axis, DoubleIntegratorPropagator, DoubleIntegratorValidityChecker
/// (centre cost < cost_threshold, speed <= max_vel_x), state validity resolution set so that
/// OMPL's longest unchecked segment equals the costmap resolution, and a KinodynamicObjective with
/// rho, rho_c and the costmap. No planner is set. Throws InputError naming the robot file for
/// missing limits and the parameter for bad parameters.
ControlSetup makeControlSetup(std::shared_ptr<const Costmap> costmap, const RobotModel& robot,
                              const ControlSetupParams& params = {});

}  // namespace kinonav
