#include "kinonav/navigation/ScenarioRunner.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/navigation/RegistryGlobalPlanner.h"
#include "kinonav/navigation/SimulatedRobotBackend.h"
#include "kinonav/navigation/PlanFollower.h"
#include "kinonav/navigation/TebLocalPlanner.h"

#include <cmath>
#include <sstream>
#include <string>

namespace kinonav {

TebConfig tebConfigOf(const Scenario& scenario, bool realTime) {
  TebConfig config;
  for (const auto& [key, value] : scenario.local.teb) config.set(key, value, scenario.source + ": field 'teb." + key + "'");
  // In virtual time the loop waits for the optimizer anyway, and a wall-clock budget would only make
  // runs depend on the machine's load: the iteration counts bound the work instead.
  config.time_budget = realTime ? scenario.local.time_budget : 0.0;
  config.validate(scenario.source + ": teb");
  return config;
}

std::unique_ptr<GlobalPlanner> makeGlobalPlanner(const Scenario& scenario, const RobotModel& robot) {
  return std::make_unique<RegistryGlobalPlanner>(robot, scenario.planner, scenario.source);
}

std::unique_ptr<LocalPlanner> makeLocalPlanner(const Scenario& scenario, const RobotModel& robot, bool realTime) {
  if (scenario.local.kind == "none") return std::make_unique<PlanFollower>(robot);
  return std::make_unique<TebLocalPlanner>(robot, tebConfigOf(scenario, realTime));
}

ScenarioRun runScenario(const Scenario& scenario, const ScenarioRunOptions& options) {
  ScenarioRun run;
  run.scenario = scenario;
  run.robot = RobotModel::fromYaml(scenario.robot_path);
  const OccupancyGrid known = loadMap(scenario.map_path);
  // A start or goal off the map is bad input (exit 2), not a navigation failure to report.
  const auto requireOnMap = [&](double x, double y, const std::string& field) {
    if (std::isfinite(x) && std::isfinite(y) && known.containsPoint(x, y)) return;
    std::ostringstream m;
    m << "(" << x << ", " << y << ") is outside the map " << scenario.map_path << " (x in [" << known.originX() << ", "
      << known.originX() + known.widthMeters() << "], y in [" << known.originY() << ", "
      << known.originY() + known.heightMeters() << "])";
    throw InputError(scenario.source, field, m.str());
  };
  requireOnMap(scenario.start.x, scenario.start.y, "start");
  for (std::size_t i = 0; i < scenario.goals.size(); ++i)
    requireOnMap(scenario.goals[i].x, scenario.goals[i].y,
                 scenario.goals.size() == 1 ? "goal" : "via_points[" + std::to_string(i) + "]");
  // A moving body larger than the whole map is no obstacle a robot can meet (and would make the
  // pictures' coordinates overflow): refuse it with the file and field.
  const double mapDiagonal = std::hypot(known.widthMeters(), known.heightMeters());
  for (std::size_t i = 0; i < scenario.moving_obstacles.size(); ++i) {
    Eigen::Vector2d lo, hi;
    scenario.moving_obstacles[i].body().bounds(lo, hi);
    const double size = (hi - lo).maxCoeff();
    if (size > mapDiagonal) {
      std::ostringstream m;
      m << "body " << scenario.moving_obstacles[i].name() << " is " << size << " m wide, larger than the map "
        << scenario.map_path << " (" << mapDiagonal << " m diagonal)";
      throw InputError(scenario.source, "moving_obstacles[" + std::to_string(i) + "]", m.str());
    }
  }
  run.world = scenario.buildWorld(known);

  LidarSensor lidar(scenario.lidar, scenario.seed);
  CostmapUpdaterParams updaterParams;
  updaterParams.costmap = scenario.costmap;
  CostmapUpdater updater(known, run.robot, updaterParams);

  std::unique_ptr<GlobalPlanner> global =
      options.make_global ? options.make_global(scenario, run.robot) : makeGlobalPlanner(scenario, run.robot);
  std::unique_ptr<LocalPlanner> local =
      options.make_local ? options.make_local(scenario, run.robot)
                         : makeLocalPlanner(scenario, run.robot, options.realtime || options.make_backend != nullptr);
  NavigatorParams navigation = scenario.navigation;
  navigation.evasion.marks_horizon = updaterParams.prediction_time;  // the updater's predicted marks
  Navigator navigator(run.robot, navigation, scenario.local, scenario.planner, std::move(global),
                      std::move(local), scenario.goals);

  std::unique_ptr<RobotBackend> backend;
  if (options.make_backend) {
    backend = options.make_backend(scenario, run.robot);
  } else {
    SimulatedQuadrupedParams sim;
    sim.time_constant = scenario.robot_sim.time_constant;
    sim.linear_noise = scenario.robot_sim.linear_noise;
    sim.angular_noise = scenario.robot_sim.angular_noise;
    sim.seed = scenario.seed;
    const StartState& s = scenario.start;
    backend = std::make_unique<SimulatedRobotBackend>(run.robot, sim, PlanarPose{s.x, s.y, s.yaw},
                                                      BodyVelocity{s.vx, s.vy, s.wz}, options.realtime);
  }
  run.backend = backend->name();

  SimulationSettings settings;
  settings.time_limit = scenario.time_limit;
  settings.local_rate = scenario.navigation.local_rate;
  settings.command_rate = scenario.navigation.command_rate;
  settings.frame_period = options.frame_period;
  settings.settle_time = options.settle_time;
  Simulation simulation(run.world, run.robot, lidar, updater, navigator, *backend, settings);
  if (options.progress) simulation.setProgressCallback(options.progress, options.progress_period);
  simulation.setStopFlag(options.stop);
  run.report = simulation.run();
  run.plans = navigator.planHistory();
  run.events = navigator.events();
  run.cycles = navigator.cycles();
  run.global_planner = navigator.globalPlannerName();
  run.local_planner = navigator.localPlannerName();
  return run;
}

}  // namespace kinonav
