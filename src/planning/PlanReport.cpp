#include "kinonav/planning/PlanReport.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/TrajectoryConversion.h"
#include "kinonav/planning/TrajectoryMetrics.h"

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace kinonav {

namespace {

const double* stateValues(const ob::State* s) { return s->as<ob::RealVectorStateSpace::StateType>()->values; }
const double* controlValues(const oc::Control* c) { return c->as<oc::RealVectorControlSpace::ControlType>()->values; }

std::string reasonFor(ob::PlannerStatus status, const ob::Planner* planner) {
  if (const auto* kastar = dynamic_cast<const KinodynamicAStar*>(planner)) {
    const SearchTermination t = kastar->lastTermination();
    if (t != SearchTermination::Solved && t != SearchTermination::NotRun) return toString(t);
  }
  // GridAStar ends its search early only when the grid has no path or time is up.
  if (status == ob::PlannerStatus::APPROXIMATE_SOLUTION && dynamic_cast<const GridAStar*>(planner) != nullptr)
    return "goal not reached: unreachable on the grid or time limit";
  switch (ob::PlannerStatus::StatusType(status)) {
    case ob::PlannerStatus::INVALID_START: return "start in collision";
    case ob::PlannerStatus::INVALID_GOAL: return "goal in collision";
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
    case ob::PlannerStatus::TIMEOUT: return "time limit";
    case ob::PlannerStatus::EXACT_SOLUTION: return "";
    default: return status.asString();
  }
}

/// status, reason and planner name, the same for control and geometric solves.
void setStatus(PlanReport& r, ob::PlannerStatus status, bool haveSolutionPath, const ob::PlannerPtr& planner) {
  r.planner = planner ? planner->getName() : "";
  const bool haveSolution = haveSolutionPath && (status == ob::PlannerStatus::EXACT_SOLUTION ||
                                                 status == ob::PlannerStatus::APPROXIMATE_SOLUTION);
  r.status = !haveSolution ? PlanStatus::None
                            : (status == ob::PlannerStatus::EXACT_SOLUTION ? PlanStatus::Exact : PlanStatus::Approximate);
  r.reason = reasonFor(status, planner.get());
  if (haveSolution && r.status == PlanStatus::Exact) r.reason.clear();
}

/// The size of the planner's graph, its "expansions INTEGER" property when it has one.
void setGraphSize(PlanReport& r, const ob::PlannerData& data) {
  r.samples = data.numVertices();
  const auto it = data.properties.find("expansions INTEGER");
  if (it != data.properties.end()) r.expansions = std::stoull(it->second);
}

/// (x, y) of an SE(2) state or the first two values of a real-vector state.
Eigen::Vector2d planarPoint(const ob::StateSpace& space, const ob::State* s) {
  if (dynamic_cast<const ob::SE2StateSpace*>(&space) != nullptr) {
    const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
    return {se2->getX(), se2->getY()};
  }
  const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
  return {v[0], v[1]};
}

/// Least clearance along \p samples: the footprint's (at the samples' yaw) when given, else the centre's.
double minClearance(const Trajectory& samples, const Costmap& costmap, const FootprintChecker* footprint) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const TrajectorySample& s : samples.samples())
    clearance = std::min(clearance, footprint != nullptr ? footprint->clearance(s.x, s.y, s.yaw, 10.0)
                                                         : costmap.distance(s.x, s.y));
  return clearance;
}

}  // namespace

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::None: return "none";
    case PlanStatus::Approximate: return "approximate";
    case PlanStatus::Exact: return "exact";
  }
  return "?";
}

PlanReport makePlanReport(const ControlSetup& setup, ob::PlannerStatus status, double planningTime,
                          const PlanReportOptions& options) {
  oc::SimpleSetup& ss = *setup.simple;
  PlanReport r;
  r.planning_time_s = planningTime;
  setStatus(r, status, ss.haveSolutionPath(), ss.getPlanner());
  const bool haveSolution = r.solved();

  const bool omni = setup.model == PlanningModel::Omni;
  // The search tree (and its size) from the planner's data.
  if (ss.getPlanner()) {
    oc::PlannerData data(ss.getSpaceInformation());
    ss.getPlanner()->getPlannerData(data);
    setGraphSize(r, data);
    std::vector<unsigned int> out;
    for (unsigned int i = 0; i < data.numVertices() && r.tree.size() < options.max_tree_edges; ++i) {
      out.clear();
      data.getEdges(i, out);
      const double* from = stateValues(data.getVertex(i).getState());
      for (unsigned int j : out) {
        const double* to = stateValues(data.getVertex(j).getState());
        const auto* edge = dynamic_cast<const oc::PlannerDataEdgeControl*>(&data.getEdge(i, j));
        std::vector<Eigen::Vector2d> curve;
        if (edge != nullptr && edge->getControl() != nullptr) {
          // Constant acceleration from the edge's start: a parabola, drawn with a few points.
          const double* u = controlValues(edge->getControl());
          const double d = edge->getDuration();
          const int k = std::max(2, static_cast<int>(std::ceil(d / 0.1)) + 1);
          for (int s = 0; s < k; ++s) {
            const double t = d * s / (k - 1);
            if (omni) {
              double y[6];
              OmniMotion::integrate(from, u, t, y);
              curve.emplace_back(y[0], y[1]);
            } else {
              curve.emplace_back(from[0] + from[2] * t + 0.5 * u[0] * t * t, from[1] + from[3] * t + 0.5 * u[1] * t * t);
            }
          }
        } else {
          curve = {Eigen::Vector2d(from[0], from[1]), Eigen::Vector2d(to[0], to[1])};
        }
        r.tree.push_back(std::move(curve));
      }
    }
  }
  if (!haveSolution) return r;

  const auto& path = ss.getSolutionPath();
  double startYaw = 0.0;
  if (options.start_yaw) {
    startYaw = *options.start_yaw;
  } else {
    const double* x = stateValues(path.getState(0));
    if (std::hypot(x[2], x[3]) > 1e-9) {
      startYaw = std::atan2(x[3], x[2]);
    } else {
      for (std::size_t k = 0; k < path.getControlCount(); ++k) {
        const double* u = controlValues(path.getControl(k));
        if (std::hypot(u[0], u[1]) > 1e-9) {
          startYaw = std::atan2(u[1], u[0]);
          break;
        }
      }
    }
  }
  r.trajectory = toTrajectory(path, options.sample_dt, startYaw);
  r.duration_s = path.length();
  r.effort = controlEffort(path);
  if (const auto* region = dynamic_cast<const ob::GoalRegion*>(ss.getGoal().get()))
    r.goal_distance = region->distanceGoal(path.getState(path.getStateCount() - 1));
  // Cost under the problem's objective, primitive by primitive (exact for the path's pieces).
  r.cost = 0.0;
  for (std::size_t k = 0; k < path.getControlCount(); ++k) {
    const double* x = stateValues(path.getState(k));
    const double* u = controlValues(path.getControl(k));
    r.cost += omni ? setup.objective->omniPrimitiveCost(x, u, path.getControlDuration(k))
                   : setup.objective->primitiveCost(x, x + 2, u, path.getControlDuration(k));
  }
  // Length and clearance from ~1 cm samples.
  const double fineDt = setup.max_speed > 0.0 ? 0.01 / setup.max_speed : 0.01;
  const Trajectory fine = toTrajectory(path, std::min(fineDt, options.sample_dt), startYaw);
  r.length_m = fine.length();
  r.min_clearance_m = minClearance(fine, *setup.costmap, options.footprint);
  r.trajectory_length_m = r.trajectory.length();
  return r;
}

PlanReport makePlanReport(const GeometricSetup& setup, ob::PlannerStatus status, double planningTime,
                          const SpeedLimits& limits, const PlanReportOptions& options) {
  og::SimpleSetup& ss = *setup.simple;
  PlanReport r;
  r.planning_time_s = planningTime;
  setStatus(r, status, ss.haveSolutionPath(), ss.getPlanner());
  if (ss.getPlanner()) {
    ob::PlannerData data(ss.getSpaceInformation());
    ss.getPlanner()->getPlannerData(data);
    setGraphSize(r, data);
    const ob::StateSpace& space = *ss.getStateSpace();
    std::vector<unsigned int> out;
    for (unsigned int i = 0; i < data.numVertices() && r.tree.size() < options.max_tree_edges; ++i) {
      out.clear();
      data.getEdges(i, out);
      for (unsigned int j : out)
        r.tree.push_back(
            {planarPoint(space, data.getVertex(i).getState()), planarPoint(space, data.getVertex(j).getState())});
    }
  }
  if (!r.solved()) return r;

  const og::PathGeometric& path = ss.getSolutionPath();
  const std::vector<Eigen::Vector2d> points = planarPoints(path);
  r.length_m = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) r.length_m += (points[i] - points[i - 1]).norm();
  r.cost = path.cost(ss.getProblemDefinition()->getOptimizationObjective()
                         ? ss.getProblemDefinition()->getOptimizationObjective()
                         : std::make_shared<ob::PathLengthOptimizationObjective>(ss.getSpaceInformation()))
               .value();
  if (const auto* region = dynamic_cast<const ob::GoalRegion*>(ss.getGoal().get()))
    r.goal_distance = region->distanceGoal(path.getState(path.getStateCount() - 1));

  TimeParameterizationOptions timing;
  timing.sample_period = options.sample_dt;
  r.trajectory = geometricPathTrajectory(path, limits, timing);
  r.duration_s = r.trajectory.duration();
  r.trajectory_length_m = r.trajectory.length();
  // Effort and clearance from ~1 cm samples of the same timing.
  timing.sample_period = std::min(options.sample_dt, 0.01 / limits.max_speed);
  const Trajectory fine = geometricPathTrajectory(path, limits, timing);
  TrajectoryMetricsOptions metrics;
  metrics.footprint = options.footprint;
  r.effort = measureTrajectory(fine, *setup.costmap, metrics).effort;
  r.min_clearance_m = minClearance(fine, *setup.costmap, options.footprint);
  return r;
}

PlanReport solveAndReport(const GeometricSetup& setup, double timeLimit, const SpeedLimits& limits,
                          const PlanReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.simple->solve(timeLimit);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return makePlanReport(setup, status, elapsed, limits, options);
}

PlanReport solveAndReport(const ControlSetup& setup, double timeLimit, const PlanReportOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const ob::PlannerStatus status = setup.simple->solve(timeLimit);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return makePlanReport(setup, status, elapsed, options);
}

}  // namespace kinonav
