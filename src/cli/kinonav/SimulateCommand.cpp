// kinonav simulate: runs a closed-loop navigation scenario (global replanning, local TEB, lidar,
// costmap updates, a simulated quadruped or a robot behind the driver bridge) and writes what
// happened: run.json, run.csv, pictures and an animation.

#include "CommandLine.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/navigation/BridgeRobotBackend.h"
#include "kinonav/navigation/RunJson.h"
#include "kinonav/navigation/RunPictures.h"
#include "kinonav/navigation/RunView.h"
#include "kinonav/render/ViewerPage.h"
#include "kinonav/navigation/ScenarioRunner.h"

#include <nlohmann/json.hpp>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace kinonav::cli {

namespace {

constexpr const char* kDefaultScenario = "scenarios/default.yaml";

volatile std::sig_atomic_t gSignal = 0;
bool gStop = false;
extern "C" void onSignal(int) { gSignal = 1; }

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

int runSimulate(const std::vector<std::string>& args) {
  CommandLine cl(
      "simulate",
      "kinonav simulate [SCENARIO.yaml] [--out DIR] [--realtime] [--bridge HOST:PORT] [--planner NAME]\n"
      "                [--planner-param KEY=VALUE]... [--robot FILE]",
      "Runs a closed-loop navigation scenario: the global planner plans from the robot's state (with its\n"
      "velocity) to each goal and replans when the path is blocked, the robot deviates or the period\n"
      "elapses; the local planner re-optimises a TEB band over a horizon of the plan at the local rate;\n"
      "a tracker turns the band into velocity commands for a simulated quadruped (virtual time, or real\n"
      "time with --realtime) or, with --bridge, for kinonav-simrobot over UDP through the driver bridge.\n"
      "A lidar reveals obstacles the map does not have and moving obstacles; collisions are refereed\n"
      "against the true world. Writes DIR/run.json, DIR/run.csv (executed states), DIR/run.png and .svg,\n"
      "DIR/frames/frame_NNNN.png, DIR/run.gif, DIR/run_animation.svg and DIR/view.html (the viewer). Bare, runs\n"
      "scenarios/default.yaml. Exit code 0 when every goal was reached without collision, 3 when not.",
      {{"out", "DIR", "output folder (default out/simulate)"},
       {"realtime", "", "pace the simulation to the wall clock"},
       {"bridge", "HOST:PORT", "drive kinonav-simrobot at HOST:PORT through the bridge (real time)"},
       {"bridge-local", "HOST:PORT", "where the robot's state packets arrive (default 127.0.0.1:43897)"},
       {"planner", "NAME", "global planner from the registry (overrides the scenario's)"},
       {"planner-param", "KEY=VALUE",
        "global planner parameter, e.g. model=isotropic (overrides the scenario's planner.params)", true},
       {"local-planner", "KIND", "teb or none (follow the global plan as is; overrides the scenario's)"},
       {"robot", "FILE", "robot file (overrides the scenario's)"},
       {"time-limit", "S", "simulated seconds before the run is a timeout (overrides the scenario's)"},
       {"seed", "N", "seed of the lidar and robot noise (overrides the scenario's)"},
       {"frame-period", "S", "animation frame spacing in seconds (default 0.5; 0 = no frames)"},
       {"json", "", "print run.json's summary fields to stdout instead of the text summary"},
       {"no-html", "", "do not write DIR/view.html (the viewer page)"},
       {"verbose", "", "let OMPL's planners log what they do"}},
      "SCENARIO.yaml");
  if (!cl.parse(args)) return kExitOk;
  const std::string scenarioPath = cl.positional().empty() ? dataPath(kDefaultScenario) : cl.positional().front();
  const std::string out = cl.valueOr("out", "out/simulate");
  const double framePeriod = cl.number("frame-period", 0.5);
  if (framePeriod < 0.0) cl.fail("option '--frame-period': must be >= 0, got '" + cl.value("frame-period") + "'");
  if (cl.has("bridge") && cl.has("realtime")) cl.fail("--bridge always runs in real time: drop --realtime");
  if (cl.has("bridge-local") && !cl.has("bridge")) cl.fail("--bridge-local needs --bridge");

  // Planner failures inside the loop are events in run.json; OMPL's own messages only on request.
  if (!cl.has("verbose")) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  Scenario scenario = Scenario::fromYaml(scenarioPath);
  if (cl.has("planner")) scenario.planner.name = cl.value("planner");
  for (const std::string& kv : cl.values("planner-param")) {
    const auto eq = kv.find('=');
    if (eq == std::string::npos || eq == 0) cl.fail("option '--planner-param': expected KEY=VALUE, got '" + kv + "'");
    scenario.planner.params[kv.substr(0, eq)] = kv.substr(eq + 1);
  }
  if (cl.has("local-planner")) {
    scenario.local.kind = cl.value("local-planner");
    if (scenario.local.kind != "teb" && scenario.local.kind != "none")
      cl.fail("option '--local-planner': expected 'teb' or 'none', got '" + scenario.local.kind + "'");
  }
  if (cl.has("robot")) {
    scenario.robot_path = cl.value("robot");
    if (!isRegularFile(scenario.robot_path))
      cl.fail("option '--robot': no such file '" + scenario.robot_path + "'");
  }
  if (cl.has("time-limit")) scenario.time_limit = cl.positiveNumber("time-limit", scenario.time_limit);
  if (cl.has("seed")) {
    const int seed = cl.integer("seed", 0);
    if (seed < 0) cl.fail("option '--seed': must be >= 0, got '" + cl.value("seed") + "'");
    scenario.seed = static_cast<std::uint64_t>(seed);
  }

  ScenarioRunOptions options;
  options.realtime = cl.has("realtime");
  options.frame_period = framePeriod;
  if (cl.has("bridge")) {
    const std::string endpoint = cl.value("bridge");
    const bridge::Ipv4Endpoint robotEndpoint = BridgeRobotBackend::parseEndpoint(endpoint, "--bridge");
    BridgeRobotBackendParams bp;
    if (cl.has("bridge-local")) bp.local = BridgeRobotBackend::parseEndpoint(cl.value("bridge-local"), "--bridge-local");
    options.make_backend = [robotEndpoint, bp](const Scenario& s, const RobotModel& robot) {
      auto backend = std::make_unique<BridgeRobotBackend>(robot, robotEndpoint, PlanarPose{s.start.x, s.start.y, s.start.yaw}, bp);
      backend->waitForOdometry();
      return backend;
    };
  }
  // Progress on a terminal, at most five times a second of wall time.
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  auto lastPrint = std::chrono::steady_clock::now() - std::chrono::seconds(1);
  if (terminal) {
    options.progress = [&](double t, const Navigator& nav) {
      const auto now = std::chrono::steady_clock::now();
      if (now - lastPrint < std::chrono::milliseconds(200)) return;
      lastPrint = now;
      std::cerr << "\r  t = " << fixed(t, 1) << " s  goal " << std::min(nav.goalIndex() + 1, nav.goals().size()) << "/"
                << nav.goals().size() << "  " << toString(nav.status()) << "  plans " << nav.replans() << "   "
                << std::flush;
    };
    options.progress_period = 0.5;
  }
  gSignal = 0;
  gStop = false;
  auto previousInt = std::signal(SIGINT, onSignal);
  auto previousTerm = std::signal(SIGTERM, onSignal);
  options.stop = &gStop;
  const auto wrappedProgress = options.progress;
  options.progress = [&](double t, const Navigator& nav) {
    if (gSignal) gStop = true;
    if (wrappedProgress) wrappedProgress(t, nav);
  };
  options.progress_period = terminal ? 0.5 : 0.1;

  const auto wallStart = std::chrono::steady_clock::now();
  ScenarioRun run;
  try {
    run = runScenario(scenario, options);
  } catch (...) {
    std::signal(SIGINT, previousInt);
    std::signal(SIGTERM, previousTerm);
    throw;
  }
  std::signal(SIGINT, previousInt);
  std::signal(SIGTERM, previousTerm);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wallStart).count();
  if (terminal) std::cerr << "\r" << std::string(70, ' ') << "\r";

  ensureDirectory(out);
  const nlohmann::json j = nlohmann::json::parse(runJson(run, scenarioPath));
  writeFileAtomically(out + "/run.json", j.dump(2) + "\n");
  run.report.executed.writeCsv(out + "/run.csv");
  RunPictureInput pictures;
  pictures.world = &run.world;
  pictures.robot = &run.robot;
  pictures.report = &run.report;
  pictures.plans = &run.plans;
  pictures.goals = run.scenario.goals;
  pictures.start = run.scenario.start;
  pictures.title = std::filesystem::path(scenarioPath).filename().string() + ": " + run.global_planner + " + " +
                   run.local_planner + (run.report.success ? "" : run.report.arrived ? " (collision)" : " (not arrived)");
  const std::size_t frames = writeRunPictures(pictures, out);
  if (!cl.has("no-html")) writeViewerPage(out + "/view.html", runViewJson(run, pictures.title, j.dump()), pictures.title);

  const SimulationReport& r = run.report;
  if (cl.has("json")) {
    nlohmann::json s = j;
    s.erase("cycles");
    s.erase("events");
    std::cout << s.dump(2) << "\n";
  } else {
    std::cout << "scenario     " << scenarioPath << "\n"
              << "planners     " << run.global_planner << " + " << run.local_planner << " on " << run.backend << "\n"
              << "result       " << (r.success ? "success" : r.arrived ? "arrived WITH COLLISIONS" : r.timeout ? "timeout" : "stopped")
              << " after " << fixed(r.total_time_s, 2) << " s (" << fixed(wall, 2) << " s wall)\n"
              << "effort J     " << fixed(r.effort, 4) << "   length " << fixed(r.length_m, 2) << " m   min clearance "
              << fixed(r.min_clearance_m, 3) << " m\n"
              << "collisions   " << r.collisions << "   replans " << r.replans << "   planner failures "
              << r.planner_failures << "   evasions " << r.evasions << "\n"
              << "compute p95  global " << fixed(1e3 * r.global_s.p95, 1) << " ms, local " << fixed(1e3 * r.local_s.p95, 1)
              << " ms, costmap " << fixed(1e3 * r.costmap_s.p95, 1) << " ms, cycle " << fixed(1e3 * r.cycle_s.p95, 1)
              << " ms (period " << fixed(1e3 * r.cycle_period_s, 0) << " ms)\n"
              << "cpu p95      global " << fixed(1e3 * r.global_cpu.p95, 1) << " ms, local " << fixed(1e3 * r.local_cpu.p95, 1)
              << " ms, costmap " << fixed(1e3 * r.costmap_cpu.p95, 1) << " ms, cycle " << fixed(1e3 * r.cycle_cpu.p95, 1)
              << " ms (this thread's CPU time)\n";
    if (!r.error.empty()) std::cout << "last error   " << r.error << "\n";
    std::cout << "wrote        " << out << "/run.json, run.csv, run.png, run.svg, " << (frames > 0 ? "run.gif, " : "")
              << "run_animation.svg, " << (cl.has("no-html") ? "" : "view.html, ") << "frames/ (" << frames << " frames)\n";
  }
  return r.success ? kExitOk : kExitNoSolution;
}

const CommandRegistrar registrar("simulate", "closed-loop navigation: replanning, local TEB, lidar, simulated robot",
                                 runSimulate);

}  // namespace

}  // namespace kinonav::cli
