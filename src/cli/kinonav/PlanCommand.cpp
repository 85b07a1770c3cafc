// kinonav plan: one planning query on a map for a robot (paper §III front end by default), with a
// trajectory CSV, a JSON summary and a picture of the costmap, the search tree and the trajectory.

#include "CommandLine.h"
#include "TebBackEnd.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/pipeline/PlanQuery.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/HardConstraint.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/render/MapCanvas.h"
#include "kinonav/render/PlanView.h"
#include "kinonav/render/ViewerPage.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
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

/// What the command line asks for, checked (the planner's kind and model aside: PlannerChoice).
struct PlanOptions {
  std::string mapPath, robotPath;
  std::vector<double> start, goal;
  std::string plannerName;
  std::map<std::string, std::string> plannerParams;
  double timeLimit = 0.0, goalTolerance = 0.0;
  ControlSetupParams setupParams;
  std::optional<HardConstraint> hardConstraint;  ///< --hard-constraint (none: the query's default)
  double hardMargin = 0.05;    ///< --hard-margin
  bool teb = false;  ///< --optimize teb
  std::vector<ViaPoint> via;
  TebConfig tebConfig;
  std::string outDir;
};

/// The planner's kind, space and planning model, from the options and the registry.
struct PlannerChoice {
  bool geometric = false;
  std::string spaceName;
  PlanningModel model = PlanningModel::Isotropic;
};

/// The command's usage, description and options.
CommandLine planCommandLine() {
  return CommandLine(
      "plan",
      "kinonav plan [--map YAML] [--robot YAML] --start X,Y[,YAW[,VX,VY]] --goal X,Y[,YAW] [--planner NAME]\n"
      "             [--model omni|isotropic] [--space plane|se2] [--time-limit S] [--anytime]\n"
      "             [--hard-constraint inscribed|circumscribed|footprint [--hard-margin M]]\n"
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
       {"anytime", "",
        "kinodynamic_astar: improve the first solution until the time limit (planner parameter anytime=1: lambda "
        "lowered step by step down to 1, reusing the search)"},
       {"goal-tolerance", "M", "goal position tolerance [m] (default 0.1)"},
       {"rho", "R", "time weight rho of eq. 5 (default 1)"},
       {"rho-c", "R", "soft collision weight rho_c of eq. 13 (default 5)"},
       {"hard-constraint", "NAME",
        "the front end's hard constraint: inscribed (default, the paper's: the centre's cell below 253, the corners kept "
        "off by rho_c), circumscribed (clear at any heading, plus the margin) or footprint (the footprint at the "
        "planned yaw clear by the margin: omni model or --space se2)"},
       {"hard-margin", "M", "with --hard-constraint circumscribed or footprint: clearance kept [m] (default 0.05)"},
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
}

/// The options, checked, with their defaults.
PlanOptions readOptions(const CommandLine& cl) {
  PlanOptions o;
  o.mapPath = cl.has("map") ? cl.value("map") : dataPath(kDefaultMap);
  o.robotPath = cl.has("robot") ? cl.value("robot") : dataPath(kDefaultRobot);
  const bool bare = !cl.has("start") && !cl.has("goal");
  if (!bare && (!cl.has("start") || !cl.has("goal"))) cl.fail("give both --start and --goal (or neither for the demo)");
  o.start = cl.has("start") ? cl.numberList("start", cl.value("start"), 2, 5, "X,Y[,YAW[,VX,VY]]")
                            : std::vector<double>{kDefaultStart[0], kDefaultStart[1]};
  if (o.start.size() == 4) cl.fail("option '--start': give X,Y, X,Y,YAW or X,Y,YAW,VX,VY, got '" + cl.value("start") + "'");
  o.goal = cl.has("goal") ? cl.numberList("goal", cl.value("goal"), 2, 3, "X,Y[,YAW]")
                          : std::vector<double>{kDefaultGoal[0], kDefaultGoal[1]};
  o.plannerName = cl.valueOr("planner", kDefaultPlanner);
  for (const std::string& kv : cl.values("param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) cl.fail("option '--param': expected KEY=VALUE, got '" + kv + "'");
    o.plannerParams[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (cl.has("anytime")) {
    if (o.plannerName != kDefaultPlanner)
      cl.fail("option '--anytime' is for kinodynamic_astar; '" + o.plannerName + "' does not have it");
    o.plannerParams["anytime"] = "1";
  }
  o.timeLimit = cl.positiveNumber("time-limit", 5.0);
  o.goalTolerance = cl.positiveNumber("goal-tolerance", 0.1);
  o.setupParams.rho = cl.positiveNumber("rho", o.setupParams.rho);
  o.setupParams.rho_c = cl.number("rho-c", o.setupParams.rho_c);
  if (o.setupParams.rho_c < 0.0) cl.fail("option '--rho-c': must be >= 0, got '" + cl.value("rho-c") + "'");
  if (cl.has("hard-constraint"))
    o.hardConstraint = hardConstraintFromString(cl.value("hard-constraint"), "command line", "--hard-constraint");
  o.hardMargin = cl.number("hard-margin", o.hardMargin);
  if (o.hardMargin < 0.0) cl.fail("option '--hard-margin': must be >= 0, got '" + cl.value("hard-margin") + "'");
  if (cl.has("hard-margin") && (!o.hardConstraint || *o.hardConstraint == HardConstraint::Inscribed))
    cl.fail("option '--hard-margin' needs --hard-constraint circumscribed or footprint");
  const std::string optimizer = cl.valueOr("optimize", "none");
  if (optimizer != "none" && optimizer != "teb")
    cl.fail("option '--optimize': unknown back end '" + optimizer + "' (available: none, teb)");
  o.teb = optimizer == "teb";
  if (!o.teb && (cl.has("teb-model") || cl.has("via") || cl.has("teb-param")))
    cl.fail("options '--teb-model', '--via' and '--teb-param' need --optimize teb");
  for (const std::string& text : cl.values("via")) o.via.push_back(TebTask::parseViaPoint(text, "option '--via'"));
  o.tebConfig = o.teb ? tebConfigFromOptions(cl.valueOr("teb-model", "auto"), cl.values("teb-param")) : TebConfig{};
  o.outDir = cl.valueOr("out", "");
  return o;
}

/// The planner's configuration: its kind from the registry, the space and the planning model
/// (which takes the planner parameter "model" out of \p plannerParams).
PlannerChoice choosePlanner(const CommandLine& cl, const std::string& plannerName, const std::vector<double>& start,
                            const std::vector<ViaPoint>& via, std::map<std::string, std::string>& plannerParams) {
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
  if (geometric && !via.empty())
    cl.fail("option '--via' needs a control planner (the front end plans through the via points); '" + plannerName +
            "' is geometric");
  return {geometric, spaceName, model};
}

/// The planning query the options describe.
PlanQuery makeQuery(const PlanOptions& o, const PlannerChoice& choice) {
  PlanQuery query;
  query.start = o.start;
  query.goal = o.goal;
  query.planner = o.plannerName;
  query.params = o.plannerParams;
  query.time_limit = o.timeLimit;
  query.goal_tolerance = o.goalTolerance;
  query.rho = o.setupParams.rho;
  query.rho_c = o.setupParams.rho_c;
  if (!choice.geometric) query.model = choice.model;
  query.space = choice.spaceName == "se2" ? GeometricSpace::SE2 : GeometricSpace::Plane;
  if (o.hardConstraint) query.hard_constraint = *o.hardConstraint;
  query.hard_margin = o.hardMargin;
  query.via = o.via;
  if (o.teb) query.teb = o.tebConfig;
  query.source = "command line";
  return query;
}

/// DIR/trajectory.csv, plan.json, plan.png and .svg, and (unless --no-html) view.html.
void writeOutputs(const PlanOptions& o, const PlanOutcome& outcome, const Costmap& costmap, const RobotModel& robot,
                  bool writeHtml) {
  const PlanReport& report = outcome.report;
  const TebReport& tebReport = outcome.teb_report;
  const Trajectory& frontEnd = outcome.front_end;
  const double maxSpeed = robot.max_vel_x;
  ensureDirectory(o.outDir);
  report.trajectory.writeCsv(o.outDir + "/trajectory.csv");
  writeFileAtomically(o.outDir + "/plan.json", planJson(outcome) + "\n");
  const std::string title =
      o.plannerName + (o.teb ? " + TEB (" + std::string(toString(tebReport.model)) + ")" : std::string()) + " on " +
      std::filesystem::path(o.mapPath).filename().string() + " (" + toString(report.status) + ")";
  if (o.teb) drawTebPlan(o.outDir + "/plan", costmap, robot, frontEnd, report.trajectory, o.start, o.goal, o.via, title, maxSpeed);
  else drawPlan(o.outDir + "/plan", costmap, robot, report, o.start, o.goal, title, maxSpeed);
  // The viewer page (an approximate solution is marked as such).
  if (writeHtml) {
    PlanViewInput view{&costmap, &robot, report.trajectory, frontEnd, o.start, o.goal, {}, title,
                       toString(report.status), report.reason, planJson(outcome)};
    for (const ViaPoint& v : o.via) view.via.push_back({v.x, v.y, v.yaw ? *v.yaw : std::nan(""), v.dwell});
    writeViewerPage(o.outDir + "/view.html", planViewJson(view), title);
  }
}

/// The summary on stdout: plan.json's text with --json, else a few lines.
void printSummary(const CommandLine& cl, const PlanOptions& o, const PlanOutcome& outcome, const RobotModel& robot) {
  const PlanReport& report = outcome.report;
  const TebReport& tebReport = outcome.teb_report;
  if (cl.has("json")) {
    std::cout << planJson(outcome) << "\n";
  } else {
    std::cout << "plan     " << o.plannerName << " on " << o.mapPath << " for " << robot.name << ": " << toString(report.status)
              << (report.reason.empty() ? "" : " (" + report.reason + ")") << " in "
              << fixed(report.planning_time_s * 1e3, 1) << " ms, " << report.expansions << " expansions, "
              << report.samples << " states\n"
              << "path     " << fixed(report.duration_s, 2) << " s, " << fixed(report.length_m, 2) << " m, effort "
              << fixed(report.effort, 3) << ", cost " << fixed(report.cost, 3) << ", min clearance "
              << fixed(report.min_clearance_m, 3) << " m\n";
    if (o.teb) std::cout << "teb      " << tebReport.summary();
    if (!o.outDir.empty())
      std::cout << "wrote    " << o.outDir << "/trajectory.csv, plan.json, plan.png, plan.svg"
                << (cl.has("no-html") ? "" : ", view.html") << "\n";
  }
}

int run(const std::vector<std::string>& args) {
  CommandLine cl = planCommandLine();
  if (!cl.parse(args)) return kExitOk;
  PlanOptions o = readOptions(cl);
  if (!cl.has("verbose")) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const PlannerChoice choice = choosePlanner(cl, o.plannerName, o.start, o.via, o.plannerParams);

  const OccupancyGrid grid = loadMap(o.mapPath);
  const RobotModel robot = RobotModel::fromYaml(o.robotPath);
  const auto costmap = std::make_shared<Costmap>(grid, robot, CostmapParams{});
  const PlanOutcome outcome = planQuery(costmap, robot, makeQuery(o, choice));
  const PlanReport& report = outcome.report;
  if (!o.outDir.empty()) writeOutputs(o, outcome, *costmap, robot, !cl.has("no-html"));
  printSummary(cl, o, outcome, robot);
  if (report.status != PlanStatus::Exact)
    throw NoSolutionError(report.reason + "; approximate path ends " + fixed(report.goal_distance, 2) +
                          " from the goal" + (o.outDir.empty() ? "" : " (outputs written)"));
  return kExitOk;
}

const CommandRegistrar registrar("plan", "plan a kinodynamic trajectory on a map (Kinodynamic A*), with pictures", run);

}  // namespace
}  // namespace kinonav::cli
