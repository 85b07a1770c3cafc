#pragma once
/// \file
/// One planning query on a costmap for a robot, as `kinonav plan` and the Python module run it:
/// any registry planner by name (control or geometric), optional via points, optional TEB back end
/// (paper §IV), and the plan.json summary of the outcome.

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/optimization/TebTask.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/HardConstraint.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kinonav {

struct PlanQuery {
  std::vector<double> start;  ///< x, y[, yaw[, vx, vy]] [m, rad, m/s] (world frame)
  std::vector<double> goal;   ///< x, y[, yaw], reached at rest
  std::string planner = "kinodynamic_astar";
  std::map<std::string, std::string> params;  ///< planner parameters (may hold "model" for control planners)
  double time_limit = 5.0;                    ///< [s]
  double goal_tolerance = 0.1;                ///< [m]
  double rho = 1.0;                           ///< rho: time weight of eq. 5
  double rho_c = 5.0;                         ///< rho_c: soft collision weight of eq. 13
  /// Control planners' model; unset: "model" in params, else omni for kinodynamic_astar, isotropic otherwise.
  std::optional<PlanningModel> model;
  GeometricSpace space = GeometricSpace::Plane;  ///< geometric planners only
  /// The front end's hard constraint (paper sec. III-C); footprint needs the yaw of the omni model
  /// or of the SE(2) space.
  HardConstraint hard_constraint = HardConstraint::Inscribed;
  double hard_margin = 0.05;  ///< [m] circumscribed and footprint: the clearance kept beyond the footprint
  std::vector<ViaPoint> via;                     ///< control planners; reached at rest, in order
  std::optional<TebConfig> teb;                  ///< TEB back end after the front end
  std::string source = "plan query";             ///< names the query's origin in error messages
};

struct PlanOutcome {
  PlanReport report;      ///< the output trajectory (refined when TEB ran) and its metrics
  std::string planner;
  std::string model;      ///< "omni"/"isotropic" (control) or "plane"/"se2" (geometric)
  HardConstraint hard_constraint = HardConstraint::Inscribed;  ///< the constraint the front end was held to
  bool teb = false;       ///< the TEB back end ran
  Trajectory front_end;   ///< with teb: the front end's trajectory before refinement
  TebReport teb_report;   ///< with teb or a refining planner that refined
  bool refiner = false;   ///< the planner is a plan-then-refine decorator (teb_refine, ...)
  bool refined = false;   ///< ... and its refined trajectory passed the checks
  std::string refine_reason;
};

/// Validates the query (InputError naming query.source), plans, refines; NoSolutionError when no
/// path is found (an approximate one is returned with status "approximate").
PlanOutcome planQuery(const std::shared_ptr<const Costmap>& costmap, const RobotModel& robot, PlanQuery query);

/// plan.json's content (two-space indented JSON text, no trailing newline).
std::string planJson(const PlanOutcome& outcome);

/// plan.json's "teb" section (JSON text): limits with peaks, clearance, cost, iterations, time.
std::string tebReportJson(const TebReport& report);

}  // namespace kinonav
