#pragma once
/// \file
/// Runs a benchmark experiment through OMPL's own harness (ompl::tools::Benchmark) and writes OMPL
/// benchmark logs: one log per problem and planner group (planners of one kind — control or
/// geometric — with the same time limit and run count). Every run's solution gets the same
/// post-processing in Benchmark's post-run event (RunMetrics).

#include "kinonav/benchmarking/BenchmarkExperiment.h"
#include "kinonav/benchmarking/Shard.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/PlannerRegistry.h"

#include <functional>
#include <string>
#include <vector>

namespace kinonav {

/// Planners that share one ompl::tools::Benchmark call per problem.
struct PlannerGroup {
  std::size_t index = 0;
  PlannerKind kind = PlannerKind::Control;
  /// Control groups: the problem their planners solve (a planner with params.model = omni gets the
  /// omni problem of makeControlSetup, the others the isotropic one).
  PlanningModel model = PlanningModel::Isotropic;
  double time_limit = 0.0;
  int runs = 0;
  std::vector<std::size_t> planners;  ///< into BenchmarkConfig::planners, in file order
};

/// The groups of a configuration, in the order their first planner appears in the file.
std::vector<PlannerGroup> plannerGroups(const BenchmarkConfig& config);

/// "<name>-p<problem, 4 digits>-g<group>.log"; also the log's experiment name without ".log".
std::string benchmarkLogName(const std::string& experimentName, std::size_t problem, std::size_t group);

/// Beside every log, "<log>.paths.json": {"problem": index, "paths": {planner: [{"x": [...], "y":
/// [...]} or null (no exact solution), one per run]}} — the solutions the database does not keep,
/// for the viewer (BenchmarkView).
std::string solutionPathsFile(const std::string& logPath);

/// Where the run is, for progress displays.
struct BenchmarkProgress {
  std::size_t problem_position = 0;  ///< 1-based among the problems this run does
  std::size_t problem_count = 0;
  std::size_t problem_index = 0;     ///< the problem's index in the experiment
  std::string planner;               ///< label
  int run = 0, runs = 0;             ///< 1-based run of this planner on this problem
  std::size_t runs_done = 0, runs_total = 0;
  double elapsed = 0.0;              ///< seconds since the start
  double eta = 0.0;                  ///< estimated seconds to go
  bool run_finished = false;         ///< false: a run starts; true: it has ended
};

struct BenchmarkRunOptions {
  std::string log_dir;  ///< created if missing
  Shard shard;
  std::function<void(const BenchmarkProgress&)> progress;  ///< optional
};

struct BenchmarkRunResult {
  std::vector<std::string> logs;  ///< written log files
  std::size_t problems = 0;       ///< problems run
  std::size_t runs = 0;           ///< planner runs
  double seconds = 0.0;
};

/// Allocates every planner of the experiment once (through the PlannerRegistry, on the first
/// problem's setup of its kind) and applies its parameters, so that bad names or parameters are
/// InputErrors (naming the benchmark file and the planners[i] field) before anything runs.
void validatePlanners(const BenchmarkExperiment& experiment);

/// Runs the problems of \p options.shard with every planner and writes their logs into
/// options.log_dir (each written whole or not at all). Seeds OMPL's random generator with the
/// experiment's seed when it has one (effective only before OMPL draws its first number).
BenchmarkRunResult runBenchmark(const BenchmarkExperiment& experiment, const BenchmarkRunOptions& options);

}  // namespace kinonav
