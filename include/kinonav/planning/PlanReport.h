#pragma once
/// \file
/// What one planning query produced, measured the same way for every planner: the pipeline the
/// CLI (`kinonav plan`), the benchmark harness and the navigation loop share.

#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/trajectory/Trajectory.h"

#include <ompl/base/PlannerStatus.h>

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace kinonav {

class FootprintChecker;

struct PlanReportOptions {
  double sample_dt = 0.05;   ///< trajectory sampling step [s]
  /// Yaw of the first sample; later yaw follows the direction of travel. Unset: the direction in
  /// which the path sets off (its first velocity, or from rest its first acceleration).
  std::optional<double> start_yaw;
  /// When set, min_clearance_m is the footprint's clearance along the trajectory (footprint facing
  /// the direction of travel); else the centre's distance to the nearest obstacle.
  const FootprintChecker* footprint = nullptr;
  std::size_t max_tree_edges = 200000;  ///< edges of the search tree kept for pictures
};

/// How far a planning query got: the goal reached, a path that ends short of it, or no path.
enum class PlanStatus { None, Approximate, Exact };
/// "none", "approximate" or "exact" (plan.json, the CLI's summary, pictures).
const char* toString(PlanStatus status);

struct PlanReport {
  PlanStatus status = PlanStatus::None;
  std::string planner;         ///< the planner's name
  std::string reason;          ///< why the plan is not exact ("time limit", "goal unreachable", ...); empty if exact
  double planning_time_s = 0.0;
  double duration_s = 0.0;     ///< trajectory duration
  double effort = 0.0;         ///< J = integral |a|^2 dt (eq. 4), exact for the path's constant controls
  double cost = 0.0;           ///< the objective's cost of the path (KinodynamicObjective: eq. 8 + rho_c eq. 19;
                               ///< geometric problems: OMPL's default, the path length)
  /// Length of the planned path: control paths from 1 cm samples; geometric paths the polyline's
  /// own length (x, y), which the timed trajectory's corner blends may shorten (trajectory_length_m).
  double length_m = 0.0;
  double trajectory_length_m = 0.0;  ///< length of `trajectory` (from its samples)
  double min_clearance_m = 0.0;
  double goal_distance = 0.0;  ///< the goal's distance of the path's end (0 for exact)
  std::size_t expansions = 0;  ///< nodes expanded (planners that report "expansions INTEGER"), else 0
  std::size_t samples = 0;     ///< states in the planner's graph (PlannerData vertices)
  Trajectory trajectory;       ///< sampled every sample_dt, end included
  std::vector<std::vector<Eigen::Vector2d>> tree;  ///< search-tree edges as polylines (x, y)

  bool solved() const { return status != PlanStatus::None; }
};

/// Runs setup.simple->solve(timeLimit) with its planner and builds the report.
PlanReport solveAndReport(const ControlSetup& setup, double timeLimit, const PlanReportOptions& options = {});

/// The report after a solve that returned \p status in \p planningTime seconds.
PlanReport makePlanReport(const ControlSetup& setup, ompl::base::PlannerStatus status, double planningTime,
                          const PlanReportOptions& options = {});

/// Runs a geometric planner (setup.simple's) and builds the report: the path is timed by
/// TimeParameterization under \p limits (SE(2) paths keep their own yaw, see
/// geometricPathTrajectory), sampled every options.sample_dt; duration, effort and clearance are
/// the timed trajectory's, length_m and cost the planned path's.
PlanReport solveAndReport(const GeometricSetup& setup, double timeLimit, const SpeedLimits& limits,
                          const PlanReportOptions& options = {});

/// The report of a geometric solve that returned \p status in \p planningTime seconds.
PlanReport makePlanReport(const GeometricSetup& setup, ompl::base::PlannerStatus status, double planningTime,
                          const SpeedLimits& limits, const PlanReportOptions& options = {});

}  // namespace kinonav
