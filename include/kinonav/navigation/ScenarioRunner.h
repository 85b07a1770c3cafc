#pragma once
/// \file
/// Everything a scenario needs, assembled and run: the known map and the true world, the robot,
/// lidar, costmap updater, global planner (registry), local planner (TEB), navigator and robot
/// backend; what `kinonav simulate` and the navigation tests call.

#include "kinonav/navigation/GlobalPlanner.h"
#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/navigation/Navigator.h"
#include "kinonav/navigation/RobotBackend.h"
#include "kinonav/navigation/Scenario.h"
#include "kinonav/navigation/Simulation.h"
#include "kinonav/optimization/TebConfig.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kinonav {

struct ScenarioRunOptions {
  bool realtime = false;          ///< pace the simulated robot to the wall clock
  double frame_period = 0.5;      ///< animation frames [s]; 0 = none
  double settle_time = 0.0;       ///< keep simulating this long after arrival [s]
  /// Replace the scenario's planner (tests inject failing ones); nullptr = from the scenario.
  std::function<std::unique_ptr<GlobalPlanner>(const Scenario&, const RobotModel&)> make_global;
  /// Replace the scenario's local planner; nullptr = from the scenario.
  std::function<std::unique_ptr<LocalPlanner>(const Scenario&, const RobotModel&)> make_local;
  /// Drive this robot instead of a SimulatedQuadruped (the bridge); nullptr = simulate.
  std::function<std::unique_ptr<RobotBackend>(const Scenario&, const RobotModel&)> make_backend;
  std::function<void(double, const Navigator&)> progress;  ///< called every progress_period loop seconds
  double progress_period = 1.0;
  const bool* stop = nullptr;  ///< set to true to end the run early
};

/// A finished run with everything needed to report and draw it.
struct ScenarioRun {
  Scenario scenario;
  RobotModel robot;
  SimWorld world;
  SimulationReport report;
  std::vector<Trajectory> plans;       ///< every global plan adopted
  std::vector<NavigatorEvent> events;
  std::vector<CycleRecord> cycles;
  std::string global_planner;
  std::string local_planner;
  std::string backend;
};

/// The scenario's TEB settings applied to TebConfig's defaults (InputError naming the field), with
/// local_planner.time_budget as the optimizer's wall-clock budget when the loop runs in real time
/// (in virtual time none: the iteration counts bound the work and runs are reproducible).
TebConfig tebConfigOf(const Scenario& scenario, bool realTime);
/// The scenario's global planner from the registry (see RegistryGlobalPlanner).
std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const Scenario& scenario, const RobotModel& robot);
/// The scenario's local planner: TebLocalPlanner, or PlanFollower for kind "none".
std::unique_ptr<LocalPlanner> makeLocalPlanner(const Scenario& scenario, const RobotModel& robot, bool realTime);

/// Loads the map and robot, builds the world and the stack, runs to the end. Bad input is an
/// InputError; planner failures are reported in the result, never thrown.
ScenarioRun runScenario(const Scenario& scenario, const ScenarioRunOptions& options = {});

}  // namespace kinonav
