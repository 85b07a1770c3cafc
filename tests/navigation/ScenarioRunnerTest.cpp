// The bundled closed-loop scenarios with the real stack (Kinodynamic A* + TEB local planner,
// lidar, costmap updates, simulated quadruped) in virtual time: an obstacle the map does not know
// and moving obstacles. Each must reach its goal without touching the true world, within the
// robot's limits, in bounded simulated time. And the same stack with a local planner that throws
// mid-run: the robot is stopped with zero commands and the error is reported.

#include "kinonav/navigation/ScenarioRunner.h"

#include "kinonav/common/Angles.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/navigation/RegistryGlobalPlanner.h"
#include "kinonav/navigation/TebLocalPlanner.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

using namespace kinonav;

namespace {

/// Every executed state within the robot's body-frame limits (the simulated base clamps its
/// commands; the tolerance covers the first-order lag's overshoot of nothing but rounding).
void expectWithinLimits(const ScenarioRun& run) {
  const RobotModel& r = run.robot;
  const double tol = 1e-3;
  for (const auto& s : run.report.executed.samples()) {
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const double vx = c * s.vx + sn * s.vy, vy = -sn * s.vx + c * s.vy;
    ASSERT_LE(vx, r.max_vel_x + tol) << "t = " << s.t;
    ASSERT_GE(vx, -r.max_vel_x_backwards - tol) << "t = " << s.t;
    ASSERT_LE(std::fabs(vy), r.max_vel_y + tol) << "t = " << s.t;
    ASSERT_LE(std::fabs(s.wz), r.max_vel_theta + tol) << "t = " << s.t;
  }
}

std::size_t countEvents(const ScenarioRun& run, NavigatorEvent::Kind kind) {
  std::size_t n = 0;
  for (const auto& e : run.events) n += e.kind == kind;
  return n;
}

void expectArrivedCleanly(const ScenarioRun& run) {
  const SimulationReport& r = run.report;
  EXPECT_TRUE(r.success) << r.error;
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_FALSE(r.timeout);
  EXPECT_GT(r.min_clearance_m, 0.0);
  const NavigationGoal& goal = run.scenario.goals.back();
  const TrajectorySample& end = r.executed.back();
  EXPECT_LE(std::hypot(end.x - goal.x, end.y - goal.y), run.scenario.navigation.goal_tolerance_xy + 1e-9);
  EXPECT_LE(std::fabs(angleDifference(end.yaw, goal.yaw)), run.scenario.navigation.goal_tolerance_yaw + 1e-9);
  expectWithinLimits(run);
}

/// A TEB local planner that throws from its \p failAt-th call on.
class ThrowingTeb : public TebLocalPlanner {
public:
  ThrowingTeb(const RobotModel& robot, TebConfig config, int failAt) : TebLocalPlanner(robot, config), failAt_(failAt) {}
  LocalPlanResult optimize(const LocalPlanRequest& request) override {
    if (++calls >= failAt_) throw std::runtime_error("local planner exploded on purpose");
    return TebLocalPlanner::optimize(request);
  }
  int calls = 0;

private:
  int failAt_;
};

/// The scenario's own Kinodynamic A*, throwing from its \p failAt-th plan on.
class ThrowingKinodynamicAStar : public RegistryGlobalPlanner {
public:
  /// \p calls counts the plans in the test's own variable: the planner dies with the run.
  ThrowingKinodynamicAStar(const Scenario& s, const RobotModel& robot, int failAt, int& calls)
      : RegistryGlobalPlanner(robot, s.planner, s.source), failAt_(failAt), calls_(calls) {}
  GlobalPlanResult plan(const GlobalPlanRequest& request) override {
    if (++calls_ >= failAt_) throw std::runtime_error("global planner exploded on purpose");
    return RegistryGlobalPlanner::plan(request);
  }

private:
  int failAt_;
  int& calls_;
};

}  // namespace

TEST(ScenarioRunner, UnknownObstacleIsRevealedAndAvoidedWithTeb) {
  const Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/unknown_obstacle.yaml"));
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(scenario, options);
  EXPECT_EQ(run.local_planner, "teb_omni");
  EXPECT_EQ(run.global_planner, "kinodynamic_astar");
  expectArrivedCleanly(run);
  // The wall (x = 7.5, y < 5.5) is not in the map; the lidar reveals it bit by bit as the robot
  // comes closer, the plan is blocked and replanned around the wall's top end.
  const OccupancyGrid known = loadMap(scenario.map_path);
  for (double y = 0.5; y < 5.4; y += 0.25) {
    int cx, cy;
    ASSERT_TRUE(known.worldToCell(7.5, y, cx, cy));
    ASSERT_EQ(known.at(cx, cy), CellState::Free) << "the scenario no longer tests an unknown obstacle (y = " << y << ")";
    EXPECT_EQ(run.world.trueGrid().at(cx, cy), CellState::Occupied) << y;
  }
  EXPECT_GE(countEvents(run, NavigatorEvent::Kind::Blocked), 1u);
  EXPECT_GE(run.report.replans, 1u);
  bool passedAbove = false;
  for (const auto& s : run.report.executed.samples()) passedAbove |= std::fabs(s.x - 7.5) < 0.1 && s.y > 5.5;
  EXPECT_TRUE(passedAbove);
  // Bounded: about 14 m of route at up to 0.75 m/s; generous for the crawl along the wall.
  EXPECT_LT(run.report.total_time_s, 90.0);
}

/// Closest approach of the robot's centre to the centre of moving obstacle \p index.
double closestApproach(const ScenarioRun& run, std::size_t index) {
  double best = 1e9;
  const MovingObstacle& m = run.world.movingObstacles().at(index);
  for (const auto& s : run.report.executed.samples()) best = std::min(best, (m.positionAt(s.t) - Eigen::Vector2d(s.x, s.y)).norm());
  return best;
}

TEST(ScenarioRunner, MovingObstacleCrossingTheRouteIsAvoidedWithTeb) {
  // The bundled moving-obstacle scenario up to just past its first walker, whose track ends on the
  // route (x = 3.5): the whole scenario is the long test below.
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/moving_obstacles.yaml"));
  ASSERT_EQ(scenario.moving_obstacles.size(), 2u);
  scenario.goals = {{3.5, 9.0, M_PI / 2, 0.0}};
  scenario.time_limit = 60.0;
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(scenario, options);
  EXPECT_EQ(run.local_planner, "teb_omni");
  expectArrivedCleanly(run);
  EXPECT_LT(closestApproach(run, 0), 2.0) << "the walker should come close to the robot";
  EXPECT_LT(run.report.total_time_s, 45.0);
}

TEST(ScenarioRunner, RobotStepsOutOfABlindWalkersLaneInsteadOfStoppingInIt) {
  // scenarios/walker_meets_robot.yaml: a blind walker (0.4 m/s, it does not avoid the robot) comes
  // back along its track just as the robot crosses it near (22, 22). Its predicted marks block the
  // plan and the replan fails; stopping there got the robot hit. The robot must evade instead,
  // wait, replan and reach the goal untouched.
  // When the robot reaches the track depends on every planner detail, so the encounter is timed
  // here: a first run without the walker gives the crossing time t*, then the walker walks the
  // track's direction at its speed (constant velocity) so that at t* it is 1.0 m short of the
  // crossing, coming towards it. (1.3 m when the loop walked slower; since the band is timed at the
  // limits the robot crosses faster, and at 1.3 m or 1.6 m the walker passes behind it without an
  // evasion being needed.)
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/walker_meets_robot.yaml"));
  ASSERT_EQ(scenario.moving_obstacles.size(), 1u);
  const MovingObstacle trackWalker = scenario.moving_obstacles[0];
  ASSERT_TRUE(trackWalker.isBouncing());
  const Eigen::Vector2d E = trackWalker.waypoints()[0], B = trackWalker.waypoints()[1];
  const Eigen::Vector2d towardsE = (E - B).normalized();
  const double speed = trackWalker.velocityAt(0.0).norm();
  ASSERT_NEAR(speed, 0.4, 1e-9);
  ScenarioRunOptions options;
  options.frame_period = 0.0;

  Scenario calm = scenario;
  calm.moving_obstacles.clear();
  const ScenarioRun calmRun = runScenario(calm, options);
  ASSERT_TRUE(calmRun.report.success);
  // t*: when the robot crosses the track's line (between its ends), and where.
  const Eigen::Vector2d normal(-towardsE.y(), towardsE.x());
  double tStar = -1.0;
  Eigen::Vector2d crossing = Eigen::Vector2d::Zero();
  const auto& samples = calmRun.report.executed.samples();
  for (std::size_t i = 1; i < samples.size() && tStar < 0.0; ++i) {
    const Eigen::Vector2d a(samples[i - 1].x, samples[i - 1].y), b(samples[i].x, samples[i].y);
    const double sa = normal.dot(a - B), sb = normal.dot(b - B);
    if ((sa < 0.0) == (sb < 0.0)) continue;
    // The walker below walks the track's line at constant velocity: where the route crosses that
    // line need not lie between the bouncing walker's ends (the route round the south of the
    // unknown box crosses it 1.8 m beyond B).
    const Eigen::Vector2d p = a + sa / (sa - sb) * (b - a);
    tStar = samples[i].t;
    crossing = p;
  }
  ASSERT_GT(tStar, 0.0) << "the robot's route no longer crosses the walker's line";
  const Eigen::Vector2d atTStar = crossing - 1.0 * towardsE;
  scenario.moving_obstacles = {MovingObstacle::constantVelocity(trackWalker.name(), trackWalker.body(),
                                                                atTStar - speed * tStar * towardsE, speed * towardsE)};

  const ScenarioRun run = runScenario(scenario, options);
  expectArrivedCleanly(run);
  EXPECT_GE(run.report.evasions, 1u);
  EXPECT_EQ(run.report.evasions, countEvents(run, NavigatorEvent::Kind::Evasion) -
                                     [&] {
                                       std::size_t carriedOn = 0;
                                       for (const auto& e : run.events)
                                         carriedOn += e.kind == NavigatorEvent::Kind::Evasion &&
                                                      e.detail.find("carrying on") != std::string::npos;
                                       return carriedOn;
                                     }());
  EXPECT_LT(closestApproach(run, 0), 1.5) << "the walker should meet the robot";
  // Replanned after the evasion and went on.
  bool resumed = false;
  for (const auto& e : run.events) resumed |= e.kind == NavigatorEvent::Kind::Replan && e.detail == "after evasion";
  EXPECT_TRUE(resumed);
  EXPECT_LT(run.report.total_time_s, 150.0);
}

TEST(ScenarioRunner, RobotStepsAsideWhileReplansKeepBeingBlockedByAWalker) {
  // scenarios/soak_walker_crossing: soak world 39. A blind walker crosses the route; every replan
  // succeeds and is blocked again by its predicted marks, so no plan ever fails. Evading only on a
  // failed plan left the robot creeping backwards in the lane until it was hit; it must evade
  // while the walker is still coming, and arrive untouched.
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/soak_walker_crossing/scenario.yaml"));
  ASSERT_FALSE(scenario.moving_obstacles.empty());
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(scenario, options);
  expectArrivedCleanly(run);
  EXPECT_GE(run.report.evasions, 1u);
  EXPECT_LT(closestApproach(run, 0), 1.5) << "walker1 should meet the robot";
  EXPECT_LT(run.report.total_time_s, 60.0);
}

namespace {
/// scenarios/soak_walker_turning (soak world 22) up to 12 s, past the moment the walker, having
/// walked away up its lane, turns back at its end (6.6 s) and comes down across the route.
ScenarioRun walkerTurningBack() {
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/soak_walker_turning/scenario.yaml"));
  EXPECT_EQ(scenario.moving_obstacles.size(), 1u);
  scenario.time_limit = 12.0;
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  return runScenario(scenario, options);
}
}  // namespace

TEST(ScenarioRunner, RobotKeepsOutOfTheLaneOfAWalkerThatMayTurnBack) {
  const ScenarioRun run = walkerTurningBack();
  const MovingObstacle& walker = run.world.movingObstacles().at(0);
  ASSERT_LT(walker.velocityAt(5.0).dot(walker.velocityAt(8.0)), 0.0) << "the walker should turn back within the run";
  EXPECT_EQ(run.report.collisions, 0u);
  EXPECT_GT(run.report.min_clearance_m, 0.0);
  EXPECT_LT(closestApproach(run, 0), 1.5) << "the walker should meet the robot";
  expectWithinLimits(run);
}

namespace {
/// The robot at rest on the walker's line at (22, 22), the walker 3 m away walking at it (0.4 m/s,
/// blind), and a goal inside an obstacle: every plan fails, so the navigator must stop or wait,
/// whatever the planners do. Full stack: lidar, costmap updater (its predicted discs), Kinodynamic
/// A*, tracker, simulated robot.
ScenarioRun standingInAWalkersLane(bool evade) {
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/walker_meets_robot.yaml"));
  scenario.start = StartState{22.0, 22.0, 0.785, 0.0, 0.0, 0.0};
  scenario.goals = {{25.5, 25.5, 0.0, 0.0}};
  scenario.time_limit = 25.0;
  scenario.navigation.evasion.enabled = evade;
  const OccupancyGrid known = loadMap(scenario.map_path);
  int cx, cy;
  EXPECT_TRUE(known.worldToCell(25.5, 25.5, cx, cy));
  EXPECT_EQ(known.at(cx, cy), CellState::Occupied) << "the goal should be unreachable";
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  return runScenario(scenario, options);
}
}  // namespace

TEST(ScenarioRunner, StoppedInABlindWalkersLaneTheRobotIsHit) {
  // The control case of the next test: stopping is the old behaviour and gets the robot hit.
  const ScenarioRun run = standingInAWalkersLane(false);
  EXPECT_GE(run.report.collisions, 1u);
  EXPECT_EQ(run.report.evasions, 0u);
}

TEST(ScenarioRunner, RobotAtRestInABlindWalkersLaneStepsOutOfIt) {
  const ScenarioRun run = standingInAWalkersLane(true);
  EXPECT_FALSE(run.report.arrived);
  EXPECT_EQ(run.report.collisions, 0u);
  EXPECT_GT(run.report.min_clearance_m, 0.0);
  EXPECT_GE(run.report.evasions, 1u);
  EXPECT_GE(countEvents(run, NavigatorEvent::Kind::Evasion), 1u);
  expectWithinLimits(run);
  // The walker went right through where the robot stood, and the robot was elsewhere then.
  const MovingObstacle& walker = run.world.movingObstacles().front();
  bool walkerCrossedStart = false;
  for (const auto& s : run.report.executed.samples()) {
    const Eigen::Vector2d w = walker.positionAt(s.t);
    if ((w - Eigen::Vector2d(22.0, 22.0)).norm() < 0.1) {
      walkerCrossedStart = true;
      EXPECT_GT(std::hypot(s.x - 22.0, s.y - 22.0), 0.6) << "t = " << s.t;
    }
  }
  EXPECT_TRUE(walkerCrossedStart);
}

TEST(ScenarioRunnerLong, MovingObstaclesAreAvoidedWithTeb) {
  if (!std::getenv("KINONAV_LONG_TESTS")) GTEST_SKIP() << "long (ctest -L long runs it)";
  const Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/moving_obstacles.yaml"));
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(scenario, options);
  EXPECT_EQ(run.local_planner, "teb_omni");
  expectArrivedCleanly(run);
  EXPECT_LT(closestApproach(run, 0), 2.0);
  EXPECT_LT(closestApproach(run, 1), 2.0);
  EXPECT_LT(run.report.total_time_s, 150.0);
}

TEST(ScenarioRunnerLong, BundledDefaultScenarioSucceeds) {
  if (!std::getenv("KINONAV_LONG_TESTS")) GTEST_SKIP() << "long (ctest -L long runs it)";
  const Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/default.yaml"));
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  const ScenarioRun run = runScenario(scenario, options);
  expectArrivedCleanly(run);
  // 40 m; measured 96.5 s with the walker at 0.4 m/s (110.1 s before the TEB warm-start interval
  // fix and the band timed at the limits; see ClosedLoopSpeedLong for the ratio to the bound).
  EXPECT_LT(run.report.total_time_s, 110.0);
}

TEST(ScenarioRunner, LocalPlannerExceptionStopsTheRobotAndIsReported) {
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/unknown_obstacle.yaml"));
  scenario.time_limit = 8.0;
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  ThrowingTeb* planner = nullptr;
  options.make_local = [&](const Scenario& s, const RobotModel& robot) {
    auto p = std::make_unique<ThrowingTeb>(robot, tebConfigOf(s, false), 40);  // at t = 3.9 s, under way
    planner = p.get();
    return p;
  };
  const ScenarioRun run = runScenario(scenario, options);
  ASSERT_NE(planner, nullptr);
  EXPECT_FALSE(run.report.success);
  EXPECT_NE(run.report.error.find("local planner exploded on purpose"), std::string::npos) << run.report.error;
  EXPECT_GE(run.report.planner_failures, 1u);
  EXPECT_GE(countEvents(run, NavigatorEvent::Kind::Stopped), 1u);
  EXPECT_EQ(run.report.collisions, 0u);
  // From the first failure on every cycle ends without a band: zero commands, the robot comes to rest.
  ASSERT_GE(run.cycles.size(), 60u);
  for (std::size_t i = 39; i < run.cycles.size(); ++i) EXPECT_FALSE(run.cycles[i].commanding) << "cycle " << i;
  EXPECT_EQ(run.report.zero_command_cycles, run.cycles.size() - 39);
  bool movedBefore = false;
  for (const auto& s : run.report.executed.samples()) movedBefore |= s.t < 3.9 && std::hypot(s.vx, s.vy) > 0.1;
  EXPECT_TRUE(movedBefore) << "the failure should come while the robot is walking";
  const TrajectorySample& end = run.report.executed.back();
  EXPECT_LT(std::hypot(end.vx, end.vy), 1e-3);
  EXPECT_LT(std::fabs(end.wz), 1e-3);
}

TEST(ScenarioRunner, GlobalPlannerExceptionOnABlockedPlanStopsTheRobotAndIsReported) {
  // unknown_obstacle.yaml with a lidar of 5 m: the first plan does not know the wall, and is
  // blocked as the lidar sees it; every replan throws, and a blocked plan must not be followed.
  // (With the scenario's 10 m the first plan, made after the first scan, walks round the wall.)
  Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/unknown_obstacle.yaml"));
  scenario.time_limit = 12.0;
  scenario.lidar.range_max = 5.0;
  ScenarioRunOptions options;
  options.frame_period = 0.0;
  int calls = 0;
  options.make_global = [&](const Scenario& s, const RobotModel& robot) {
    return std::make_unique<ThrowingKinodynamicAStar>(s, robot, 2, calls);
  };
  const ScenarioRun run = runScenario(scenario, options);
  ASSERT_GE(calls, 2);
  EXPECT_FALSE(run.report.success);
  EXPECT_NE(run.report.error.find("global planner exploded on purpose"), std::string::npos) << run.report.error;
  EXPECT_GE(run.report.planner_failures, 1u);
  EXPECT_GE(countEvents(run, NavigatorEvent::Kind::GlobalFailure), 1u);
  EXPECT_GE(countEvents(run, NavigatorEvent::Kind::Stopped), 1u);
  EXPECT_EQ(run.report.collisions, 0u);
  // Every cycle whose replan of a BLOCKED plan threw ends without a band (zero command); after a
  // failed periodic or no-progress replan the unblocked old plan may still be followed. In between,
  // the old plan is followed again whenever the latest costmap no longer blocks it (the noisy
  // lidar makes the wall's cells flicker), which the referee shows to be safe.
  std::size_t blockedFailures = 0;
  for (const auto& e : run.events) {
    if (e.kind != NavigatorEvent::Kind::GlobalFailure) continue;
    EXPECT_NE(e.detail.find("exploded on purpose"), std::string::npos) << e.detail;
    if (e.detail.find("(blocked)") == std::string::npos) continue;
    ++blockedFailures;
    const auto cycle = std::find_if(run.cycles.begin(), run.cycles.end(),
                                    [&](const CycleRecord& c) { return std::fabs(c.t - e.t) < 1e-9; });
    ASSERT_NE(cycle, run.cycles.end()) << e.t;
    EXPECT_TRUE(cycle->replanned);
    EXPECT_FALSE(cycle->commanding) << "t = " << e.t;
  }
  EXPECT_GE(blockedFailures, 1u);
  EXPECT_EQ(countEvents(run, NavigatorEvent::Kind::GlobalFailure), run.report.planner_failures);
  EXPECT_EQ(countEvents(run, NavigatorEvent::Kind::Replan), 1u);  // only the initial plan was adopted
}
