#include "kinonav/benchmarking/BenchmarkRunner.h"

#include "TestSupport.h"
#include "kinonav/benchmarking/BenchmarkReport.h"
#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/benchmarking/RunMetrics.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <map>
#include <sstream>
#include <vector>

namespace kinonav {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

std::string experimentYaml(const std::string& extraPlannerParams = "") {
  return "name: unit\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
         "\nmaps:\n  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") +
         "\nqueries:\n  - start: [2, 2]\n    goal: [8, 6]\n"
         "  - random: {count: 1, seed: 5, min_distance: 3, max_distance: 6, min_clearance: 0.5}\n"
         "planners:\n  - planner: kinodynamic_astar\n    name: ka\n" +
         extraPlannerParams +
         "  - planner: grid_astar\n  - planner: rrt\n    time_limit: 0.3\n"
         "runs: 2\ntime_limit: 5\nseed: 3\n";
}

BenchmarkExperiment load(const TempDir& dir, const std::string& yaml) {
  return BenchmarkExperiment(BenchmarkConfig::fromYaml(dir.write("unit.yaml", yaml)));
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(BenchmarkRunner, GroupsPlannersByKindTimeLimitAndRuns) {
  TempDir dir("runner");
  const BenchmarkExperiment e = load(dir, experimentYaml());
  const std::vector<PlannerGroup> groups = plannerGroups(e.config());
  ASSERT_EQ(groups.size(), 3u);
  EXPECT_EQ(groups[0].kind, PlannerKind::Control);
  EXPECT_EQ(groups[0].planners, std::vector<std::size_t>{0});
  EXPECT_EQ(groups[1].kind, PlannerKind::Geometric);
  EXPECT_EQ(groups[2].kind, PlannerKind::Control);
  EXPECT_DOUBLE_EQ(groups[2].time_limit, 0.3);
  EXPECT_EQ(benchmarkLogName("unit", 12, 2), "unit-p0012-g2.log");
  ASSERT_EQ(e.problems().size(), 2u);
  EXPECT_EQ(e.problems()[1].field, "queries[1].random #0");
}

TEST(BenchmarkRunner, RunsWritesLogsAndMergesShardsIntoOneDatabase) {
  TempDir dir("runner");
  const BenchmarkExperiment e = load(dir, experimentYaml());

  // Whole run, with progress.
  std::vector<BenchmarkProgress> events;
  BenchmarkRunOptions whole;
  whole.log_dir = benchmarkLogDirectory(dir.file("whole"));
  whole.progress = [&](const BenchmarkProgress& p) { events.push_back(p); };
  const BenchmarkRunResult r = runBenchmark(e, whole);
  EXPECT_EQ(r.problems, 2u);
  EXPECT_EQ(r.runs, 12u);
  ASSERT_EQ(r.logs.size(), 6u);
  ASSERT_EQ(events.size(), 24u);  // one start and one end per run
  EXPECT_EQ(events.back().runs_done, 12u);
  EXPECT_EQ(events.back().runs_total, 12u);
  EXPECT_DOUBLE_EQ(events.back().eta, 0.0);
  EXPECT_EQ(events.front().planner, "ka");
  EXPECT_EQ(events.front().run, 1);
  EXPECT_EQ(events.front().runs, 2);
  const std::string log = slurp(r.logs.front());
  for (const RunPropertySpec& p : customRunProperties())
    EXPECT_NE(log.find(std::string(p.name) + " " + p.type), std::string::npos) << p.name;
  EXPECT_NE(log.find("problem INTEGER = 0"), std::string::npos);

  BenchmarkReportOptions noPlots;
  noPlots.plots = false;
  const BenchmarkReportResult report = writeBenchmarkReport(e, dir.file("whole"), noPlots);
  EXPECT_TRUE(report.missing_problems.empty());
  EXPECT_TRUE(fs::exists(report.database));
  EXPECT_TRUE(fs::exists(report.summary_markdown));
  const BenchmarkResults results = readBenchmarkDatabase(report.database);
  ASSERT_EQ(results.runs.size(), 12u);
  EXPECT_EQ(results.problems.size(), 2u);
  const std::set<std::string> planners(results.planners.begin(), results.planners.end());
  EXPECT_EQ(planners, (std::set<std::string>{"ka", "grid_astar", "rrt"}));
  for (const BenchmarkRun& run : results.runs) {
    if (run.planner == "rrt") continue;  // may or may not reach the goal in 0.3 s
    ASSERT_TRUE(run.solved) << run.planner << " on problem " << run.problem;
    EXPECT_TRUE(run.valid) << run.planner;
    EXPECT_GT(run.duration, 0.0);
    EXPECT_GT(run.effort, 0.0);
    EXPECT_GE(run.kinodynamic_cost, run.effort + 1.0 * run.duration - 1e-9);  // rho = 1, soft cost >= 0
    EXPECT_GT(run.path_length, 2.9);
    EXPECT_GE(run.min_clearance, 0.15);  // the centre stays outside the inscribed radius (0.2 m, cell-centre distances)
    EXPECT_LE(run.speed_violation, 1e-9);
  }
  for (const BenchmarkRun& run : results.runs) {
    if (!run.solved) {
      EXPECT_TRUE(std::isnan(run.kinodynamic_cost));
    }
  }

  // Two shards into another folder, then one database: the same runs.
  for (const char* shard : {"0/2", "1/2"}) {
    BenchmarkRunOptions part;
    part.log_dir = benchmarkLogDirectory(dir.file("sharded"));
    part.shard = Shard::parse(shard);
    EXPECT_EQ(runBenchmark(e, part).problems, 1u);
    if (std::string(shard) == "0/2") {
      const BenchmarkReportResult partial = writeBenchmarkReport(e, dir.file("sharded"), noPlots);
      EXPECT_EQ(partial.missing_problems, std::vector<long>{1});
      EXPECT_NE(slurp(partial.summary_markdown).find("incomplete"), std::string::npos);
    }
  }
  const BenchmarkReportResult merged = writeBenchmarkReport(e, dir.file("sharded"), noPlots);
  EXPECT_TRUE(merged.missing_problems.empty());
  const BenchmarkResults m = readBenchmarkDatabase(merged.database);
  EXPECT_EQ(m.runs.size(), 12u);
  EXPECT_EQ(m.problems.size(), 2u);
  EXPECT_EQ(m.experiments, 6u);
  // Kinodynamic A* is deterministic: the same solutions in both databases.
  for (long p : {0L, 1L}) {
    double a = 0.0, b = 0.0;
    for (const auto& run : results.runs)
      if (run.planner == "ka" && run.problem == p) a = run.kinodynamic_cost;
    for (const auto& run : m.runs)
      if (run.planner == "ka" && run.problem == p) b = run.kinodynamic_cost;
    EXPECT_DOUBLE_EQ(a, b) << p;
  }
}

TEST(BenchmarkRunner, PlanThenRefineDecoratorsRunInTheHarness) {
  TempDir dir("runner-teb");
  const BenchmarkExperiment e = load(
      dir, "name: teb\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") + "\nmaps:\n  - file: " +
               test::sourcePath("maps/polygon_world_20m.yaml") +
               "\nqueries:\n  - start: [2, 2]\n    goal: [8, 6]\n"
               "planners:\n  - planner: teb_refine\n    name: ka_teb\n    params: {inner.tau: 0.4}\n"
               "  - planner: geometric_teb_refine\n    name: grid_teb\n"
               "problem: {geometric_space: se2}\nruns: 1\ntime_limit: 10\nseed: 3\n");
  BenchmarkRunOptions options;
  options.log_dir = benchmarkLogDirectory(dir.file("logs"));
  const BenchmarkRunResult r = runBenchmark(e, options);
  ASSERT_EQ(r.logs.size(), 2u);
  // OMPL's log: the run properties' names, then one line of values per run.
  for (const std::string& log : r.logs) {
    std::istringstream in(slurp(log));
    std::vector<std::string> names;
    std::string line;
    while (std::getline(in, line) && line.find("properties for each run") == std::string::npos) {
    }
    while (std::getline(in, line) && line.find(" runs") == std::string::npos) names.push_back(line);
    ASSERT_TRUE(std::getline(in, line)) << log;
    std::vector<std::string> values;
    std::istringstream row(line);
    for (std::string v; std::getline(row, v, ';');) values.push_back(v.empty() || v[0] != ' ' ? v : v.substr(1));
    std::map<std::string, std::string> run;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) run[names[i]] = values[i];
    EXPECT_EQ(run["teb_refined BOOLEAN"], "1") << log;
    EXPECT_EQ(run["correct solution BOOLEAN"], "1") << log;  // OMPL's path->check()
  }
  BenchmarkReportOptions noPlots;
  noPlots.plots = false;
  const BenchmarkResults results = readBenchmarkDatabase(writeBenchmarkReport(e, dir.file("logs"), noPlots).database);
  ASSERT_EQ(results.runs.size(), 2u);
  for (const BenchmarkRun& run : results.runs) {
    EXPECT_TRUE(run.solved) << run.planner;
    EXPECT_TRUE(run.valid) << run.planner;
    EXPECT_LE(run.speed_violation, 1e-9) << run.planner;
  }
}

TEST(BenchmarkRunner, OmniModelPlannersGetTheOmniProblemInTheirOwnGroup) {
  TempDir dir("runner-omni");
  const BenchmarkExperiment e = load(
      dir, "name: omni\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") + "\nmaps:\n  - file: " +
               test::sourcePath("maps/polygon_world_20m.yaml") +
               "\nqueries:\n  - start: [2, 2, 0.0]\n    goal: [8, 6, 1.5708]\n"
               "planners:\n  - planner: kinodynamic_astar\n    name: ka_omni\n    params: {model: omni}\n"
               "  - planner: kinodynamic_astar\n    name: ka_iso\n"
               "runs: 1\ntime_limit: 5\nseed: 3\n");
  const std::vector<PlannerGroup> groups = plannerGroups(e.config());
  ASSERT_EQ(groups.size(), 2u);
  EXPECT_EQ(groups[0].model, PlanningModel::Omni);
  EXPECT_EQ(groups[1].model, PlanningModel::Isotropic);
  BenchmarkRunOptions options;
  options.log_dir = benchmarkLogDirectory(dir.file("logs"));
  const BenchmarkRunResult r = runBenchmark(e, options);
  ASSERT_EQ(r.logs.size(), 2u);
  BenchmarkReportOptions noPlots;
  noPlots.plots = false;
  const BenchmarkResults results = readBenchmarkDatabase(writeBenchmarkReport(e, dir.file("logs"), noPlots).database);
  ASSERT_EQ(results.runs.size(), 2u);
  for (const BenchmarkRun& run : results.runs) EXPECT_TRUE(run.solved) << run.planner;
  // Two problems, two plans: the omni problem's goal is the pose (yaw included) under the body-frame
  // limits. Which plan is shorter is not asserted: neither limit model contains the other (the
  // isotropic one bounds the world acceleration per axis, the omni one the body acceleration,
  // arcs' centripetal part free), and both searches are greedy (lambda 2 and 3).
  const auto duration = [&](const std::string& name) {
    for (const BenchmarkRun& run : results.runs)
      if (run.planner.find(name) != std::string::npos) return run.duration;
    return -1.0;
  };
  EXPECT_GT(duration("ka_omni"), 0.0);
  EXPECT_GT(duration("ka_iso"), 0.0);
  EXPECT_NE(duration("ka_omni"), duration("ka_iso"));
}

TEST(BenchmarkRunner, BadPlannerParametersFailBeforeAnyRun) {
  TempDir dir("runner");
  const BenchmarkExperiment e = load(dir, experimentYaml("    params: {tau: -1}\n"));
  BenchmarkRunOptions o;
  o.log_dir = dir.file("logs");
  try {
    runBenchmark(e, o);
    FAIL() << "expected InputError";
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("planners[0]"), std::string::npos) << err.what();
    EXPECT_NE(std::string(err.what()).find("tau"), std::string::npos) << err.what();
  }
  EXPECT_FALSE(fs::exists(dir.file("logs")));
  const BenchmarkExperiment unknown = load(dir, experimentYaml("    params: {warp: 9}\n"));
  EXPECT_THROW(validatePlanners(unknown), InputError);
}

TEST(BenchmarkRunner, ExplicitQueriesAreChecked) {
  TempDir dir("runner");
  const std::string head = "name: unit\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
                           "\nmaps:\n  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") + "\n";
  const std::string planners = "planners:\n  - planner: grid_astar\n";
  for (const auto& [query, part] :
       {std::pair<std::string, std::string>{"  - start: [2, 2]\n    goal: [40, 4]\n", "queries[0].goal"},
        {"  - start: [-1, 2]\n    goal: [4, 4]\n", "queries[0].start"}}) {
    try {
      load(dir, head + "queries:\n" + query + planners);
      FAIL() << query;
    } catch (const InputError& err) {
      EXPECT_NE(std::string(err.what()).find(part), std::string::npos) << err.what();
      EXPECT_NE(std::string(err.what()).find("outside"), std::string::npos) << err.what();
    }
  }
}

}  // namespace
}  // namespace kinonav

namespace kinonav {
namespace {

TEST(BenchmarkExperiment, QueriesInCollisionOrUnreachableAreInputErrors) {
  TempDir dir("experiment");
  OccupancyGrid g(120, 60, 0.05);  // 6 m x 3 m, a full wall at x = 3 m
  test::occupyCells(g, 58, 0, 62, 60);
  saveRosMap(g, dir.file("wall.yaml"));
  const std::string head = "name: w\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
                           "\nmaps:\n  - file: wall.yaml\nplanners:\n  - planner: grid_astar\n";
  const auto expectError = [&](const std::string& queries, const std::vector<std::string>& parts) {
    try {
      BenchmarkExperiment(BenchmarkConfig::fromYaml(dir.write("w.yaml", head + queries)));
      FAIL() << queries;
    } catch (const InputError& e) {
      for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what();
    }
  };
  expectError("queries:\n  - {start: [3.0, 1.5], goal: [1, 1]}\n", {"queries[0].start", "in collision", "254"});
  expectError("queries:\n  - {start: [1, 1], goal: [1, 1.5]}\n  - {start: [1, 1], goal: [5, 1]}\n",
              {"queries[1].goal", "cannot be reached"});
  expectError("queries:\n  - random: {count: 1, min_distance: 5}\n", {"queries[0].random", "found only 0 of 1"});
  // Random pairs stay on one side of the wall.
  const BenchmarkExperiment e(
      BenchmarkConfig::fromYaml(dir.write("w.yaml", head + "queries:\n  - random: {count: 10, seed: 3}\n")));
  ASSERT_EQ(e.problems().size(), 10u);
  for (const BenchmarkProblem& p : e.problems()) {
    EXPECT_EQ(p.start.x < 3.0, p.goal.x < 3.0);
    EXPECT_EQ(p.field, "queries[0].random #" + std::to_string(p.pair));
  }
}

}  // namespace
}  // namespace kinonav
