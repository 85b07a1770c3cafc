// How fast the closed loop (Kinodynamic A* + TEB local planner + tracker + simulated quadruped, in
// virtual time) walks, against its own first global plan and against the physical bound
// L / v_max + v_max / a_max, with L the shortest collision-free route (issue 13): the robot
// centre's shortest route on the true world (cells below the inscribed cost), an 8-connected grid
// path pulled taut (ShortestRoute.h), the definition benchmarks/closed_loop.py uses too.

#include "kinonav/navigation/ScenarioRunner.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"

#include "ShortestRoute.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

using namespace kinonav;

namespace {

/// The shortest route from the scenario's start to its goal on the true world [m].
double shortestRouteLength(const ScenarioRun& run) {
  const Costmap costmap(run.world.trueGrid(), run.robot);
  const NavigationGoal& goal = run.scenario.goals.back();
  const auto route = test::shortestRoute(costmap, costs::kInscribed, run.scenario.start.x, run.scenario.start.y, goal.x, goal.y);
  EXPECT_FALSE(route.empty());
  return test::routeLength(route);
}

double physicalBound(const ScenarioRun& run) {
  return shortestRouteLength(run) / run.robot.max_vel_x + run.robot.max_vel_x / run.robot.acc_lim_x;
}

ScenarioRun runBundled(const std::string& file) {
  const Scenario scenario = Scenario::fromYaml(test::sourcePath(file));
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  return runScenario(scenario, options);
}

}  // namespace

TEST(ClosedLoopSpeed, ShortestRouteOnAnEmptyMapIsTheStraightLine) {
  // The bound's own check: 22 m apart on an empty map the taut route is the straight line.
  const Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/empty_sideways.yaml"));
  ScenarioRun run;
  run.scenario = scenario;
  run.robot = RobotModel::fromYaml(scenario.robot_path);
  run.world = scenario.buildWorld(loadMap(scenario.map_path));
  const double L = shortestRouteLength(run);
  const double straight = std::hypot(scenario.goals.back().x - scenario.start.x, scenario.goals.back().y - scenario.start.y);
  EXPECT_NEAR(L, straight, 1e-9);
}

TEST(ClosedLoopSpeed, SidewaysGoalOnAnEmptyMapKeepsItsPlansPromise) {
  // Issue 13: the goal 22 m to the robot's right, start and goal facing +y. The loop must turn, walk
  // forward at the limit and turn back within 1.2 x the duration of its own first global plan
  // (measured before the fixes: 47.3 s for a 30.5 s plan, the band stalling for about a second every
  // few cycles; 36.6 s after them, 35.9 s with the band merging into the plan, BandMerge).
  const ScenarioRun run = runBundled("scenarios/empty_sideways.yaml");
  ASSERT_TRUE(run.report.arrived) << run.report.error;
  EXPECT_EQ(run.report.collisions, 0u);
  ASSERT_FALSE(run.plans.empty());
  const double planned = run.plans.front().duration();
  EXPECT_LE(run.report.total_time_s, 1.2 * planned + 1e-6) << "planned " << planned << " s";
}

TEST(ClosedLoopSpeedLong, DemoScenarioAgainstThePhysicalBound) {
  if (!std::getenv("KINONAV_LONG_TESTS")) GTEST_SKIP() << "long (ctest -L long runs it)";
  // scenarios/default.yaml (40 m through the polygon world, a box the map does not know, a walker
  // crossing the route), bound 50.5 s (L = 37.3 m). Where the robot meets the walker decides many
  // seconds, and a change of 1e-9 in the TEB solver moves one run by up to 20 s, so the median over
  // ten seeds is judged, not one run: issue 13's target, 1.3 x the bound (the median is 1.29 x,
  // 65.35 s, since the planner checks every point of a motion: kinodynamic_astar.md, "Continuous
  // centre check"; closed_loop_breakdown.md).
  const Scenario bundled = Scenario::fromYaml(test::sourcePath("scenarios/default.yaml"));
  std::vector<double> ratios;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    Scenario scenario = bundled;
    scenario.seed = seed;
    ScenarioRunOptions options;
    options.frame_period = 0.0;
    const ScenarioRun run = runScenario(scenario, options);
    ASSERT_TRUE(run.report.arrived) << "seed " << seed << ": " << run.report.error;
    EXPECT_EQ(run.report.collisions, 0u) << "seed " << seed;
    ratios.push_back(run.report.total_time_s / physicalBound(run));
  }
  std::sort(ratios.begin(), ratios.end());
  EXPECT_LE(0.5 * (ratios[4] + ratios[5]), 1.3) << "median of ten seeds; worst " << ratios.back();
}
