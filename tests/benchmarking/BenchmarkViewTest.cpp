// The benchmark view's data from a real (small) benchmark: every run of every planner per problem,
// each solved run's path from its start to its goal with the length the database measured, the
// anytime planner's best cost over time never rising, and a planner that never solves marked by
// its runs (solved false, no path), not left out.

#include "kinonav/benchmarking/BenchmarkReport.h"
#include "kinonav/benchmarking/BenchmarkRunner.h"
#include "kinonav/benchmarking/BenchmarkView.h"

#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace kinonav {
namespace {

TEST(BenchmarkView, RunsSolutionsAndProgressPerProblemAndPlanner) {
  test::TempDir dir("bench_view");
  const std::string yaml =
      "name: view\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
      "\nmaps:\n  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") +
      "\nqueries:\n  - start: [2, 2]\n    goal: [8, 6]\n"
      "planners:\n  - planner: kinodynamic_astar\n    name: ka\n"
      "  - planner: kinodynamic_astar\n    name: starved\n    params: {max_expansions: 1, shot_distance: 0.0}\n"
      "  - planner: rrtstar\n    time_limit: 0.3\n"
      "runs: 2\ntime_limit: 5\nseed: 3\n";
  const BenchmarkExperiment e(BenchmarkConfig::fromYaml(dir.write("view.yaml", yaml)));
  BenchmarkRunOptions run;
  run.log_dir = benchmarkLogDirectory(dir.file("out"));
  runBenchmark(e, run);
  BenchmarkReportOptions noPlots;
  noPlots.plots = false;
  const BenchmarkReportResult report = writeBenchmarkReport(e, dir.file("out"), noPlots);

  const nlohmann::json j = nlohmann::json::parse(benchmarkViewJson(e, report.database, run.log_dir));
  EXPECT_EQ(j["kind"], "benchmark");
  ASSERT_EQ(j["maps"].size(), 1u);
  ASSERT_EQ(j["problems"].size(), 1u);
  const nlohmann::json& p = j["problems"][0];
  EXPECT_EQ(p["map_index"], 0);
  for (const char* planner : {"ka", "starved", "rrtstar"}) {
    ASSERT_EQ(p["runs"][planner].size(), 2u) << planner;
    ASSERT_EQ(p["solutions"][planner].size(), 2u) << planner;
  }
  for (std::size_t k = 0; k < 2; ++k) {
    EXPECT_FALSE(p["runs"]["starved"][k]["solved"].get<bool>());
    EXPECT_TRUE(p["runs"]["starved"][k]["kinodynamic_cost"].is_null());
    EXPECT_TRUE(p["solutions"]["starved"][k].is_null());
    for (const char* planner : {"ka", "rrtstar"}) {
      const nlohmann::json& r = p["runs"][planner][k];
      const nlohmann::json& path = p["solutions"][planner][k];
      ASSERT_EQ(r["solved"].get<bool>(), !path.is_null()) << planner;
      if (path.is_null()) continue;
      const auto& x = path["x"];
      const auto& y = path["y"];
      EXPECT_NEAR(x[0].get<double>(), 2.0, 1e-3);
      EXPECT_NEAR(y[0].get<double>(), 2.0, 1e-3);
      EXPECT_LT(std::hypot(x.back().get<double>() - 8.0, y.back().get<double>() - 6.0), 0.3) << planner;
      // The thinned polyline is no longer than the measured path and close to it.
      double length = 0.0;
      for (std::size_t i = 1; i < x.size(); ++i)
        length += std::hypot(x[i].get<double>() - x[i - 1].get<double>(), y[i].get<double>() - y[i - 1].get<double>());
      const double measured = r["path_length"].get<double>();
      EXPECT_LE(length, measured * 1.001 + 0.01) << planner;
      EXPECT_GT(length, measured * 0.97) << planner;
    }
  }
  // RRT*'s progress: one series per run, the best cost never rising once there is one.
  ASSERT_TRUE(p["progress"].contains("rrtstar"));
  EXPECT_EQ(p["progress"]["rrtstar"].size(), 2u);
  for (const auto& series : p["progress"]["rrtstar"]) {
    ASSERT_FALSE(series.empty());
    double best = INFINITY, lastT = -1.0;
    for (const auto& point : series) {
      EXPECT_GT(point[0].get<double>(), lastT);
      lastT = point[0].get<double>();
      if (point[1].is_null()) continue;
      EXPECT_LE(point[1].get<double>(), best + 1e-9);
      best = point[1].get<double>();
    }
  }
}

}  // namespace
}  // namespace kinonav
