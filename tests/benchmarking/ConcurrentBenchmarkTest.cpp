// The benchmark runner solving independent problems in parallel threads (OMPL benchmarks can run
// threads; kinonav's shards can share a process): shards of one experiment run at the same time in
// two threads must write the runs a single thread writes, for the deterministic planners exactly.
// Run under ThreadSanitizer by `make test-tsan` (CMake preset tsan).

#include "kinonav/benchmarking/BenchmarkReport.h"
#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/benchmarking/BenchmarkRunner.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

namespace kinonav {
namespace {

namespace fs = std::filesystem;

std::string experimentYaml() {
  return "name: concurrent\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
         "\nmaps:\n  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") +
         "\nqueries:\n  - random: {count: 4, seed: 5, min_distance: 4, max_distance: 12, min_clearance: 0.5}\n"
         "planners:\n  - planner: kinodynamic_astar\n  - planner: grid_astar\n  - planner: sst\n    time_limit: 0.2\n"
         "runs: 1\ntime_limit: 5\nseed: 3\n";
}

/// (planner, problem) -> the deterministic columns of its run.
using RunKey = std::pair<std::string, long>;
std::map<RunKey, std::tuple<bool, double, double, double>> deterministicRuns(const std::string& folder,
                                                                             const BenchmarkExperiment& e) {
  BenchmarkReportOptions noPlots;
  noPlots.plots = false;
  const BenchmarkReportResult report = writeBenchmarkReport(e, folder, noPlots);
  EXPECT_TRUE(report.missing_problems.empty()) << folder;
  std::map<RunKey, std::tuple<bool, double, double, double>> out;
  for (const BenchmarkRun& r : readBenchmarkDatabase(report.database).runs)
    if (r.planner != "sst") out[{r.planner, r.problem}] = {r.solved, r.kinodynamic_cost, r.duration, r.path_length};
  return out;
}

TEST(ConcurrentBenchmark, ShardsInParallelThreadsWriteTheSingleThreadRuns) {
  const test::TempDir dir("concurrent-bench");
  const BenchmarkExperiment e(BenchmarkConfig::fromYaml(dir.write("concurrent.yaml", experimentYaml())));

  BenchmarkRunOptions whole;
  whole.log_dir = benchmarkLogDirectory(dir.file("whole"));
  ASSERT_EQ(runBenchmark(e, whole).runs, 12u);

  // Two threads, one shard each, into one shared folder (as parallel processes would).
  std::vector<std::string> errors(2);
  std::vector<std::thread> threads;
  for (unsigned int s = 0; s < 2; ++s)
    threads.emplace_back([&, s] {
      try {
        BenchmarkRunOptions o;
        o.log_dir = benchmarkLogDirectory(dir.file("sharded"));
        o.shard = Shard{s, 2};
        runBenchmark(e, o);
      } catch (const std::exception& ex) {
        errors[s] = ex.what();
      }
    });
  for (auto& t : threads) t.join();
  ASSERT_EQ(errors[0], "");
  ASSERT_EQ(errors[1], "");

  const auto a = deterministicRuns(dir.file("whole"), e);
  const auto b = deterministicRuns(dir.file("sharded"), e);
  EXPECT_EQ(a.size(), 8u);  // 4 problems x (Kinodynamic A*, grid A*)
  EXPECT_EQ(a, b);
  for (const auto& [key, run] : a) EXPECT_TRUE(std::get<0>(run)) << key.first << " on problem " << key.second;
}

}  // namespace
}  // namespace kinonav
