// TebLocalPlanner's guard against warm bands that would hold the robot still: hesitates() against
// hand-made bands; and on an open costmap, with the robot held at rest, every cycle's band (warm
// or fresh) starts moving it, ends on the reference and is not much slower than the plan; a walking
// robot on the demo's first horizon keeps its warm band.

#include "kinonav/navigation/TebLocalPlanner.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/navigation/ScenarioRunner.h"

#include "StandInPlanners.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

using namespace kinonav;
using namespace kinonav::test;

namespace {

/// Along +x from the origin: x(t) = position(t), sampled every 0.05 s for \p duration seconds.
template <typename F>
Trajectory bandAlongX(double duration, F position) {
  Trajectory band;
  for (int k = 0; k * 0.05 <= duration + 1e-9; ++k) {
    TrajectorySample s;
    s.t = 0.05 * k;
    s.x = position(s.t);
    band.append(s);
  }
  return band;
}

}  // namespace

TEST(TebLocalPlanner, HesitationIsABandThatBarelyMovesARobotAtRest) {
  const RobotModel robot = testRobot();  // acc_lim_x 1 m/s^2: 0.125 m in 0.5 s from rest
  const TebLocalPlanner planner(robot, TebConfig{});
  TrajectorySample atRest;
  // Backs off 3 cm first, then goes (what the warm start produced, measured in unknown_obstacle.yaml).
  const Trajectory backsOff = bandAlongX(5.0, [](double t) { return t < 0.4 ? -0.075 * t : -0.03 + 0.3 * (t - 0.4); });
  EXPECT_TRUE(planner.hesitates(backsOff, atRest));
  // Full acceleration from rest: not hesitating.
  const Trajectory accelerates = bandAlongX(5.0, [](double t) { return t < 0.75 ? 0.5 * t * t : 0.28 + 0.75 * (t - 0.75); });
  EXPECT_FALSE(planner.hesitates(accelerates, atRest));
  // A quarter of full acceleration is the threshold: just below hesitates, just above does not.
  EXPECT_TRUE(planner.hesitates(bandAlongX(5.0, [](double t) { return 0.2 * 0.5 * t * t; }), atRest));
  EXPECT_FALSE(planner.hesitates(bandAlongX(5.0, [](double t) { return 0.3 * 0.5 * t * t; }), atRest));
  // Turning on the spot is progress.
  Trajectory turns = bandAlongX(5.0, [](double) { return 0.0; });
  for (auto& s : turns.samples()) s.yaw = 0.5 * 0.52 * s.t * s.t;
  EXPECT_FALSE(planner.hesitates(turns, atRest));
  // A robot already moving, or a band about to end (arriving), is never "hesitating".
  TrajectorySample moving;
  moving.vx = 0.3;
  EXPECT_FALSE(planner.hesitates(backsOff, moving));
  EXPECT_FALSE(planner.hesitates(bandAlongX(0.8, [](double) { return 0.0; }), atRest));
  EXPECT_FALSE(planner.hesitates(Trajectory{}, atRest));
}

TEST(TebLocalPlanner, BandsFromRestStartMovingAndFollowThePlan) {
  const RobotModel robot = testRobot();
  OccupancyGrid grid(240, 120, 0.05);
  auto costmap = std::make_shared<const Costmap>(grid, robot, CostmapParams{});
  TebConfig config;
  config.time_budget = 0.0;  // iteration counts only: the same bands on any machine
  TebLocalPlanner planner(robot, config);
  StraightLinePlanner line;
  GlobalPlanRequest g;
  g.start.x = 1.0;
  g.start.y = 3.0;
  g.goal = {10.0, 3.0, 0.0, 0.0};
  const Trajectory plan = line.plan(g).trajectory;
  // The robot stays at rest (as if its commands were lost): every cycle's band must still move it.
  TrajectorySample robotState;
  robotState.x = 1.0;
  robotState.y = 3.0;
  for (int cycle = 0; cycle < 15; ++cycle) {
    robotState.t = 0.1 * cycle;
    LocalPlanRequest r;
    r.costmap = costmap;
    r.start = robotState;
    r.goal = g.goal;
    for (const auto& s : plan.samples()) {
      if (s.x > 7.0) break;
      TrajectorySample shifted = s;
      shifted.t += robotState.t;
      r.reference.append(shifted);
    }
    const LocalPlanResult out = planner.optimize(r);
    ASSERT_TRUE(out.ok) << out.message;
    EXPECT_FALSE(planner.hesitates(out.band, robotState)) << "cycle " << cycle;
    const TrajectorySample end = out.band.back();
    EXPECT_NEAR(end.x, r.reference.back().x, 0.2) << "cycle " << cycle;
    EXPECT_NEAR(end.y, 3.0, 0.2) << "cycle " << cycle;
    EXPECT_LT(out.band.duration(), TebLocalPlanner::kSlowBandFactor * (r.reference.back().t - r.reference.front().t) +
                                       TebLocalPlanner::kSlowBandSlack)
        << "cycle " << cycle;
  }
}

namespace {

/// The demo's first horizon (scenarios/default.yaml: its map, robot and Kinodynamic A* plan from its
/// start; with \p withBox the box the map does not know drawn in), walked from \p walkingFrom
/// seconds into the plan by a robot that follows its bands with a tracker's small errors while the
/// band's end stays put. Returns how many of the 60 cycles dropped their warm band for a fresh one;
/// \p walked: the distance covered.
std::size_t coldRestartsOnTheDemosFirstHorizon(bool withBox, double walkingFrom, double& walked) {
  const Scenario scenario = Scenario::fromYaml(test::sourcePath("scenarios/default.yaml"));
  const RobotModel robot = RobotModel::fromYaml(scenario.robot_path);
  const OccupancyGrid known = loadMap(scenario.map_path);
  const OccupancyGrid grid = withBox ? scenario.buildWorld(known).trueGrid() : known;
  auto costmap = std::make_shared<const Costmap>(grid, robot, scenario.costmap);
  GlobalPlanRequest g;
  g.costmap = costmap;
  g.start.x = scenario.start.x, g.start.y = scenario.start.y, g.start.yaw = scenario.start.yaw;
  g.goal = scenario.goals.back();
  g.time_limit = 5.0;
  const GlobalPlanResult global = makeGlobalPlanner(scenario, robot)->plan(g);
  EXPECT_TRUE(global.solved) << global.message;
  // The first 10 m of the plan (the navigator's horizon_distance), its end kept.
  Trajectory plan;
  double along = 0.0;
  for (const auto& s : global.trajectory.samples()) {
    if (!plan.empty()) along += std::hypot(s.x - plan.back().x, s.y - plan.back().y);
    if (along > 10.0) break;
    plan.append(s);
  }
  TebLocalPlanner planner(robot, tebConfigOf(scenario, false));
  TrajectorySample robotState = plan.sampleAt(plan.front().t + walkingFrom);
  walked = 0.0;
  for (int cycle = 0; cycle < 60; ++cycle) {
    LocalPlanRequest r;
    r.costmap = costmap;
    r.start = robotState;
    r.goal = g.goal;
    std::size_t nearest = 0;
    for (std::size_t i = 0; i < plan.size(); ++i)
      if (std::hypot(plan.samples()[i].x - robotState.x, plan.samples()[i].y - robotState.y) <
          std::hypot(plan.samples()[nearest].x - robotState.x, plan.samples()[nearest].y - robotState.y))
        nearest = i;
    for (std::size_t i = nearest; i < plan.size(); ++i) {
      TrajectorySample s = plan.samples()[i];
      s.t += robotState.t - plan.samples()[nearest].t;
      r.reference.append(s);
    }
    const LocalPlanResult out = planner.optimize(r);
    EXPECT_TRUE(out.ok) << out.message;
    if (!out.ok) break;
    const TrajectorySample next = out.band.sampleAt(robotState.t + 0.1);
    walked += std::hypot(next.x - robotState.x, next.y - robotState.y);
    robotState = next;
    // The tracker's small errors: a few centimetres beside the band, a little yaw rate.
    const double sign = cycle % 2 == 0 ? 1.0 : -1.0;
    robotState.x -= sign * 0.02 * std::sin(robotState.yaw), robotState.y += sign * 0.02 * std::cos(robotState.yaw);
    robotState.wz += sign * 0.05;
  }
  return planner.coldRestarts();
}

}  // namespace

// Warm bands are judged slow on the band handed on (retimed), not on the optimizer's own intervals,
// which grow on warm bands that fall back to their start (see TebLocalPlanner::optimize): each
// fresh band would brake the walking robot at its start. On the known map at most one of the 60
// warm bands is dropped (none on the plans of the omni search before it turned while walking, one on
// the current plan); past the box, most are kept (fewer than half of the 60 dropped, walking from
// 2 s and 4 s into the plan; judged on the optimizer's intervals 33 and 48 were dropped, measured).
TEST(TebLocalPlanner, WalkingRobotKeepsItsWarmBandOnTheDemosFirstHorizon) {
  double walked = 0.0;
  EXPECT_LE(coldRestartsOnTheDemosFirstHorizon(false, 2.0, walked), 1u);
  EXPECT_GT(walked, 2.0);  // it walks on (6 s from 0.71 m/s along a plan that narrows through a gap)
  for (const double from : {2.0, 4.0}) {
    EXPECT_LT(coldRestartsOnTheDemosFirstHorizon(true, from, walked), 30u) << "walking from " << from << " s";
    EXPECT_GT(walked, 1.0) << "walking from " << from << " s";
  }
}
