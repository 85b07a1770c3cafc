// TebLocalPlanner's guard against warm bands that would hold the robot still: hesitates() against
// hand-made bands; and on an open costmap, with the robot held at rest, every cycle's band (warm
// or fresh) starts moving it, ends on the reference and is not much slower than the plan.

#include "kinonav/navigation/TebLocalPlanner.h"

#include "kinonav/map/Costmap.h"

#include "StandInPlanners.h"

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
