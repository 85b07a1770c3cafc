#include "kinonav/benchmarking/BenchmarkRunner.h"

#include "kinonav/benchmarking/DeadlinePlanner.h"
#include "kinonav/benchmarking/RunMetrics.h"
#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/pipeline/TebRefinePlanner.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryMetrics.h"

#include <nlohmann/json.hpp>
#include <ompl/base/spaces/RealVectorStateProjections.h>
#include <ompl/config.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>

#ifdef __GLIBC__
#include <malloc.h>
#endif

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;
namespace ot = ompl::tools;

namespace kinonav {

namespace {

/// Called before each run's clock starts: merges and returns the memory the previous run freed.
/// OMPL's benchmark destroys each run's PlannerData (small blocks per vertex and edge) and the
/// planner's clear() frees its nodes; glibc keeps such blocks in its fast bins and merges all of
/// them at the next large allocation or free, which otherwise falls inside the next timed solve
/// (50-120 ms of CPU after a run of about 500 k nodes: 0.1 s anytime runs that ended after 0
/// expansions).
void consolidateFreedMemory() {
#ifdef __GLIBC__
  malloc_trim(0);
#endif
}

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

ControlSetup buildControlSetup(const BenchmarkExperiment& e, const BenchmarkProblem& p, PlanningModel model) {
  const BenchmarkProblemSettings& s = e.config().problem;
  const auto costmap = e.costmap(p.map_index);
  ControlSetupParams params;
  params.model = model;
  params.rho = s.rho;
  params.rho_c = s.rho_c;
  params.cost_threshold = s.cost_threshold;
  // Default step: the robot moves at most one cell between OMPL's validity checks.
  params.propagation_step = s.propagation_step > 0.0 ? s.propagation_step : costmap->resolution() / e.robot().max_vel_x;
  params.min_control_steps = s.min_control_steps;
  params.max_control_steps = s.max_control_steps;
  ControlSetup setup = makeControlSetup(costmap, e.robot(), params);
  // KPIECE and PDST discretise a projection: the position (x, y), not OMPL's random one.
  const ob::StateSpacePtr& space = setup.simple->getStateSpace();
  space->registerDefaultProjection(
      std::make_shared<ob::RealVectorOrthogonalProjectionEvaluator>(space.get(), std::vector<unsigned int>{0, 1}));
  if (model == PlanningModel::Omni) {
    // The omni problem plans the query's start and goal yaw (at rest).
    ControlQuery query;
    query.start_x = p.start.x, query.start_y = p.start.y, query.start_yaw = p.start.yaw;
    query.goal_x = p.goal.x, query.goal_y = p.goal.y, query.goal_yaw = p.goal.yaw;
    query.position_tolerance = s.goal_tolerance;
    query.velocity_tolerance = s.goal_velocity_tolerance;
    setup.setQuery(query, e.config().source + ": " + p.field);
    return setup;
  }
  setup.setStartAndGoal(p.start.x, p.start.y, 0.0, 0.0, p.goal.x, p.goal.y, s.goal_tolerance, s.goal_velocity_tolerance,
                        e.config().source + ": " + p.field);
  return setup;
}

/// The problem a control planner asks for with its parameter `model` (omni, else isotropic).
PlanningModel controlModelOf(const BenchmarkPlanner& bp) {
  const auto model = bp.params.find("model");
  return model != bp.params.end() && model->second == "omni" ? PlanningModel::Omni : PlanningModel::Isotropic;
}

GeometricSetup buildGeometricSetup(const BenchmarkExperiment& e, const BenchmarkProblem& p) {
  const BenchmarkProblemSettings& s = e.config().problem;
  GeometricSetupParams params;
  params.space = s.geometric_space == GeometricSpaceKind::SE2 ? GeometricSpace::SE2 : GeometricSpace::Plane;
  params.cost_threshold = s.cost_threshold;
  if (params.space == GeometricSpace::SE2) params.footprint = e.footprint(p.map_index);
  GeometricSetup setup = makeGeometricSetup(e.costmap(p.map_index), e.robot(), params);
  setup.setStartAndGoal(p.start.x, p.start.y, p.start.yaw, p.goal.x, p.goal.y, p.goal.yaw, s.goal_tolerance,
                        e.config().source + ": " + p.field);
  return setup;
}

/// Allocates the planner for the problem's setup (it configures itself from the problem; the
/// file's parameters override that), names it and gives it the run's time limit as a deadline of
/// its own (DeadlinePlanner: OMPL's benchmark checks its limit only every 0.1 s, from a thread).
template <typename Setup>
ob::PlannerPtr makePlanner(const BenchmarkExperiment& e, const BenchmarkPlanner& bp, const Setup& setup) {
  ob::PlannerPtr planner;
  try {
    planner = setup.allocatePlanner(bp.planner, bp.params);
  } catch (const InputError& err) {
    throw InputError(e.config().source, bp.field, err.what());
  }
  auto timed = std::make_shared<DeadlinePlanner>(planner, e.config().timeLimitOf(bp));
  timed->rename(bp.name);
  return timed;
}

SpeedLimits timeParameterizationLimits(const BenchmarkExperiment& e) {
  const BenchmarkProblemSettings& s = e.config().problem;
  const RobotModel& r = e.robot();
  // The same limit model as the front end it is compared with (isotropic: the double integrator's
  // speed and per-axis bounds; omni: the robot-frame limits, heading along the path).
  SpeedLimits l = SpeedLimits::forModel(r, s.tp_model);
  if (s.tp_max_speed > 0.0) l.max_speed = s.tp_max_speed;
  if (s.tp_max_acceleration > 0.0) l.max_acceleration = s.tp_max_acceleration;
  if (s.tp_max_lateral_acceleration > 0.0) l.max_lateral_acceleration = s.tp_max_lateral_acceleration;
  if (s.tp_max_yaw_rate > 0.0) l.max_yaw_rate = s.tp_max_yaw_rate;
  l.validate(e.config().source + ": problem.time_parameterization");
  return l;
}

TrajectoryMetricsOptions metricsOptions(const BenchmarkExperiment& e, const BenchmarkProblem& p) {
  const BenchmarkProblemSettings& s = e.config().problem;
  TrajectoryMetricsOptions o;
  o.rho = s.rho;
  o.rho_c = s.rho_c;
  o.max_speed = e.robot().max_vel_x;  // makeControlSetup's bounds
  o.max_acceleration = e.robot().acc_lim_x;
  o.cost_threshold = s.cost_threshold;
  if (s.collision_check == CollisionCheckKind::Footprint) o.footprint = e.footprint(p.map_index).get();
  return o;
}

/// OMPL's informational messages off while a benchmark runs (its warnings and errors stay).
class QuietOmpl {
public:
  QuietOmpl() : level_(ompl::msg::getLogLevel()) {
    if (level_ < ompl::msg::LOG_WARN) ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  }
  ~QuietOmpl() { ompl::msg::setLogLevel(level_); }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

private:
  ompl::msg::LogLevel level_;
};

/// Counts runs and estimates the time to go from the runs seen so far.
class ProgressTracker {
public:
  ProgressTracker(const BenchmarkExperiment& e, const std::vector<const BenchmarkProblem*>& problems,
                  std::function<void(const BenchmarkProgress&)> callback)
      : callback_(std::move(callback)), start_(Clock::now()) {
    const BenchmarkConfig& c = e.config();
    for (const BenchmarkPlanner& p : c.planners) {
      Estimate& est = estimates_[p.name];
      est.limit = c.timeLimitOf(p);
      est.remaining = static_cast<std::size_t>(c.runsOf(p)) * problems.size();
      runsOf_[p.name] = c.runsOf(p);
      total_ += est.remaining;
    }
    state_.problem_count = problems.size();
    state_.runs_total = total_;
  }

  void startProblem(std::size_t position, std::size_t index) {
    state_.problem_position = position;
    state_.problem_index = index;
    state_.planner.clear();
  }
  void runStarts(const std::string& label) {
    if (label != state_.planner) {
      state_.planner = label;
      state_.run = 0;
      state_.runs = runsOf_[label];
    }
    ++state_.run;
    runStart_ = Clock::now();
    state_.run_finished = false;
    emit();
  }
  void runEnds() {
    Estimate& est = estimates_[state_.planner];
    est.seconds += secondsSince(runStart_);
    ++est.done;
    if (est.remaining > 0) --est.remaining;
    ++state_.runs_done;
    state_.run_finished = true;
    emit();
  }

private:
  struct Estimate {
    double limit = 0.0, seconds = 0.0;
    std::size_t done = 0, remaining = 0;
  };
  void emit() {
    if (!callback_) return;
    state_.elapsed = secondsSince(start_);
    double eta = 0.0;
    for (const auto& [name, est] : estimates_) {
      // Mean observed wall time per run (metrics included); the time limit until a run is seen.
      const double perRun = est.done > 0 ? est.seconds / static_cast<double>(est.done) : est.limit;
      eta += perRun * static_cast<double>(est.remaining);
    }
    state_.eta = eta;
    callback_(state_);
  }

  std::function<void(const BenchmarkProgress&)> callback_;
  Clock::time_point start_, runStart_;
  std::map<std::string, Estimate> estimates_;
  std::map<std::string, int> runsOf_;
  std::size_t total_ = 0;
  BenchmarkProgress state_;
};

void addProblemParameters(ot::Benchmark& b, const BenchmarkExperiment& e, const BenchmarkProblem& p,
                          const PlannerGroup& g) {
  b.addExperimentParameter("benchmark", "TEXT", e.config().name);
  b.addExperimentParameter("problem", "INTEGER", std::to_string(p.index));
  b.addExperimentParameter("map", "TEXT", p.map);
  b.addExperimentParameter("start_x", "REAL", number(p.start.x));
  b.addExperimentParameter("start_y", "REAL", number(p.start.y));
  b.addExperimentParameter("start_yaw", "REAL", number(p.start.yaw));
  b.addExperimentParameter("goal_x", "REAL", number(p.goal.x));
  b.addExperimentParameter("goal_y", "REAL", number(p.goal.y));
  b.addExperimentParameter("goal_yaw", "REAL", number(p.goal.yaw));
  b.addExperimentParameter("straight_distance", "REAL", number(p.straightDistance()));
  b.addExperimentParameter("planner_group", "INTEGER", std::to_string(g.index));
  b.addExperimentParameter("planner_kind", "TEXT", toString(g.kind));
  // Debian's OMPL 1.5 leaves OMPL_VERSION empty in the log header.
  b.addExperimentParameter("ompl_version", "TEXT",
                           std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                               std::to_string(OMPL_PATCH_VERSION));
}

ot::Benchmark::Request makeRequest(const BenchmarkExperiment& e, const PlannerGroup& g) {
  ot::Benchmark::Request req;
  req.maxTime = g.time_limit;
  req.maxMem = e.config().memory_limit;
  req.runCount = static_cast<unsigned int>(g.runs);
  req.timeBetweenUpdates = 0.1;
  req.displayProgress = false;    // ours goes to stderr
  req.saveConsoleOutput = false;  // OMPL's messages are silenced during the runs
  req.simplify = e.config().problem.simplify;
  return req;
}

/// The solutions of one log's runs, per planner label in run order (null: no exact solution), as
/// x / y columns thinned to at most 300 points: the viewer draws them on the problem's map.
class SolutionPaths {
public:
  void add(const std::string& planner, const Trajectory& timed) {
    nlohmann::json& list = paths_[planner];
    if (list.is_null()) list = nlohmann::json::array();
    if (timed.empty()) {
      list.push_back(nullptr);
      return;
    }
    const auto& s = timed.samples();
    const std::size_t step = std::max<std::size_t>(1, (s.size() + 299) / 300);
    nlohmann::json x = nlohmann::json::array(), y = nlohmann::json::array();
    for (std::size_t i = 0; i < s.size(); i += step) x.push_back(std::round(s[i].x * 1e3) / 1e3), y.push_back(std::round(s[i].y * 1e3) / 1e3);
    x.push_back(std::round(s.back().x * 1e3) / 1e3), y.push_back(std::round(s.back().y * 1e3) / 1e3);
    list.push_back({{"x", x}, {"y", y}});
  }
  std::string json(std::size_t problem) const {
    return nlohmann::json{{"problem", problem}, {"paths", paths_.is_null() ? nlohmann::json::object() : paths_}}.dump();
  }

private:
  nlohmann::json paths_;
};

/// Metrics of the solution of the run that just ended, or null.
std::unique_ptr<TrajectoryMetrics> measureOrWarn(const std::function<Trajectory()>& timed, const Costmap& costmap,
                                                 const TrajectoryMetricsOptions& options, const std::string& where) {
  try {
    return std::make_unique<TrajectoryMetrics>(measureTrajectory(timed(), costmap, options));
  } catch (const std::exception& err) {
    std::cerr << "kinonav bench: warning: " << where << ": cannot measure the solution: " << err.what() << "\n";
    return nullptr;
  }
}

}  // namespace

std::string solutionPathsFile(const std::string& logPath) { return logPath + ".paths.json"; }

std::vector<PlannerGroup> plannerGroups(const BenchmarkConfig& config) {
  registerPipelinePlanners();  // a config made in code names teb_refine without readPlanner()
  std::vector<PlannerGroup> groups;
  for (std::size_t i = 0; i < config.planners.size(); ++i) {
    const BenchmarkPlanner& p = config.planners[i];
    const PlannerKind kind = PlannerRegistry::instance().entry(p.planner).kind;
    const double limit = config.timeLimitOf(p);
    const int runs = config.runsOf(p);
    const PlanningModel model = kind == PlannerKind::Control ? controlModelOf(p) : PlanningModel::Isotropic;
    PlannerGroup* group = nullptr;
    for (PlannerGroup& g : groups)
      if (g.kind == kind && g.model == model && g.time_limit == limit && g.runs == runs) group = &g;
    if (group == nullptr) {
      groups.emplace_back();
      group = &groups.back();
      group->index = groups.size() - 1;
      group->kind = kind;
      group->model = model;
      group->time_limit = limit;
      group->runs = runs;
    }
    group->planners.push_back(i);
  }
  return groups;
}

std::string benchmarkLogName(const std::string& experimentName, std::size_t problem, std::size_t group) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "-p%04zu-g%zu.log", problem, group);
  return experimentName + buffer;
}

void validatePlanners(const BenchmarkExperiment& e) {
  if (e.problems().empty()) return;
  const BenchmarkProblem& p = e.problems().front();
  std::unique_ptr<ControlSetup> control;
  std::unique_ptr<GeometricSetup> geometric;
  for (const BenchmarkPlanner& bp : e.config().planners) {
    const PlannerEntry entry = PlannerRegistry::instance().entry(bp.planner);
    if (entry.kind == PlannerKind::Control) {
      const PlanningModel model = controlModelOf(bp);
      if (!control || control->model != model) control = std::make_unique<ControlSetup>(buildControlSetup(e, p, model));
      makePlanner(e, bp, *control);
    } else {
      if (!geometric) geometric = std::make_unique<GeometricSetup>(buildGeometricSetup(e, p));
      makePlanner(e, bp, *geometric);
    }
  }
  timeParameterizationLimits(e);
}

BenchmarkRunResult runBenchmark(const BenchmarkExperiment& e, const BenchmarkRunOptions& options) {
  const BenchmarkConfig& c = e.config();
  const auto t0 = Clock::now();
  const QuietOmpl quiet;
  // OMPL takes a seed only before its first random number: set it once per process.
  static std::optional<std::uint32_t> seeded;
  if (c.seed && seeded != c.seed) {
    ompl::RNG::setSeed(*c.seed);
    seeded = c.seed;
  }
  validatePlanners(e);
  ensureDirectory(options.log_dir);

  std::vector<const BenchmarkProblem*> problems;
  for (const BenchmarkProblem& p : e.problems())
    if (options.shard.contains(p.index)) problems.push_back(&p);
  const std::vector<PlannerGroup> groups = plannerGroups(c);
  const SpeedLimits limits = timeParameterizationLimits(e);
  TimeParameterizationOptions tpOptions;
  tpOptions.max_corner_deviation = c.problem.tp_max_corner_deviation;
  tpOptions.sample_period = c.problem.metrics_dt;

  ProgressTracker progress(e, problems, options.progress);
  BenchmarkRunResult result;
  for (std::size_t k = 0; k < problems.size(); ++k) {
    const BenchmarkProblem& problem = *problems[k];
    progress.startProblem(k + 1, problem.index);
    const Costmap& costmap = *e.costmap(problem.map_index);
    const TrajectoryMetricsOptions mOptions = metricsOptions(e, problem);

    for (const PlannerGroup& g : groups) {
      const std::string name = benchmarkLogName(c.name, problem.index, g.index);
      const std::string where = c.source + ": " + problem.field;
      std::ostringstream log;
      SolutionPaths solutions;
      if (g.kind == PlannerKind::Control) {
        const ControlSetup setup = buildControlSetup(e, problem, g.model);
        oc::SimpleSetup& ss = *setup.simple;
        ot::Benchmark b(ss, name.substr(0, name.size() - 4));
        std::vector<ob::PlannerPtr> planners;
        for (std::size_t i : g.planners)
          planners.push_back(makePlanner(e, c.planners[i], setup));
        for (const auto& planner : planners) b.addPlanner(planner);
        ss.setPlanner(planners.front());  // else SimpleSetup::setup() allocates a default planner
        addProblemParameters(b, e, problem, g);
        b.setPreRunEvent([&](const ob::PlannerPtr& planner) {
          consolidateFreedMemory();
          progress.runStarts(planner->getName());
        });
        b.setPostRunEvent([&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
          std::unique_ptr<TrajectoryMetrics> m;
          Trajectory timed;
          if (ss.haveExactSolutionPath())
            m = measureOrWarn([&] { return timed = controlPathTrajectory(ss.getSolutionPath(), c.problem.metrics_dt, problem.start.yaw); },
                              costmap, mOptions, where);
          recordRunMetrics(run, m.get());
          solutions.add(planner->getName(), timed);
          progress.runEnds();
        });
        b.benchmark(makeRequest(e, g));
        b.saveResultsToStream(log);
      } else {
        const GeometricSetup setup = buildGeometricSetup(e, problem);
        og::SimpleSetup& ss = *setup.simple;
        ot::Benchmark b(ss, name.substr(0, name.size() - 4));
        std::vector<ob::PlannerPtr> planners;
        for (std::size_t i : g.planners)
          planners.push_back(makePlanner(e, c.planners[i], setup));
        for (const auto& planner : planners) b.addPlanner(planner);
        ss.setPlanner(planners.front());
        addProblemParameters(b, e, problem, g);
        b.setPreRunEvent([&](const ob::PlannerPtr& planner) {
          consolidateFreedMemory();
          progress.runStarts(planner->getName());
        });
        b.setPostRunEvent([&](const ob::PlannerPtr& planner, ot::Benchmark::RunProperties& run) {
          std::unique_ptr<TrajectoryMetrics> m;
          Trajectory timed;
          if (ss.haveExactSolutionPath())
            m = measureOrWarn([&] { return timed = geometricPathTrajectory(ss.getSolutionPath(), limits, tpOptions); }, costmap,
                              mOptions, where);
          recordRunMetrics(run, m.get());
          solutions.add(planner->getName(), timed);
          progress.runEnds();
        });
        b.benchmark(makeRequest(e, g));
        b.saveResultsToStream(log);
      }
      const std::string path = (std::filesystem::path(options.log_dir) / name).string();
      writeFileAtomically(path, log.str());
      writeFileAtomically(solutionPathsFile(path), solutions.json(problem.index));
      result.logs.push_back(path);
      for (std::size_t i : g.planners) result.runs += static_cast<std::size_t>(c.runsOf(c.planners[i]));
    }
    ++result.problems;
  }
  result.seconds = secondsSince(t0);
  return result;
}

}  // namespace kinonav
