#include "kinonav/pipeline/PlanQuery.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/pipeline/TebRefinePlanner.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryMetrics.h"
#include "kinonav/robot/GrownFootprint.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace kinonav {
namespace {

constexpr const char* kKinodynamicAStar = "kinodynamic_astar";

std::string numbers(const std::vector<double>& v) {
  std::string s;
  for (double x : v) s += (s.empty() ? "" : ",") + std::to_string(x);
  return s;
}

/// The front end from the start through each via point (reached at rest) to the goal: one plan
/// per leg, joined into one trajectory (times continued, the legs' search trees together).
PlanReport planThroughViaPoints(const ControlSetup& setup, const std::vector<double>& start,
                                const std::vector<double>& goal, const std::vector<ViaPoint>& via, double goalTolerance,
                                double timeLimit, PlanReportOptions options, const std::string& source) {
  std::vector<std::array<double, 2>> targets;
  for (const ViaPoint& v : via) targets.push_back({v.x, v.y});
  targets.push_back({goal[0], goal[1]});
  PlanReport joined;
  double sx = start[0], sy = start[1];
  double svx = start.size() == 5 ? start[3] : 0.0, svy = start.size() == 5 ? start[4] : 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const std::string leg = k < via.size() ? "via point " + std::to_string(k + 1) : "goal";
    ControlQuery query;
    query.start_x = sx, query.start_y = sy, query.start_vx = svx, query.start_vy = svy;
    query.start_yaw = options.start_yaw.value_or(std::hypot(svx, svy) > 1e-9 ? std::atan2(svy, svx) : 0.0);
    query.goal_x = targets[k][0], query.goal_y = targets[k][1];
    if (k + 1 == targets.size() && goal.size() >= 3) query.goal_yaw = goal[2];
    query.position_tolerance = goalTolerance;
    setup.setQuery(query, source);
    setup.simple->getProblemDefinition()->clearSolutionPaths();
    setup.simple->getPlanner()->clear();
    PlanReport part = solveAndReport(setup, timeLimit, options);
    if (!part.solved() || part.status != PlanStatus::Exact)
      throw NoSolutionError("no path to " + leg + (part.reason.empty() ? "" : ": " + part.reason));
    const double offset = joined.trajectory.empty() ? 0.0 : joined.trajectory.endTime() - part.trajectory.startTime();
    for (std::size_t i = joined.trajectory.empty() ? 0 : 1; i < part.trajectory.size(); ++i) {
      TrajectorySample s = part.trajectory.samples()[i];
      s.t += offset;
      joined.trajectory.append(s);
    }
    joined.tree.insert(joined.tree.end(), part.tree.begin(), part.tree.end());
    joined.planning_time_s += part.planning_time_s;
    joined.expansions += part.expansions;
    joined.samples += part.samples;
    joined.effort += part.effort;
    joined.cost += part.cost;
    joined.length_m += part.length_m;
    joined.min_clearance_m = k == 0 ? part.min_clearance_m : std::min(joined.min_clearance_m, part.min_clearance_m);
    joined.status = part.status;
    joined.planner = part.planner;
    // The next leg leaves from where this one ended, with its heading.
    sx = part.trajectory.back().x, sy = part.trajectory.back().y, svx = 0.0, svy = 0.0;
    options.start_yaw = part.trajectory.back().yaw;
  }
  joined.duration_s = joined.trajectory.duration();
  return joined;
}

nlohmann::json tebReportObject(const TebReport& r) {
  nlohmann::json j;
  j["model"] = toString(r.model);
  j["duration_s"] = r.duration;
  j["input_duration_s"] = r.input_duration;
  j["poses"] = r.poses;
  j["initial_cost"] = r.initial_cost;
  j["final_cost"] = r.final_cost;
  j["kept_initial_band"] = r.fell_back_to_initial;
  j["kept_initial_band_for_collision"] = r.fell_back_for_collision;
  j["collision_repair_rounds"] = r.repair_rounds;
  j["stretched_intervals"] = r.stretched_intervals;
  j["rounds"] = r.outer_iterations;
  j["solver_iterations"] = r.solver_iterations;
  j["time_s"] = r.solve_time;
  j["time_budget_hit"] = r.time_budget_hit;
  j["worst_limit_excess"] = r.worstRelativeExcess();
  nlohmann::json limits = nlohmann::json::object();
  for (const LimitCheck& l : r.limits) limits[l.name] = {{"limit", l.limit}, {"peak", l.peak}, {"excess", l.excess()}};
  j["limits"] = limits;
  if (r.clearance.checked) {
    j["collision_free"] = r.clearance.collisionFree();
    j["min_clearance_m"] = r.clearance.min_clearance;
    j["colliding_samples"] = r.clearance.colliding_samples;
  }
  j["headings"] = r.leg_headings;
  return j;
}

void validate(const PlanQuery& q, PlannerKind kind) {
  if (q.start.size() != 2 && q.start.size() != 3 && q.start.size() != 5)
    throw InputError(q.source, "start", "give x,y or x,y,yaw or x,y,yaw,vx,vy, got '" + numbers(q.start) + "'");
  if (q.goal.size() != 2 && q.goal.size() != 3)
    throw InputError(q.source, "goal", "give x,y or x,y,yaw, got '" + numbers(q.goal) + "'");
  for (double v : q.start)
    if (!std::isfinite(v)) throw InputError(q.source, "start", "must be finite, got '" + numbers(q.start) + "'");
  for (double v : q.goal)
    if (!std::isfinite(v)) throw InputError(q.source, "goal", "must be finite, got '" + numbers(q.goal) + "'");
  if (!(q.time_limit > 0.0)) throw InputError(q.source, "time_limit", "must be > 0, got " + std::to_string(q.time_limit));
  if (!(q.goal_tolerance > 0.0))
    throw InputError(q.source, "goal_tolerance", "must be > 0, got " + std::to_string(q.goal_tolerance));
  if (!(q.rho > 0.0)) throw InputError(q.source, "rho", "must be > 0, got " + std::to_string(q.rho));
  if (!(q.rho_c >= 0.0)) throw InputError(q.source, "rho_c", "must be >= 0, got " + std::to_string(q.rho_c));
  if (!(q.hard_margin >= 0.0) || !std::isfinite(q.hard_margin))
    throw InputError(q.source, "hard_margin", "must be finite and >= 0, got " + std::to_string(q.hard_margin));
  if (kind == PlannerKind::Geometric) {
    if (q.start.size() == 5 && (q.start[3] != 0.0 || q.start[4] != 0.0))
      throw InputError(q.source, "start", "geometric planner '" + q.planner + "' plans from rest; give x,y[,yaw]");
    if (q.model) throw InputError(q.source, "model", "is for control planners; '" + q.planner + "' is geometric");
    if (!q.via.empty())
      throw InputError(q.source, "via", "needs a control planner (the front end plans through the via points); '" +
                                            q.planner + "' is geometric");
  }
}

}  // namespace

PlanOutcome planQuery(const std::shared_ptr<const Costmap>& costmap, const RobotModel& robot, PlanQuery q) {
  registerPipelinePlanners();  // q.planner may be teb_refine
  const PlannerKind kind = PlannerRegistry::instance().entry(q.planner).kind;
  validate(q, kind);
  const bool geometric = kind == PlannerKind::Geometric;
  PlanOutcome out;
  out.planner = q.planner;
  // The planning model: the query's, or the planner parameter "model", else omni for Kinodynamic A*.
  ControlSetupParams setupParams;
  setupParams.rho = q.rho;
  setupParams.rho_c = q.rho_c;
  PlanningModel model = q.planner == kKinodynamicAStar ? PlanningModel::Omni : PlanningModel::Isotropic;
  if (!geometric) model = takePlanningModel(q.params, model, q.source);
  if (q.model) model = *q.model;
  setupParams.model = model;
  out.model = geometric ? (q.space == GeometricSpace::SE2 ? "se2" : "plane") : toString(model);

  const std::vector<double>& start = q.start;
  const std::vector<double>& goal = q.goal;
  const double svx = start.size() == 5 ? start[3] : 0.0, svy = start.size() == 5 ? start[4] : 0.0;
  // The hard constraint: the centre's threshold, and for "footprint" the footprint grown by the
  // margin at each state's yaw (the omni model's or the SE(2) space's).
  const std::uint8_t centreThreshold = centreCostThreshold(q.hard_constraint, *costmap, robot, q.hard_margin);
  std::shared_ptr<const FootprintChecker> heldFootprint;
  if (q.hard_constraint == HardConstraint::Footprint) {
    const bool hasYaw = geometric ? q.space == GeometricSpace::SE2 : model == PlanningModel::Omni;
    if (!hasYaw)
      throw InputError(q.source, "hard_constraint",
                       "'footprint' needs a planned yaw (the omni model, or --space se2 for geometric planners); '" +
                           q.planner + "' plans " + out.model);
    heldFootprint = std::make_shared<const FootprintChecker>(*costmap, grownFootprint(robot, q.hard_margin));
  }
  out.hard_constraint = q.hard_constraint;
  setupParams.cost_threshold = centreThreshold;
  setupParams.footprint = heldFootprint;
  const FootprintChecker footprint(*costmap, robot);
  PlanReportOptions reportOptions;
  if (start.size() >= 3) reportOptions.start_yaw = start[2];
  reportOptions.footprint = &footprint;
  PlanReport& report = out.report;
  ompl::base::PlannerPtr planner;
  if (geometric) {
    // Geometric planners: position (plane) or pose (SE(2)) only; the path is timed afterwards with
    // the trapezoidal profile under the robot's body-frame limits (heading along the path).
    GeometricSetupParams geometricParams;
    geometricParams.space = q.space;
    geometricParams.cost_threshold = centreThreshold;
    geometricParams.footprint = heldFootprint;
    const GeometricSetup setup = makeGeometricSetup(costmap, robot, geometricParams);
    setup.setStartAndGoal(start[0], start[1], start.size() >= 3 ? start[2] : 0.0, goal[0], goal[1],
                          goal.size() >= 3 ? goal[2] : 0.0, q.goal_tolerance, q.source);
    planner = setup.allocatePlanner(q.planner, q.params);
    setup.simple->setPlanner(planner);
    const SpeedLimits limits = SpeedLimits::fromRobot(robot, true);
    limits.validate(robot.source);
    report = solveAndReport(setup, q.time_limit, limits, reportOptions);
  } else {
    const ControlSetup setup = makeControlSetup(costmap, robot, setupParams);
    ControlQuery query;
    query.start_x = start[0], query.start_y = start[1], query.start_vx = svx, query.start_vy = svy;
    query.start_yaw = start.size() >= 3 ? start[2] : (std::hypot(svx, svy) > 1e-9 ? std::atan2(svy, svx) : 0.0);
    query.goal_x = goal[0], query.goal_y = goal[1];
    if (goal.size() >= 3) query.goal_yaw = goal[2];
    query.position_tolerance = q.goal_tolerance;
    setup.setQuery(query, q.source);
    planner = setup.allocatePlanner(q.planner, q.params);
    setup.simple->setPlanner(planner);
    report = q.via.empty() ? solveAndReport(setup, q.time_limit, reportOptions)
                           : planThroughViaPoints(setup, start, goal, q.via, q.goal_tolerance, q.time_limit,
                                                  reportOptions, q.source);
  }
  if (!report.solved()) throw NoSolutionError(report.reason.empty() ? "no path found" : report.reason);

  // The metrics of a trajectory that replaces the planner's (TEB's): measured anew.
  const auto remeasure = [&] {
    TrajectoryMetricsOptions metricsOptions;
    metricsOptions.rho = q.rho;
    metricsOptions.rho_c = q.rho_c;
    metricsOptions.footprint = &footprint;
    const TrajectoryMetrics m = measureTrajectory(report.trajectory, *costmap, metricsOptions);
    report.duration_s = m.duration;
    report.effort = m.effort;
    report.cost = m.kinodynamic_cost;
    report.length_m = m.length;
    report.trajectory_length_m = m.length;
    report.min_clearance_m = m.min_clearance;
  };
  // A plan-then-refine decorator (teb_refine, ...): its refined trajectory, with TEB's headings and
  // timing, is the output when it passed the problem's checks; else the inner path's, with the reason.
  const auto* refine = dynamic_cast<const TebRefinePlanner*>(planner.get());
  out.refiner = refine != nullptr;
  out.refined = refine != nullptr && refine->lastOutcome().refined;
  if (refine != nullptr && !out.refined) out.refine_reason = refine->lastOutcome().reason;
  if (out.refined) {
    out.teb_report = refine->lastOutcome().report;
    report.trajectory = refine->lastOutcome().trajectory;
    remeasure();
  }

  // Back end: the TEB post-optimizer refines the trajectory; the metrics are recomputed from it.
  if (q.teb) {
    out.teb = true;
    TebOptimizer optimizer(robot, *q.teb);
    optimizer.setCostmap(*costmap);
    TebTask task;
    task.via_points = q.via;
    if (start.size() >= 3) task.start_yaw = start[2];
    if (goal.size() >= 3) task.goal_yaw = goal[2];
    // The robot's measured state: the given start velocity, not turning; the goal at rest.
    task.start_velocity = PlanarVelocity{svx, svy, 0.0};
    task.goal_velocity = PlanarVelocity{};
    out.front_end = report.trajectory;
    optimizer.optimize(out.front_end, task);
    report.trajectory = optimizer.resampled(reportOptions.sample_dt);
    out.teb_report = optimizer.report();
    remeasure();
  }
  return out;
}

std::string planJson(const PlanOutcome& o) {
  const PlanReport& r = o.report;
  nlohmann::json j;
  j["status"] = toString(r.status);
  j["planner"] = o.planner;
  j["model"] = o.model;
  j["hard_constraint"] = toString(o.hard_constraint);
  j["planning_time_s"] = r.planning_time_s;
  j["duration_s"] = r.duration_s;
  j["effort"] = r.effort;
  j["cost"] = r.cost;
  j["length_m"] = r.length_m;
  j["trajectory_length_m"] = r.trajectory_length_m;
  j["min_clearance_m"] = r.min_clearance_m;
  j["expansions"] = r.expansions;
  j["samples"] = r.samples;
  j["goal_distance"] = r.goal_distance;
  if (!r.reason.empty()) j["reason"] = r.reason;
  if (o.teb || o.refined) j["teb"] = tebReportObject(o.teb_report);
  if (o.refiner) {
    j["refined"] = o.refined;
    if (!o.refined) j["refine_reason"] = o.refine_reason;
  }
  return j.dump(2);
}

std::string tebReportJson(const TebReport& report) { return tebReportObject(report).dump(2); }

}  // namespace kinonav
