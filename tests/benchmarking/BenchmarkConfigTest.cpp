#include "kinonav/benchmarking/BenchmarkConfig.h"

#include "TestSupport.h"
#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

#include <filesystem>

namespace kinonav {
namespace {

using test::TempDir;

std::string header() {
  return "name: t\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
         "\nmaps:\n  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") + "\n";
}

const std::string kQueries = "queries:\n  - start: [2, 2]\n    goal: [8, 6, 1.5]\n";
const std::string kPlanners = "planners:\n  - planner: kinodynamic_astar\n";

/// Parses \p yaml and expects an InputError whose message contains every one of \p parts.
void expectError(const std::string& yaml, const std::vector<std::string>& parts) {
  TempDir dir("cfg");
  const std::string file = dir.write("b.yaml", yaml);
  try {
    BenchmarkConfig::fromYaml(file);
    FAIL() << "expected an InputError for:\n" << yaml;
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(file), std::string::npos) << what;
    for (const auto& p : parts) EXPECT_NE(what.find(p), std::string::npos) << "'" << p << "' missing in: " << what;
  }
}

TEST(BenchmarkConfig, ReadsEveryField) {
  TempDir dir("cfg");
  const std::string file = dir.write(
      "b.yaml", header() +
                    "description: a test\n"
                    "costmap: {inflation_radius: 0.7, cost_scaling_factor: 2.5}\n"
                    "problem:\n  rho: 2\n  rho_c: 0.5\n  cost_threshold: 254\n  goal_tolerance: 0.2\n"
                    "  goal_velocity_tolerance: 0.3\n  propagation_step: 0.05\n  max_control_steps: 20\n"
                    "  geometric_space: se2\n  simplify: true\n  collision_check: footprint\n"
                    "  time_parameterization: {model: omni, max_speed: 0.5, max_corner_deviation: 0.1}\n"
                    "queries:\n  - start: [2, 2]\n    goal: [8, 6, 1.5]\n"
                    "  - random: {count: 3, seed: 9, min_distance: 4, max_distance: 12, min_clearance: 0.3}\n"
                    "planners:\n  - planner: kinodynamic_astar\n    params: {tau: 0.4, mu: 2}\n"
                    "  - planner: sst\n    name: sst_long\n    time_limit: 30\n    runs: 2\n"
                    "runs: 7\ntime_limit: 3\nmemory_limit: 1024\nseed: 42\n"
                    "report: {reference: kinodynamic_astar, comparable_cost_tolerance: 0.05}\n");
  const BenchmarkConfig c = BenchmarkConfig::fromYaml(file);
  EXPECT_EQ(c.name, "t");
  EXPECT_EQ(c.description, "a test");
  ASSERT_EQ(c.maps.size(), 1u);
  EXPECT_EQ(c.maps[0].name, "polygon_world_20m");
  EXPECT_DOUBLE_EQ(c.costmap.inflation_radius, 0.7);
  EXPECT_DOUBLE_EQ(c.problem.rho, 2.0);
  EXPECT_DOUBLE_EQ(c.problem.rho_c, 0.5);
  EXPECT_EQ(c.problem.cost_threshold, 254);
  EXPECT_DOUBLE_EQ(c.problem.goal_velocity_tolerance, 0.3);
  EXPECT_EQ(c.problem.max_control_steps, 20u);
  EXPECT_EQ(c.problem.geometric_space, GeometricSpaceKind::SE2);
  EXPECT_TRUE(c.problem.simplify);
  EXPECT_EQ(c.problem.collision_check, CollisionCheckKind::Footprint);
  EXPECT_EQ(c.problem.tp_model, TimingModel::Omni);
  EXPECT_DOUBLE_EQ(c.problem.tp_max_speed, 0.5);
  EXPECT_DOUBLE_EQ(c.problem.tp_max_corner_deviation, 0.1);
  ASSERT_EQ(c.queries.size(), 2u);
  EXPECT_EQ(c.queries[0].map, "polygon_world_20m");
  EXPECT_DOUBLE_EQ(c.queries[0].goal->yaw, 1.5);
  ASSERT_TRUE(c.queries[1].random.has_value());
  EXPECT_EQ(c.queries[1].random->count, 3);
  EXPECT_EQ(c.queries[1].random->seed, 9u);
  EXPECT_DOUBLE_EQ(c.queries[1].random->max_distance, 12.0);
  ASSERT_EQ(c.planners.size(), 2u);
  EXPECT_EQ(c.planners[0].name, "kinodynamic_astar");
  EXPECT_EQ(c.planners[0].params.at("tau"), "0.4");
  EXPECT_EQ(c.planners[1].name, "sst_long");
  EXPECT_DOUBLE_EQ(c.timeLimitOf(c.planners[0]), 3.0);
  EXPECT_DOUBLE_EQ(c.timeLimitOf(c.planners[1]), 30.0);
  EXPECT_EQ(c.runsOf(c.planners[0]), 7);
  EXPECT_EQ(c.runsOf(c.planners[1]), 2);
  EXPECT_EQ(*c.seed, 42u);
  EXPECT_EQ(c.report.reference, "kinodynamic_astar");

  BenchmarkConfig o = c;
  o.overrideTimeLimit(0.5);
  o.overrideRuns(1);
  EXPECT_DOUBLE_EQ(o.timeLimitOf(o.planners[1]), 0.5);
  EXPECT_EQ(o.runsOf(o.planners[1]), 1);
}

TEST(BenchmarkConfig, RelativePathsBesideTheFileThenTheCurrentDirectory) {
  TempDir dir("cfg");
  std::filesystem::create_directories(dir.file("sub"));
  std::filesystem::copy_file(test::sourcePath("robots/jueying_mini.yaml"), dir.file("sub/robot.yaml"));
  // robot.yaml beside the file; the map relative to the current directory (the source tree in CTest).
  const std::string cwdMap = std::filesystem::relative(test::sourcePath("maps/polygon_world_20m.yaml")).string();
  const std::string file = dir.write("sub/b.yaml", "name: t\nrobot: robot.yaml\nmaps:\n  - file: " + cwdMap +
                                                      "\n    name: small\n" + kQueries + kPlanners);
  const BenchmarkConfig c = BenchmarkConfig::fromYaml(file);
  EXPECT_EQ(std::filesystem::canonical(c.robot_path), std::filesystem::canonical(dir.file("sub/robot.yaml")));
  EXPECT_EQ(std::filesystem::canonical(c.maps[0].path),
            std::filesystem::canonical(test::sourcePath("maps/polygon_world_20m.yaml")));
  EXPECT_EQ(c.maps[0].name, "small");
}

TEST(BenchmarkConfig, BadInputNamesFileFieldAndValue) {
  expectError(header() + kQueries + kPlanners + "colour: blue\n", {"unknown field", "colour"});
  expectError(header() + kQueries + kPlanners + "runs: 0\n", {"runs", "0"});
  expectError(header() + kQueries + kPlanners + "runs: many\n", {"runs", "many"});
  expectError(header() + kQueries + kPlanners + "time_limit: -2\n", {"time_limit", "-2"});
  expectError(header() + kQueries + "planners:\n  - planner: warp_drive\n", {"planners[0].planner", "warp_drive"});
  expectError(header() + kQueries + "planners:\n  - planner: sst\n  - planner: sst\n", {"planners[1].name", "duplicate"});
  expectError(header() + kQueries + "planners:\n  - planner: sst\n    speed: 3\n", {"planners[0].speed"});
  expectError(header() + kQueries + "planners:\n  - planner: sst\n    params: {goal_bias: [1, 2]}\n",
              {"planners[0].params.goal_bias"});
  expectError(header() + kQueries + "planners:\n  - planner: sst\n    name: 'a b'\n", {"planners[0].name", "a b"});
  expectError(header() + "queries:\n  - start: [2, 2]\n" + kPlanners, {"queries[0].goal", "missing"});
  expectError(header() + "queries:\n  - start: [2]\n    goal: [3, 3]\n" + kPlanners, {"queries[0].start"});
  expectError(header() + "queries:\n  - map: nowhere\n    start: [2, 2]\n    goal: [3, 3]\n" + kPlanners,
              {"queries[0].map", "nowhere"});
  expectError(header() + "queries:\n  - random: {count: 0}\n" + kPlanners, {"queries[0].random.count", "0"});
  expectError(header() + "queries:\n  - random: {count: 2, min_distance: 5, max_distance: 3}\n" + kPlanners,
              {"queries[0].random.max_distance", "3"});
  expectError(header() + "queries:\n  - random: {count: 2}\n    start: [1, 1]\n    goal: [2, 2]\n" + kPlanners,
              {"queries[0].random"});
  expectError(header() + "queries: []\n" + kPlanners, {"queries", "non-empty"});
  expectError(header() + kQueries + kPlanners + "problem: {geometric_space: r3}\n", {"problem.geometric_space", "r3"});
  expectError(header() + kQueries + kPlanners + "problem: {collision_check: maybe}\n",
              {"problem.collision_check", "maybe"});
  expectError(header() + kQueries + kPlanners + "problem: {cost_threshold: 300}\n", {"problem.cost_threshold", "300"});
  expectError(header() + kQueries + kPlanners + "problem: {rho: 0}\n", {"problem.rho", "0"});
  expectError(header() + kQueries + kPlanners + "problem: {time_parameterization: {max_jerk: 1}}\n",
              {"problem.time_parameterization.max_jerk"});
  expectError(header() + kQueries + kPlanners + "problem: {time_parameterization: {model: holonomic}}\n",
              {"problem.time_parameterization.model", "holonomic"});
  expectError(header() + kQueries + kPlanners + "report: {reference: rrt}\n", {"report.reference", "rrt"});
  expectError(header() + kQueries + kPlanners + "seed: 1.5\n", {"seed", "1.5"});
  expectError("name: t\nrobot: no/such/robot.yaml\nmaps:\n  - file: x.yaml\n" + kQueries + kPlanners,
              {"robot", "no/such/robot.yaml", "not found"});
  expectError("name: 't t'\nrobot: x\n", {"name", "t t"});
  expectError(header() + "  - file: " + test::sourcePath("maps/polygon_world_20m.yaml") + "\n" + kQueries + kPlanners,
              {"maps[1].name", "duplicate"});
}

}  // namespace
}  // namespace kinonav
