// The run view's data from a real short closed loop (a box the map does not know, a walker): one
// column entry per executed state and per local cycle (with its costmap time), every adopted plan,
// the walker where MovingObstacle puts it, the outcome; and a run stopped by its time limit is
// marked as a timeout.

#include "kinonav/navigation/RunView.h"

#include "TestSupport.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <string>

namespace kinonav {
namespace {

Scenario shortScenario(const test::TempDir& dir, double timeLimit) {
  return Scenario::fromYaml(dir.write(
      "short.yaml", "map: " + test::sourcePath("maps/polygon_world_30m.yaml") +
                        "\nrobot: " + test::sourcePath("robots/jueying_mini.yaml") +
                        "\nstart: {x: 2.0, y: 2.0, yaw: 0.0}\ngoal: {x: 4.5, y: 2.0, yaw: 0.0}\n"
                        "world: {add: [{box: {center: [3.5, 3.3], size: [0.4, 0.4]}}]}\n"
                        "moving_obstacles:\n  - {name: walker, disc: {radius: 0.25}, waypoints: [[3.0, 4.2], [5.5, 4.2]], speed: 0.3}\n"
                        "time_limit: " + std::to_string(timeLimit) + "\nseed: 3\n"));
}

TEST(RunView, ColumnsMatchTheRunAndTheWalkerIsWhereItWas) {
  test::TempDir dir("run_view");
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(shortScenario(dir, 30.0), options);
  ASSERT_TRUE(run.report.success);
  const nlohmann::json j = nlohmann::json::parse(runViewJson(run, "short </script>", "{\"seed\": 3}"));
  EXPECT_EQ(j["kind"], "run");
  EXPECT_EQ(j["title"], "short </script>");
  EXPECT_EQ(j["outcome"]["result"], "success");
  EXPECT_EQ(j["summary"]["seed"], 3);
  const auto& executed = run.report.executed.samples();
  ASSERT_EQ(j["executed"]["t"].size(), executed.size());
  for (std::size_t i = 0; i < executed.size(); i += 37) {
    EXPECT_NEAR(j["executed"]["x"][i].get<double>(), executed[i].x, 5e-5);
    EXPECT_NEAR(j["executed"]["yaw"][i].get<double>(), executed[i].yaw, 5e-5);
  }
  ASSERT_FALSE(run.cycles.empty());
  EXPECT_EQ(run.report.cycle_costmap_s.size(), run.cycles.size());
  for (const char* column : {"t", "global_s", "local_s", "costmap_s", "check_s", "clearance_m"})
    EXPECT_EQ(j["cycles"][column].size(), run.cycles.size()) << column;
  for (const auto& c : j["cycles"]["costmap_s"]) EXPECT_GE(c.get<double>(), 0.0);
  std::size_t plans = 0;
  for (const Trajectory& p : run.plans) plans += p.empty() ? 0 : 1;
  EXPECT_EQ(j["plans"].size(), plans);
  EXPECT_EQ(j["world"]["added"].size(), 1u);
  ASSERT_EQ(j["moving"].size(), 1u);
  const nlohmann::json& walker = j["moving"][0];
  EXPECT_EQ(walker["name"], "walker");
  EXPECT_DOUBLE_EQ(walker["body"]["radius"].get<double>(), 0.25);
  const MovingObstacle& truth = run.world.movingObstacles().front();
  for (std::size_t i = 0; i < walker["t"].size(); ++i) {
    const Eigen::Vector2d p = truth.positionAt(walker["t"][i].get<double>());
    EXPECT_NEAR(walker["x"][i].get<double>(), p.x(), 1e-3);
    EXPECT_NEAR(walker["y"][i].get<double>(), p.y(), 1e-3);
  }
  EXPECT_NEAR(walker["t"].back().get<double>(), executed.back().t, 1e-4);  // until the run's end
}

TEST(RunView, RunStoppedByItsTimeLimitIsATimeout) {
  test::TempDir dir("run_view_timeout");
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(shortScenario(dir, 1.0), options);
  const nlohmann::json j = nlohmann::json::parse(runViewJson(run, "stopped"));
  EXPECT_EQ(j["outcome"]["result"], "timeout");
  EXPECT_FALSE(j["outcome"]["success"].get<bool>());
  EXPECT_TRUE(j["summary"].is_null());
  EXPECT_TRUE(j["goals"][0]["reached_s"].is_null());
}

}  // namespace
}  // namespace kinonav
