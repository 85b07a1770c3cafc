#pragma once
/// \file
/// The runs of a Planner Arena database written from kinonav's benchmark logs, read back for the
/// summary tables.

#include <map>
#include <string>
#include <vector>

namespace kinonav {

/// One planner run (a row of the database's runs table). Measures are NaN when NULL (no solution).
struct BenchmarkRun {
  long problem = -1;    ///< the experiment's "problem" parameter
  std::string planner;  ///< label, without OMPL's "control_" / "geometric_" prefix
  double time = 0.0;    ///< planning time [s]
  bool solved = false;  ///< exact solution
  bool valid = false;   ///< solved, collision-free, within the limits
  double duration = 0.0, effort = 0.0, soft_cost = 0.0, kinodynamic_cost = 0.0, path_length = 0.0,
         min_clearance = 0.0, speed_violation = 0.0, acceleration_violation = 0.0;
};

/// A problem as the experiments table records it.
struct BenchmarkProblemRecord {
  long index = -1;
  std::string map;
  double start_x = 0.0, start_y = 0.0, start_yaw = 0.0, goal_x = 0.0, goal_y = 0.0, goal_yaw = 0.0;
  double straight_distance = 0.0;
};

/// One point of an anytime planner's progress (the database's progress table): the best solution
/// cost so far at a time of one run.
struct BenchmarkProgressPoint {
  long problem = -1;
  std::string planner;  ///< label
  long run = -1;        ///< the run's id in the database
  double time = 0.0;    ///< [s] since the run's start
  double best_cost = 0.0;  ///< NaN before the first solution
};

struct BenchmarkResults {
  std::vector<BenchmarkRun> runs;
  std::vector<BenchmarkProgressPoint> progress;  ///< empty when the database has none
  std::map<long, BenchmarkProblemRecord> problems;
  std::vector<std::string> planners;  ///< labels in the order of the database's planner ids
  std::map<std::string, double> time_limits;  ///< per label, from its experiments
  std::string host, cpu, date, version;       ///< of the first experiment
  std::size_t experiments = 0;
};

/// Reads \p dbPath. Throws std::runtime_error naming the file when it is not a Planner Arena
/// database with kinonav's columns (see RunMetrics.h and the experiment parameters of the runner).
BenchmarkResults readBenchmarkDatabase(const std::string& dbPath);

}  // namespace kinonav
