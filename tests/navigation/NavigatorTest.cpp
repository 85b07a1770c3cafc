// The navigator and the loop with stand-in planners (a straight line and a band that copies its
// reference), so that the replanning, safety and goal logic is tested without the real planners.

#include "kinonav/navigation/Navigator.h"
#include "kinonav/navigation/SimulatedRobotBackend.h"
#include "kinonav/navigation/Simulation.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"

#include "NavigationLoop.h"
#include "StandInPlanners.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <utility>
#include <vector>

using namespace kinonav;

using namespace kinonav::test;

namespace {

// The test robot on the shared loop with the band-copying local planner, simulated from a start pose.
struct Loop : NavigationLoop {
  std::unique_ptr<SimulatedRobotBackend> backend;

  Loop(OccupancyGrid known, SimWorld truth, std::unique_ptr<GlobalPlanner> global, std::vector<NavigationGoal> goals,
       PlanarPose start, NavigatorParams params = {})
      : NavigationLoop(testRobot(), known, std::move(truth), std::move(global), std::make_unique<CopyBand>(),
                       std::move(goals), params) {
    backend = std::make_unique<SimulatedRobotBackend>(robot, SimulatedQuadrupedParams{}, start, BodyVelocity{});
    settings.time_limit = 60.0;
    settings.local_rate = params.local_rate;
    settings.command_rate = params.command_rate;
  }
  SimulationReport run() { return NavigationLoop::run(*backend); }
};

}  // namespace

TEST(SeriesSummary, NearestRankPercentile) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  const SeriesSummary s = SeriesSummary::of(v);
  EXPECT_EQ(s.count, 100u);
  EXPECT_DOUBLE_EQ(s.mean, 50.5);
  EXPECT_DOUBLE_EQ(s.p95, 95.0);
  EXPECT_DOUBLE_EQ(s.max, 100.0);
  EXPECT_DOUBLE_EQ(SeriesSummary::of({3.0}).p95, 3.0);
  EXPECT_EQ(SeriesSummary::of({}).count, 0u);
}

TEST(BandTracker, ZeroWithoutBandAndFollowsAStraightBand) {
  const RobotModel robot = testRobot();
  ControllerSettings feedforward;
  feedforward.law = "feedforward";
  feedforward.lookahead = 0.15;
  BandTracker tracker(robot, feedforward);
  TrajectorySample state;
  const BodyVelocity none = tracker.command(state);
  EXPECT_EQ(none.vx, 0.0);
  EXPECT_EQ(none.wz, 0.0);
  // Band along +y at 0.4 m/s while the robot faces +y: the command is forward motion.
  Trajectory band;
  for (int k = 0; k <= 50; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.y = 0.04 * k;
    s.yaw = M_PI / 2;
    s.vy = 0.4;
    band.append(s);
  }
  tracker.setBand(band);
  state.yaw = M_PI / 2;
  const BodyVelocity c = tracker.command(state);
  EXPECT_NEAR(c.vx, 0.4, 1e-9);
  EXPECT_NEAR(c.vy, 0.0, 1e-9);
  EXPECT_NEAR(c.wz, 0.0, 1e-9);
  // Behind the band by 0.1 m: the position gain adds k * 0.1 forward; sideways error -> lateral.
  state.y = -0.1;
  state.x = 0.05;
  const BodyVelocity d = tracker.command(state);
  EXPECT_NEAR(d.vx, 0.4 + 0.1, 1e-9);
  EXPECT_NEAR(d.vy, 0.05, 1e-9);  // body y points to world -x
  // Closed loop with the simulated base (lag 0.15 s, limits): the error stays small.
  SimulatedQuadruped sim(robot, SimulatedQuadrupedParams{}, PlanarPose{0.0, 0.0, M_PI / 2});
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    TrajectorySample est = toSample(sim.odometry());
    est.t = sim.time();
    const BodyVelocity u = tracker.command(est);
    sim.setCommand(u.vx, u.vy, u.wz);
    sim.step(0.02);
    const TrajectorySample want = band.sampleAt(sim.time());
    if (sim.time() > 2.0 && sim.time() < 4.5)
      worst = std::max(worst, std::hypot(sim.pose().x - want.x, sim.pose().y - want.y));
  }
  // The band starts at 0.4 m/s, the robot at rest: the start-up error decays as exp(-k_position t).
  EXPECT_LT(worst, 0.03);
  // Past the end of the band the robot is regulated to its last pose and stops there.
  EXPECT_NEAR(sim.pose().y, 2.0, 0.05);
  EXPECT_NEAR(std::hypot(sim.vx(), sim.vy()), 0.0, 0.02);
}

TEST(BandTracker, CarrotHeadsForTheBandOneLookaheadLater) {
  const RobotModel robot = testRobot();
  BandTracker tracker(robot, ControllerSettings{});  // carrot, T = 0.5 s
  Trajectory band;
  for (int k = 0; k <= 50; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.y = 0.04 * k;
    s.yaw = M_PI / 2;
    s.vy = 0.4;
    band.append(s);
  }
  tracker.setBand(band);
  TrajectorySample state;
  state.yaw = M_PI / 2;
  BodyVelocity c = tracker.command(state);
  EXPECT_NEAR(c.vx, 0.4, 1e-9);  // (0.2 - 0) / 0.5
  EXPECT_NEAR(c.vy, 0.0, 1e-9);
  state.y = -0.1;
  state.x = 0.05;
  c = tracker.command(state);
  EXPECT_NEAR(c.vx, (0.2 + 0.1) / 0.5, 1e-9);
  EXPECT_NEAR(c.vy, 0.05 / 0.5, 1e-9);
  // A band that hesitates (no motion for its first 0.3 s) still gets the robot going.
  Trajectory hesitant;
  for (int k = 0; k <= 20; ++k) {
    TrajectorySample s;
    s.t = 0.1 * k;
    s.x = k <= 3 ? 0.0 : 0.05 * (k - 3);
    hesitant.append(s);
  }
  tracker.setBand(hesitant);
  TrajectorySample still;
  EXPECT_NEAR(tracker.command(still).vx, 0.1 / 0.5, 1e-9);
  // Closed loop on the straight band: the error settles.
  tracker.setBand(band);
  SimulatedQuadruped sim(robot, SimulatedQuadrupedParams{}, PlanarPose{0.0, 0.0, M_PI / 2});
  double worst = 0.0;
  for (int k = 0; k < 400; ++k) {
    TrajectorySample est = toSample(sim.odometry());
    est.t = sim.time();
    const BodyVelocity u = tracker.command(est);
    sim.setCommand(u.vx, u.vy, u.wz);
    sim.step(0.02);
    const TrajectorySample want = band.sampleAt(sim.time());
    if (sim.time() > 2.0 && sim.time() < 4.5)
      worst = std::max(worst, std::hypot(sim.pose().x - want.x, sim.pose().y - want.y));
  }
  EXPECT_LT(worst, 0.05);
  EXPECT_NEAR(sim.pose().y, 2.0, 0.03);
  EXPECT_THROW(BandTracker(robot, ControllerSettings{"magic", 0.5, 1.0, 1.0}), InputError);
}

TEST(Navigator, ReachesGoalOnOpenMapWithoutCollision) {
  OccupancyGrid known(200, 120, 0.05);
  Loop loop(known, SimWorld(known), std::make_unique<StraightLinePlanner>(), {{8.0, 4.0, 0.5, 0.0}},
            PlanarPose{1.0, 1.0, 0.0});
  const SimulationReport r = loop.run();
  EXPECT_TRUE(r.success) << r.error;
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_FALSE(r.timeout);
  const auto& end = r.executed.back();
  EXPECT_NEAR(end.x, 8.0, 0.15);
  EXPECT_NEAR(end.y, 4.0, 0.15);
  EXPECT_NEAR(angleDifference(end.yaw, 0.5), 0.0, 0.15);
  EXPECT_GT(r.length_m, std::hypot(7.0, 3.0) - 0.3);
  EXPECT_LT(r.length_m, std::hypot(7.0, 3.0) + 1.0);
  EXPECT_GT(r.effort, 0.0);
  EXPECT_EQ(r.replans, 0u);
  EXPECT_GT(r.total_time_s, std::hypot(7.0, 3.0) / 0.75);
  EXPECT_GT(r.local_s.count, 50u);
  EXPECT_EQ(r.global_s.count, 1u);
}

TEST(Navigator, ThrowingPeriodicReplanKeepsTheValidPlanAndIsReported) {
  OccupancyGrid known(200, 120, 0.05);
  NavigatorParams params;
  params.replan_period = 2.0;  // the second plan (at t = 2 s) throws
  Loop loop(known, SimWorld(known), std::make_unique<ThrowingPlanner>(1), {{9.0, 1.0, 0.0, 0.0}},
            PlanarPose{1.0, 1.0, 0.0}, params);
  loop.settings.time_limit = 8.0;
  loop.settings.frame_period = 0.0;
  const SimulationReport r = loop.run();
  EXPECT_FALSE(r.success);
  EXPECT_TRUE(r.timeout);
  EXPECT_NE(r.error.find("planner exploded on purpose"), std::string::npos) << r.error;
  EXPECT_GE(r.planner_failures, 1u);
  // The old plan is not blocked, so the robot keeps following it (8 m at 0.5 m/s: still on its way).
  EXPECT_GT(r.executed.back().x, 3.0);
  EXPECT_EQ(loop.navigator->status(), NavigatorStatus::Navigating);
}

TEST(Navigator, PlannerExceptionWithoutUsablePlanStopsTheRobot) {
  OccupancyGrid known(200, 120, 0.05);
  // Moving at 0.5 m/s when the run starts; the very first plan throws: the command is zero and
  // the robot comes to rest, never crashing.
  Loop loop(known, SimWorld(known), std::make_unique<ThrowingPlanner>(0), {{9.0, 1.0, 0.0, 0.0}},
            PlanarPose{1.0, 3.0, 0.0});
  loop.backend = std::make_unique<SimulatedRobotBackend>(loop.robot, SimulatedQuadrupedParams{},
                                                         PlanarPose{1.0, 3.0, 0.0}, BodyVelocity{0.5, 0.0, 0.0});
  loop.settings.time_limit = 3.0;
  const SimulationReport r = loop.run();
  EXPECT_FALSE(r.success);
  EXPECT_EQ(loop.navigator->status(), NavigatorStatus::Stopped);
  EXPECT_NE(r.error.find("planner exploded on purpose"), std::string::npos) << r.error;
  EXPECT_EQ(r.zero_command_cycles, r.local_s.count);
  bool sawStopped = false;
  for (const auto& e : loop.navigator->events()) sawStopped |= e.kind == NavigatorEvent::Kind::Stopped;
  EXPECT_TRUE(sawStopped);
  const TrajectorySample& end = r.executed.back();
  EXPECT_NEAR(std::hypot(end.vx, end.vy), 0.0, 1e-6);
  // Braking from 0.5 m/s at 1 m/s^2 (with the lag) takes well under a metre.
  EXPECT_LT(end.x, 1.0 + 0.5);
  const BodyVelocity c = loop.navigator->command(end);
  EXPECT_EQ(c.vx, 0.0);
  EXPECT_EQ(c.vy, 0.0);
  EXPECT_EQ(c.wz, 0.0);
}

TEST(Navigator, ReplansWhenAnUnknownObstacleBlocksThePath) {
  OccupancyGrid known(240, 120, 0.05);
  SimWorld truth(known);
  truth.addObstacle(Shape::box({6.0, 1.5}, 0.6, 1.6));  // right on the straight line y = 1.5
  auto planner = std::make_unique<StraightLinePlanner>();
  StraightLinePlanner* raw = planner.get();
  Loop loop(known, std::move(truth), std::move(planner), {{11.0, 1.5, 0.0, 0.0}}, PlanarPose{1.0, 1.5, 0.0});
  loop.settings.time_limit = 20.0;
  const SimulationReport r = loop.run();
  // The straight-line planner cannot go around: once the lidar reveals the box the plan is blocked,
  // the replan (the same line) is blocked too, and the navigator must stop the robot short of it.
  EXPECT_FALSE(r.success);
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_GE(raw->calls, 2);
  bool blocked = false;
  for (const auto& e : loop.navigator->events()) blocked |= e.kind == NavigatorEvent::Kind::Blocked;
  EXPECT_TRUE(blocked);
  EXPECT_LT(r.executed.back().x, 6.0 - 0.3 - 0.3);
}

TEST(Navigator, ViaPointsAreReachedInOrderAndHeld) {
  OccupancyGrid known(200, 160, 0.05);
  Loop loop(known, SimWorld(known), std::make_unique<StraightLinePlanner>(),
            {{3.0, 2.0, M_PI / 2, 2.0}, {6.0, 2.0, 0.0, 0.0}, {6.0, 5.0, M_PI, 0.0}}, PlanarPose{1.0, 2.0, 0.0});
  const SimulationReport r = loop.run();
  ASSERT_TRUE(r.success) << r.error;
  ASSERT_EQ(r.goal_times.size(), 3u);
  EXPECT_LT(r.goal_times[0], r.goal_times[1]);
  EXPECT_LT(r.goal_times[1], r.goal_times[2]);
  // Held at the first via point for its dwell: the robot stays put for 2 s after reaching it.
  for (const auto& s : r.executed.samples())
    if (s.t > r.goal_times[0] + 0.05 && s.t < r.goal_times[0] + 1.95) {
      EXPECT_NEAR(s.x, 3.0, 0.16);
      EXPECT_NEAR(s.y, 2.0, 0.16);
    }
  EXPECT_GE(r.goal_times[1] - r.goal_times[0], 2.0);
  EXPECT_EQ(r.global_s.count, 3u);  // one plan per goal
}

namespace {
/// The straight line, but failing while any of it lies on an inscribed (or worse) costmap cell:
/// a planner that cannot go around what blocks its plan.
class BlockedLinePlanner : public StraightLinePlanner {
public:
  GlobalPlanResult plan(const GlobalPlanRequest& r) override {
    GlobalPlanResult out = StraightLinePlanner::plan(r);
    for (const auto& s : out.trajectory.samples())
      if (r.costmap->cost(s.x, s.y) >= costs::kInscribed) {
        out.solved = false;
        out.message = "the line is blocked";
        break;
      }
    return out;
  }
};

/// The robot from (1, 4) to (12, 4) on the empty \p known grid with \p walkers (0.3 m discs at
/// constant velocity, from \p starts with \p velocities), 60 s, no frames.
Loop routeWithWalkers(const OccupancyGrid& known, const std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>>& walkers,
                      std::unique_ptr<GlobalPlanner> planner, const NavigatorParams& params) {
  SimWorld truth(known);
  for (const auto& [start, velocity] : walkers)
    truth.addMovingObstacle(MovingObstacle::constantVelocity("walker", Shape::disc({0.0, 0.0}, 0.3), start, velocity));
  Loop loop(known, std::move(truth), std::move(planner), {{12.0, 4.0, 0.0, 0.0}}, PlanarPose{1.0, 4.0, 0.0}, params);
  loop.settings.time_limit = 60.0;
  loop.settings.frame_period = 0.0;
  return loop;
}

/// A walker coming head-on along the robot's route y = 4 at 0.4 m/s; it does not avoid the robot.
Loop headOnWalker(bool evade) {
  NavigatorParams params;
  params.evasion.enabled = evade;
  return routeWithWalkers(OccupancyGrid(280, 160, 0.05), {{{13.0, 4.0}, {-0.4, 0.0}}},  // 14 m x 8 m, empty
                          std::make_unique<BlockedLinePlanner>(), params);
}
}  // namespace

TEST(Navigator, StoppingInAWalkersLaneGetsTheRobotHit) {
  // The control case of the next test: without evasion the blocked plan stops the robot on the
  // walker's line and the walker walks into it.
  Loop loop = headOnWalker(false);
  const SimulationReport r = loop.run();
  EXPECT_GE(r.collisions, 1u);
  EXPECT_EQ(r.evasions, 0u);
}

TEST(Navigator, EvadesAWalkerAndResumesOnceItHasPassed) {
  Loop loop = headOnWalker(true);
  const SimulationReport r = loop.run();
  EXPECT_TRUE(r.success) << r.error;
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_GE(r.evasions, 1u);
  EXPECT_EQ(r.evasions, loop.navigator->evasions());
  bool evading = false, resumed = false;
  for (const auto& e : loop.navigator->events()) {
    evading |= e.kind == NavigatorEvent::Kind::Evasion;
    resumed |= evading && e.kind == NavigatorEvent::Kind::Replan && e.detail == "after evasion";
  }
  EXPECT_TRUE(resumed);
  // It left the line y = 4 while the walker passed (disc 0.3 m + half the robot's width 0.2 m).
  const MovingObstacle& walker = loop.world.movingObstacles().front();
  double offsetWhenPassing = 0.0;
  for (const auto& s : r.executed.samples())
    if (std::fabs(walker.positionAt(s.t).x() - s.x) < 0.3) offsetWhenPassing = std::max(offsetWhenPassing, std::fabs(s.y - 4.0));
  EXPECT_GT(offsetWhenPassing, 0.5);
  // Within the limits all along (the simulated base clamps, the manoeuvre respects them).
  for (const auto& s : r.executed.samples()) {
    const BodyVelocity b = toBodyFrame(s);
    EXPECT_LE(b.vx, loop.robot.max_vel_x + 1e-6);
    EXPECT_LE(std::fabs(b.vy), loop.robot.max_vel_y + 1e-6);
  }
}

namespace {
/// Dwelling 15 s at the via point (6, 4) while a blind walker walks down x = 6 through it.
Loop walkerThroughAViaPoint(bool evade) {
  OccupancyGrid known(280, 320, 0.05);  // 14 m x 16 m, empty
  SimWorld truth(known);
  truth.addMovingObstacle(
      MovingObstacle::constantVelocity("walker", Shape::disc({0.0, 0.0}, 0.3), {6.0, 12.0}, {0.0, -0.4}));
  NavigatorParams params;
  params.evasion.enabled = evade;
  Loop loop(known, std::move(truth), std::make_unique<StraightLinePlanner>(),
            {{6.0, 4.0, 0.0, 15.0}, {12.0, 4.0, 0.0, 0.0}}, PlanarPose{1.0, 4.0, 0.0}, params);
  loop.settings.time_limit = 80.0;
  loop.settings.frame_period = 0.0;
  return loop;
}
}  // namespace

TEST(Navigator, DwellingInAWalkersLaneGetsTheRobotHit) {
  Loop loop = walkerThroughAViaPoint(false);
  const SimulationReport r = loop.run();
  EXPECT_GE(r.collisions, 1u);
}

TEST(Navigator, DwellingRobotEvadesAWalkerAndDwellsAgainOnReturn) {
  Loop loop = walkerThroughAViaPoint(true);
  const SimulationReport r = loop.run();
  EXPECT_TRUE(r.success) << r.error;
  EXPECT_EQ(r.collisions, 0u);
  EXPECT_GE(r.evasions, 1u);
  ASSERT_EQ(r.goal_times.size(), 2u);
  std::size_t viaReached = 0;
  double lastVia = 0.0, evadedAt = -1.0;
  for (const auto& e : loop.navigator->events()) {
    if (e.kind == NavigatorEvent::Kind::GoalReached && e.detail == "0") {
      ++viaReached;
      lastVia = e.t;
    }
    if (e.kind == NavigatorEvent::Kind::Evasion && evadedAt < 0.0) evadedAt = e.t;
  }
  EXPECT_EQ(viaReached, 2u) << "reached, left for the walker, reached again";
  EXPECT_GT(evadedAt, 0.0);
  EXPECT_GT(lastVia, evadedAt);
  // Held for the whole dwell after the return, then on to the goal.
  EXPECT_GE(r.goal_times[1] - lastVia, 15.0);
  EXPECT_DOUBLE_EQ(r.goal_times[0], lastVia);
}

namespace {
/// The robot walks the straight route y = 4 from x = 1 to x = 12 (a plan that cannot go around);
/// without \p crossing no walker, else a blind walker (0.4 m/s) crosses it at x = 6, walking +y,
/// timed to reach the route \p lateBy seconds after the robot's centre would cross x = 6 without
/// it (at \p crossing).
Loop crossingWalker(bool giveWay, double crossing, double lateBy) {
  NavigatorParams params;
  params.evasion.give_way = giveWay;
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector2d>> walkers;
  if (crossing > 0.0) walkers.push_back({{6.0, 4.0 - 0.4 * (crossing + lateBy)}, {0.0, 0.4}});
  return routeWithWalkers(OccupancyGrid(280, 200, 0.05), walkers, std::make_unique<StraightLinePlanner>(),  // 14 m x 10 m
                          params);
}

/// When the robot's centre first reaches x.
double timeAtX(const SimulationReport& r, double x) {
  for (const auto& s : r.executed.samples())
    if (s.x >= x) return s.t;
  return -1.0;
}
}  // namespace

TEST(Navigator, GivesWayOnItsRouteToAWalkerCrossingAheadInsteadOfSteppingAside) {
  Loop calmLoop = crossingWalker(false, 0.0, 0.0);
  const SimulationReport calm = calmLoop.run();
  ASSERT_TRUE(calm.success) << calm.error;
  const double crossing = timeAtX(calm, 6.0);
  ASSERT_GT(crossing, 0.0);
  // The walker reaches the route 1.5-2 s before the robot would: at its speed the robot would
  // meet the walker's disc. Without giving way the robot steps aside (an evasion off the route);
  // giving way it slows down on its route, passes behind the walker and loses less.
  for (double early : {1.5, 2.0}) {
    Loop stepping = crossingWalker(false, crossing, -early);
    const SimulationReport old = stepping.run();
    Loop yielding = crossingWalker(true, crossing, -early);
    const SimulationReport r = yielding.run();
    for (const SimulationReport* run : {&old, &r}) {
      EXPECT_TRUE(run->success) << early << ": " << run->error;
      EXPECT_EQ(run->collisions, 0u) << early;
      EXPECT_GT(run->min_clearance_m, 0.0) << early;
    }
    EXPECT_GE(old.evasions, 1u) << early;
    EXPECT_EQ(r.evasions, 0u) << early;
    double offRoute = 0.0;
    for (const auto& s : r.executed.samples()) offRoute = std::max(offRoute, std::fabs(s.y - 4.0));
    EXPECT_LT(offRoute, 0.05) << early;
    // Behind the walker: when the robot crosses x = 6 the walker's disc is past the robot's side.
    EXPECT_GT(yielding.world.movingObstacles().front().positionAt(timeAtX(r, 6.0)).y(), 4.0 + 0.3 + 0.2) << early;
    EXPECT_LT(r.total_time_s, old.total_time_s) << early;
  }
}
