#pragma once
/// \file
/// The closed loop of paper Fig. 1 around a robot backend: at the local rate the lidar scans the
/// true world from the robot's pose, the costmap updater folds the scan into the belief and
/// rebuilds the costmap, and the navigator runs a cycle (replanning when needed, then the band);
/// at the command rate the navigator's tracker turns the band into a command for the robot. The
/// referee checks the robot's footprint against the TRUE world (static cells and moving
/// obstacles, exactly) at every command tick and integrates the metrics of the executed motion.

#include "kinonav/navigation/CostmapUpdater.h"
#include "kinonav/navigation/LidarSensor.h"
#include "kinonav/navigation/Navigator.h"
#include "kinonav/navigation/RobotBackend.h"
#include "kinonav/navigation/SimWorld.h"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace kinonav {

/// mean / 95th percentile / max of a series (0 for an empty one).
struct SeriesSummary {
  std::size_t count = 0;
  double mean = 0.0, p95 = 0.0, max = 0.0;
  static SeriesSummary of(std::vector<double> values);
};

/// The state of the world at one instant, for animation frames.
struct SimulationFrame {
  double t = 0.0;
  TrajectorySample robot;
  std::vector<Shape> moving;                     ///< moving obstacles at t
  Trajectory band;                               ///< the band being followed
  std::size_t plan = 0;                          ///< index into Navigator::planHistory() (+1; 0 = none)
  std::shared_ptr<const OccupancyGrid> belief;   ///< the persistent layer (shared while unchanged)
  std::vector<std::pair<int, int>> movingCells;  ///< cells marked by moving obstacles
  NavigatorStatus status = NavigatorStatus::Navigating;
};

struct SimulationSettings {
  double time_limit = 120.0;     ///< loop seconds before the run is a timeout
  double local_rate = 10.0;      ///< scan + costmap + navigator cycle [Hz]
  double command_rate = 50.0;    ///< command + referee ticks [Hz]; a multiple of local_rate
  double clearance_cap = 2.0;    ///< clearances are computed up to this distance [m]
  double frame_period = 0.5;     ///< animation frame spacing [s]; 0 = no frames
  /// Keep commanding zero this long after arrival so the robot settles (it is part of the run,
  /// not of the time to goal) [s].
  double settle_time = 0.0;
};

struct SimulationReport {
  bool success = false;           ///< every goal reached, no collision
  bool arrived = false;           ///< every goal reached
  bool timeout = false;
  std::string error;              ///< the last planner error, if any
  double total_time_s = 0.0;      ///< start to arrival (or to the end of the run)
  double effort = 0.0;            ///< J = integral of |a|^2 dt of the executed motion (eq. 4)
  double length_m = 0.0;          ///< executed path length
  double min_clearance_m = 0.0;   ///< least footprint distance to the true world (capped)
  std::size_t collisions = 0;     ///< separate contacts with the true world (entries into collision)
  std::vector<TrajectorySample> collision_starts;  ///< the robot's state as each contact began
  double collision_time_s = 0.0;  ///< time spent in contact
  std::size_t replans = 0;        ///< global plans adopted after the first
  std::size_t planner_failures = 0;
  std::size_t evasions = 0;              ///< evasive manoeuvres out of a moving obstacle's way
  std::size_t zero_command_cycles = 0;   ///< local cycles that ended without a band (robot stopped)
  std::vector<double> goal_times;        ///< arrival time at each goal
  Trajectory executed;                   ///< the state at every command tick (world frame)
  /// Footprint clearance to the true world at each local cycle (capped; 0 in contact), one per
  /// Navigator::cycles() entry: where the time went near obstacles.
  std::vector<double> cycle_clearance_m;
  std::vector<double> cycle_costmap_s;  ///< costmap update wall time of each local cycle [s]
  SeriesSummary global_s, local_s, costmap_s, scan_s, check_s, cycle_s;  ///< compute per local cycle (wall)
  std::vector<double> cycle_costmap_cpu_s, cycle_cpu_s;  ///< this thread's CPU time of each local cycle [s]
  /// The same in this thread's CPU time (the machine may be shared: wall time counts other work).
  SeriesSummary global_cpu, local_cpu, costmap_cpu, cycle_cpu;
  double cycle_period_s = 0.1;
  std::vector<SimulationFrame> frames;
};

class Simulation {
public:
  /// The parts live as long as the simulation. Throws InputError for bad settings.
  Simulation(const SimWorld& world, const RobotModel& robot, LidarSensor& lidar, CostmapUpdater& updater,
             Navigator& navigator, RobotBackend& robotBackend, SimulationSettings settings);

  /// Called every \p progressPeriod loop seconds with the loop time and the navigator.
  void setProgressCallback(std::function<void(double, const Navigator&)> callback, double progressPeriod = 1.0);
  /// A stop request (e.g. a signal): the run ends at the next tick with a zero command.
  void setStopFlag(const bool* stop) { stop_ = stop; }

  /// Runs until every goal is reached, the time limit, or the stop flag.
  SimulationReport run();

private:
  const SimWorld& world_;
  RobotModel robot_;
  LidarSensor& lidar_;
  CostmapUpdater& updater_;
  Navigator& navigator_;
  RobotBackend& backend_;
  SimulationSettings settings_;
  std::function<void(double, const Navigator&)> progress_;
  double progressPeriod_ = 1.0;
  const bool* stop_ = nullptr;
};

/// The estimate in trajectory form (world-frame velocity and acceleration).
TrajectorySample toSample(const Odometry& odometry);

}  // namespace kinonav
