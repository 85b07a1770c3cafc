// kinonav plan: one planning query on a map for a robot (paper §III front end by default), with a
// trajectory CSV, a JSON summary and a picture of the costmap, the search tree and the trajectory.

#include "CommandLine.h"
#include "TebBackEnd.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/TebRefinePlanner.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryMetrics.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/render/PlanView.h"
#include "kinonav/render/ViewerPage.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/util/Console.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <array>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kinonav::cli {
namespace {

constexpr const char* kDefaultMap = "maps/polygon_world_30m.yaml";
constexpr const char* kDefaultRobot = "robots/jueying_mini.yaml";
constexpr const char* kDefaultPlanner = "kinodynamic_astar";
// Defaults on the bundled map: the two corners its generator keeps free.
constexpr double kDefaultStart[2] = {2.2, 2.2};
constexpr double kDefaultGoal[2] = {27.8, 27.8};

std::string fixed(double v, int decimals) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// The planner by name from the registry; Kinodynamic A* first takes what the setup knows (speed
/// bound, collision resolution), then the user's "key=value" parameters (which may override it).
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const ControlSetup& setup, const RobotModel& robot,
                                       const std::map<std::string, std::string>& params) {
  ompl::base::PlannerPtr planner = PlannerRegistry::instance().allocate(name, setup.simple->getSpaceInformation());
  if (auto* kastar = dynamic_cast<KinodynamicAStar*>(planner.get())) setup.configure(*kastar);
  if (auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get())) {
    refine->setRobot(robot);
    refine->configureFor(setup);
  }
  PlannerRegistry::applyParameters(*planner, params, name);
  return planner;
}

/// A geometric planner by name; the setup configures it (GridAStar's cells) before the user's parameters.
ompl::base::PlannerPtr allocatePlanner(const std::string& name, const GeometricSetup& setup, const RobotModel& robot,
                                       const std::map<std::string, std::string>& params) {
  ompl::base::PlannerPtr planner = PlannerRegistry::instance().allocate(name, setup.simple->getSpaceInformation());
  if (auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get())) {
    refine->setRobot(robot);
    refine->configureFor(setup);
  } else {
    setup.configure(*planner);
  }
  PlannerRegistry::applyParameters(*planner, params, name);
  return planner;
}

nlohmann::json toJson(const PlanReport& r, const std::string& plannerName, const std::string& model) {
  nlohmann::json j;
  j["status"] = r.status;
  j["planner"] = plannerName;
  j["model"] = model;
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
  return j;
}

void drawPlan(const std::string& base, const Costmap& costmap, const RobotModel& robot, const PlanReport& r,
              const std::vector<double>& start, const std::vector<double>& goal, const std::string& title,
              double maxSpeed) {
  MapCanvas canvas(costmap.grid(), MapCanvas::fitScale(costmap.grid(), 1000));
  canvas.setTitle(title);
  canvas.drawCostmap(costmap);
  canvas.drawTree(r.tree);
  if (!r.trajectory.empty()) {
    canvas.drawFootprints(robot, r.trajectory, std::max<int>(1, static_cast<int>(r.trajectory.size() / 12)));
    canvas.drawTrajectory(r.trajectory, true, maxSpeed);
  }
  const double nan = std::nan("");
  canvas.drawMarker(start[0], start[1], start.size() >= 3 ? start[2] : nan, MarkerKind::Start, "start");
  canvas.drawMarker(goal[0], goal[1], goal.size() >= 3 ? goal[2] : nan, MarkerKind::Goal, "goal");
  canvas.save(base + ".png");
  canvas.save(base + ".svg");
}

/// The front end from the start through each via point (reached at rest) to the goal: one plan
/// per leg, joined into one trajectory (times continued, the legs' search trees together).
PlanReport planThroughViaPoints(const ControlSetup& setup, const std::vector<double>& start,
                                const std::vector<double>& goal, const std::vector<ViaPoint>& via, double goalTolerance,
                                double timeLimit, PlanReportOptions options) {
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
    setup.setQuery(query, "option '--via'");
    setup.simple->getProblemDefinition()->clearSolutionPaths();
    setup.simple->getPlanner()->clear();
    PlanReport part = solveAndReport(setup, timeLimit, options);
    if (!part.solved() || part.status != "exact")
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

int run(const std::vector<std::string>& args) {
  CommandLine cl(
      "plan",
      "kinonav plan [--map YAML] [--robot YAML] --start X,Y[,YAW[,VX,VY]] --goal X,Y[,YAW] [--planner NAME]\n"
      "             [--model omni|isotropic] [--space plane|se2] [--time-limit S]\n"
      "             [--optimize teb [--teb-model omni|diff] [--via X,Y[,YAW[,DWELL]]]...]\n"
      "             [--out DIR] [--json]",
      "Plans a trajectory from start to goal (at rest) with Kinodynamic A* (paper §III): constant-\n"
      "acceleration primitives with the OBVP heuristic, hard collision constraint on the costmap and\n"
      "soft collision cost. Prints a summary; with --out writes DIR/trajectory.csv (every 0.05 s:\n"
      "t,x,y,yaw,vx,vy,wz,ax,ay), DIR/plan.json, DIR/plan.png + .svg and DIR/view.html. Called bare it plans across\n"
      "the bundled map. --model omni (the default for kinodynamic_astar) plans x, y and yaw within the\n"
      "robot file's body-frame limits (forward, backward, lateral, yaw rate and their accelerations),\n"
      "from the start yaw (default: along the start velocity, else 0) to the goal yaw (default: any);\n"
      "--model isotropic is the paper's model: x, y at max_vel_x in any direction, yaw following the\n"
      "direction of travel, the goal yaw drawn only. Exit 0 when the goal is reached; exit 3 (with the reason) when there\n"
      "is no solution, and also for an approximate one, whose outputs are still written.\n"
      "With --optimize teb the Timed Elastic Band post-optimizer (paper §IV) refines the plan: yaw,\n"
      "robot-frame limits, footprint clearance, via points (the front end plans through them, the\n"
      "band faces YAW and holds still DWELL seconds there); the outputs are the refined trajectory,\n"
      "and the picture adds the footprint along it and its velocity profile against the limits.\n"
      "A geometric --planner (grid_astar, rrtstar, ...) plans position only (or SE(2) poses with --space\n"
      "se2) from rest; its path is timed by a trapezoidal speed profile under the robot's limits, heading\n"
      "along the path. length_m in plan.json is the planned path's length (trajectory_length_m the\n"
      "timed trajectory's, whose corners are blended).",
      {{"map", "FILE", std::string("map file: ROS map_server YAML or MovingAI .map (default ") + kDefaultMap + ")"},
       {"robot", "FILE", std::string("robot file (default ") + kDefaultRobot + ")"},
       {"start", "X,Y[,YAW[,VX,VY]]", "start pose [m, rad] and world-frame velocity [m/s] (default 2.2,2.2)"},
       {"goal", "X,Y[,YAW]", "goal position [m] (reached at rest) (default 27.8,27.8)"},
       {"planner", "NAME",
        "planner from the registry: control (kinodynamic_astar (default), sst, rrt, est, ...) or geometric "
        "(grid_astar, rrtstar, prmstar, ...)"},
       {"space", "NAME", "geometric planners: plane (default: the centre on the costmap) or se2 (the footprint at each pose)"},
       {"param", "KEY=VALUE", "planner parameter, e.g. lambda_heuristic=1.5 (repeatable)", true},
       {"time-limit", "S", "planning time limit [s] (default 5)"},
       {"goal-tolerance", "M", "goal position tolerance [m] (default 0.1)"},
       {"rho", "R", "time weight rho of eq. 5 (default 1)"},
       {"rho-c", "R", "soft collision weight rho_c of eq. 13 (default 5)"},
       {"optimize", "NAME", "back end after the front end: none (default) or teb"},
       {"model", "NAME",
        "control planners' planning model: omni (default for kinodynamic_astar: the robot's body-frame limits) or "
        "isotropic (the paper's; default for the other control planners)"},
       {"teb-model", "NAME", "with --optimize teb: auto (default: omni if the robot strafes), omni or diff"},
       {"via", "X,Y[,YAW[,DWELL]]", "with --optimize teb: a via point, in order (repeatable)", true},
       {"teb-param", "KEY=VALUE", "with --optimize teb: a TEB parameter, e.g. no_inner_iterations=10 (repeatable)", true},
       {"out", "DIR", "write trajectory.csv, plan.json, plan.png and plan.svg into DIR"},
       {"json", "", "print the plan summary as JSON"},
       {"no-html", "", "with --out: do not write DIR/view.html (the viewer page)"},
       {"verbose", "", "show OMPL's log"}});
  if (!cl.parse(args)) return kExitOk;

  const std::string mapPath = cl.has("map") ? cl.value("map") : dataPath(kDefaultMap);
  const std::string robotPath = cl.has("robot") ? cl.value("robot") : dataPath(kDefaultRobot);
  const bool bare = !cl.has("start") && !cl.has("goal");
  if (!bare && (!cl.has("start") || !cl.has("goal"))) cl.fail("give both --start and --goal (or neither for the demo)");
  const std::vector<double> start = cl.has("start") ? cl.numberList("start", cl.value("start"), 2, 5, "X,Y[,YAW[,VX,VY]]")
                                                    : std::vector<double>{kDefaultStart[0], kDefaultStart[1]};
  if (start.size() == 4) cl.fail("option '--start': give X,Y, X,Y,YAW or X,Y,YAW,VX,VY, got '" + cl.value("start") + "'");
  const std::vector<double> goal = cl.has("goal") ? cl.numberList("goal", cl.value("goal"), 2, 3, "X,Y[,YAW]")
                                                  : std::vector<double>{kDefaultGoal[0], kDefaultGoal[1]};
  const std::string plannerName = cl.valueOr("planner", kDefaultPlanner);
  std::map<std::string, std::string> plannerParams;
  for (const std::string& kv : cl.values("param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) cl.fail("option '--param': expected KEY=VALUE, got '" + kv + "'");
    plannerParams[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  const double timeLimit = cl.positiveNumber("time-limit", 5.0);
  const double goalTolerance = cl.positiveNumber("goal-tolerance", 0.1);
  ControlSetupParams setupParams;
  setupParams.rho = cl.positiveNumber("rho", setupParams.rho);
  setupParams.rho_c = cl.number("rho-c", setupParams.rho_c);
  if (setupParams.rho_c < 0.0) cl.fail("option '--rho-c': must be >= 0, got '" + cl.value("rho-c") + "'");
  const std::string optimizer = cl.valueOr("optimize", "none");
  if (optimizer != "none" && optimizer != "teb")
    cl.fail("option '--optimize': unknown back end '" + optimizer + "' (available: none, teb)");
  const bool teb = optimizer == "teb";
  if (!teb && (cl.has("teb-model") || cl.has("via") || cl.has("teb-param")))
    cl.fail("options '--teb-model', '--via' and '--teb-param' need --optimize teb");
  std::vector<ViaPoint> via;
  for (const std::string& text : cl.values("via")) via.push_back(TebTask::parseViaPoint(text, "option '--via'"));
  const TebConfig tebConfig = teb ? tebConfigFromOptions(cl.valueOr("teb-model", "auto"), cl.values("teb-param")) : TebConfig{};
  const std::string outDir = cl.valueOr("out", "");
  if (!cl.has("verbose")) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

  const PlannerKind kind = PlannerRegistry::instance().entry(plannerName).kind;
  const bool geometric = kind == PlannerKind::Geometric;
  const std::string spaceName = cl.valueOr("space", "plane");
  if (spaceName != "plane" && spaceName != "se2")
    cl.fail("option '--space': expected plane or se2, got '" + spaceName + "'");
  if (!geometric && cl.has("space"))
    cl.fail("option '--space' is for geometric planners; '" + plannerName + "' is a control planner");
  if (geometric && start.size() == 5 && (start[3] != 0.0 || start[4] != 0.0))
    cl.fail("option '--start': geometric planner '" + plannerName + "' plans from rest; give X,Y[,YAW]");
  if (geometric && cl.has("model"))
    cl.fail("option '--model' is for control planners; '" + plannerName + "' is geometric (see --space)");
  // The planning model: --model, or the planner parameter "model", else omni for Kinodynamic A*.
  PlanningModel model = plannerName == kDefaultPlanner ? PlanningModel::Omni : PlanningModel::Isotropic;
  if (!geometric) model = takePlanningModel(plannerParams, model, "option '--param'");
  if (cl.has("model")) model = planningModelFromString(cl.value("model"), "command line", "--model");
  setupParams.model = model;
  if (geometric && !via.empty())
    cl.fail("option '--via' needs a control planner (the front end plans through the via points); '" + plannerName +
            "' is geometric");

  const OccupancyGrid grid = loadMap(mapPath);
  const RobotModel robot = RobotModel::fromYaml(robotPath);
  const auto costmap = std::make_shared<Costmap>(grid, robot, CostmapParams{});
  const double svx = start.size() == 5 ? start[3] : 0.0, svy = start.size() == 5 ? start[4] : 0.0;
  const FootprintChecker footprint(*costmap, robot);
  PlanReportOptions reportOptions;
  if (start.size() >= 3) reportOptions.start_yaw = start[2];
  reportOptions.footprint = &footprint;
  PlanReport report;
  ompl::base::PlannerPtr planner;
  if (geometric) {
    // Geometric planners: position (plane) or pose (SE(2)) only; the path is timed afterwards with
    // the trapezoidal profile under the robot's body-frame limits (heading along the path).
    GeometricSetupParams geometricParams;
    geometricParams.space = spaceName == "se2" ? GeometricSpace::SE2 : GeometricSpace::Plane;
    const GeometricSetup setup = makeGeometricSetup(costmap, robot, geometricParams);
    setup.setStartAndGoal(start[0], start[1], start.size() >= 3 ? start[2] : 0.0, goal[0], goal[1],
                          goal.size() >= 3 ? goal[2] : 0.0, goalTolerance, "command line");
    planner = allocatePlanner(plannerName, setup, robot, plannerParams);
    setup.simple->setPlanner(planner);
    const SpeedLimits limits = SpeedLimits::fromRobot(robot, true);
    limits.validate(robotPath);
    report = solveAndReport(setup, timeLimit, limits, reportOptions);
  } else {
    const ControlSetup setup = makeControlSetup(costmap, robot, setupParams);
    ControlQuery query;
    query.start_x = start[0], query.start_y = start[1], query.start_vx = svx, query.start_vy = svy;
    query.start_yaw = start.size() >= 3 ? start[2] : (std::hypot(svx, svy) > 1e-9 ? std::atan2(svy, svx) : 0.0);
    query.goal_x = goal[0], query.goal_y = goal[1];
    if (goal.size() >= 3) query.goal_yaw = goal[2];
    query.position_tolerance = goalTolerance;
    setup.setQuery(query, "command line");
    planner = allocatePlanner(plannerName, setup, robot, plannerParams);
    setup.simple->setPlanner(planner);
    report = via.empty() ? solveAndReport(setup, timeLimit, reportOptions)
                         : planThroughViaPoints(setup, start, goal, via, goalTolerance, timeLimit, reportOptions);
  }
  if (!report.solved()) throw NoSolutionError(report.reason.empty() ? "no path found" : report.reason);
  const std::string modelName = geometric ? spaceName : toString(model);
  const double maxSpeed = robot.max_vel_x;

  // The metrics of a trajectory that replaces the planner's (TEB's): measured anew.
  const auto remeasure = [&] {
    TrajectoryMetricsOptions metricsOptions;
    metricsOptions.rho = setupParams.rho;
    metricsOptions.rho_c = setupParams.rho_c;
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
  const bool refined = refine != nullptr && refine->lastOutcome().refined;
  TebReport tebReport;
  if (refined) {
    tebReport = refine->lastOutcome().report;
    report.trajectory = refine->lastOutcome().trajectory;
    remeasure();
  }

  // Back end: the TEB post-optimizer refines the trajectory before anything is written; the
  // metrics are recomputed from the refined trajectory.
  Trajectory frontEnd;
  if (teb) {
    TebOptimizer optimizer(robot, tebConfig);
    optimizer.setCostmap(*costmap);
    TebTask task;
    task.via_points = via;
    if (start.size() >= 3) task.start_yaw = start[2];
    if (goal.size() >= 3) task.goal_yaw = goal[2];
    // The robot's measured state: the given start velocity, not turning; the goal at rest.
    task.start_velocity = PlanarVelocity{svx, svy, 0.0};
    task.goal_velocity = PlanarVelocity{};
    frontEnd = report.trajectory;
    optimizer.optimize(frontEnd, task);
    report.trajectory = optimizer.resampled(reportOptions.sample_dt);
    tebReport = optimizer.report();
    remeasure();
  }
  const auto addRefinement = [&](nlohmann::json& json) {
    if (teb || refined) json["teb"] = tebReportJson(tebReport);
    if (refine != nullptr) {
      json["refined"] = refined;
      if (!refined) json["refine_reason"] = refine->lastOutcome().reason;
    }
  };

  if (!outDir.empty()) {
    ensureDirectory(outDir);
    report.trajectory.writeCsv(outDir + "/trajectory.csv");
    nlohmann::json json = toJson(report, plannerName, modelName);
    addRefinement(json);
    writeFileAtomically(outDir + "/plan.json", json.dump(2) + "\n");
    const std::string title =
        plannerName + (teb ? " + TEB (" + std::string(toString(tebReport.model)) + ")" : std::string()) + " on " +
        std::filesystem::path(mapPath).filename().string() + " (" + report.status + ")";
    if (teb) drawTebPlan(outDir + "/plan", *costmap, robot, frontEnd, report.trajectory, start, goal, via, title, maxSpeed);
    else drawPlan(outDir + "/plan", *costmap, robot, report, start, goal, title, maxSpeed);
    // The viewer page (an approximate solution is marked as such).
    if (!cl.has("no-html")) {
      PlanViewInput view{costmap.get(), &robot, report.trajectory, frontEnd, start, goal, {}, title, report.status, report.reason, json.dump()};
      for (const ViaPoint& v : via) view.via.push_back({v.x, v.y, v.yaw ? *v.yaw : std::nan(""), v.dwell});
      writeViewerPage(outDir + "/view.html", planViewJson(view), title);
    }
  }
  if (cl.has("json")) {
    nlohmann::json json = toJson(report, plannerName, modelName);
    addRefinement(json);
    std::cout << json.dump(2) << "\n";
  } else {
    std::cout << "plan     " << plannerName << " on " << mapPath << " for " << robot.name << ": " << report.status
              << (report.reason.empty() ? "" : " (" + report.reason + ")") << " in "
              << fixed(report.planning_time_s * 1e3, 1) << " ms, " << report.expansions << " expansions, "
              << report.samples << " states\n"
              << "path     " << fixed(report.duration_s, 2) << " s, " << fixed(report.length_m, 2) << " m, effort "
              << fixed(report.effort, 3) << ", cost " << fixed(report.cost, 3) << ", min clearance "
              << fixed(report.min_clearance_m, 3) << " m\n";
    if (teb) std::cout << "teb      " << tebReport.summary();
    if (!outDir.empty())
      std::cout << "wrote    " << outDir << "/trajectory.csv, plan.json, plan.png, plan.svg"
                << (cl.has("no-html") ? "" : ", view.html") << "\n";
  }
  if (report.status != "exact")
    throw NoSolutionError(report.reason + "; approximate path ends " + fixed(report.goal_distance, 2) +
                          " from the goal" + (outDir.empty() ? "" : " (outputs written)"));
  return kExitOk;
}

const CommandRegistrar registrar("plan", "plan a kinodynamic trajectory on a map (Kinodynamic A*), with pictures", run);

}  // namespace
}  // namespace kinonav::cli
