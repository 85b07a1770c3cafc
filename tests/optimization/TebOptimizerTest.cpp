#include "TebTestSupport.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

namespace kinonav::test {
namespace {

std::vector<Eigen::Vector3d> straightPoses(double x0, double y0, double x1, double y1, double yaw, double step = 0.05) {
  const double L = std::hypot(x1 - x0, y1 - y0);
  const int n = std::max(1, static_cast<int>(std::ceil(L / step)));
  std::vector<Eigen::Vector3d> poses;
  for (int i = 0; i <= n; ++i) poses.emplace_back(x0 + (x1 - x0) * i / n, y0 + (y1 - y0) * i / n, yaw);
  return poses;
}

// Lateral and forward travel of a trajectory (integrals of |vx|, |vy| in the body frame).
struct Travel {
  double forward = 0.0, lateral = 0.0, maxYawChange = 0.0;
};
Travel travelOf(const Trajectory& dense) {
  Travel t;
  const double yaw0 = dense.front().yaw;
  for (std::size_t i = 0; i + 1 < dense.size(); ++i) {
    const BodyVelocity v = toBodyFrame(dense.samples()[i]);
    const double dt = dense.samples()[i + 1].t - dense.samples()[i].t;
    t.forward += std::fabs(v.vx) * dt;
    t.lateral += std::fabs(v.vy) * dt;
    t.maxYawChange = std::max(t.maxYawChange, std::fabs(angleDifference(dense.samples()[i].yaw, yaw0)));
  }
  return t;
}

Trajectory sideStepInput(const RobotModel& robot, double distance, bool tangentYaw) {
  Trajectory input = timeFeasibly(straightPoses(0, 0, 0, distance, 0), robot);
  // A front end plans positions only: its yaw is the start heading, then the direction of travel.
  if (tangentYaw)
    for (std::size_t i = 1; i < input.size(); ++i) input.samples()[i].yaw = M_PI / 2;
  return input;
}

TebTask sameHeadingAtGoal() {
  TebTask task;
  task.goal_yaw = 0.0;
  return task;
}

// Goal 1 m to the left with the same heading: the omni model strafes; strafing (~6.5 s at 0.2 m/s)
// beats turning 90 deg, walking and turning back (~9 s).
TEST(TebOptimizer, SideStepStrafesInOmni) {
  const RobotModel robot = jueyingMini();
  for (const bool tangent : {false, true}) {
    TebOptimizer teb(robot);
    teb.optimize(sideStepInput(robot, 1.0, tangent), sameHeadingAtGoal());
    const Travel t = travelOf(teb.resampled(0.02));
    SCOPED_TRACE(teb.report().summary());
    std::cout << "[ side-step omni" << (tangent ? ", tangent input yaw" : "") << " ] " << teb.report().duration
              << " s, lateral " << t.lateral << " m, forward " << t.forward << " m, max yaw change " << t.maxYawChange
              << " rad\n";
    EXPECT_EQ(teb.model(), TebModel::Omni);
    EXPECT_LT(t.maxYawChange, 0.1);
    EXPECT_GT(t.lateral, 0.95);
    EXPECT_LT(t.forward, 0.05);
    EXPECT_NEAR(teb.band().pose(teb.band().poseCount() - 1)[1], 1.0, 1e-9);
    EXPECT_LT(teb.report().duration, 7.5);
    EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
  }
}

// The same move with the diff-drive model (and with a robot that cannot strafe): it must turn.
TEST(TebOptimizer, SideStepTurnsInDiff) {
  TebConfig diffConfig;
  diffConfig.model = TebModel::Diff;
  for (const bool diffRobot : {false, true}) {
    const RobotModel robot = diffRobot ? jueyingMiniDiff() : jueyingMini();
    TebOptimizer teb(robot, diffConfig);
    teb.optimize(sideStepInput(jueyingMini(), 1.0, true), sameHeadingAtGoal());
    const Trajectory dense = teb.resampled(0.02);
    const Travel t = travelOf(dense);
    SCOPED_TRACE(teb.report().summary());
    std::cout << "[ side-step diff" << (diffRobot ? " robot" : " model") << " ] " << teb.report().duration << " s, lateral "
              << t.lateral << " m, forward " << t.forward << " m, max yaw change " << t.maxYawChange << " rad\n";
    EXPECT_EQ(teb.model(), TebModel::Diff);
    EXPECT_GT(t.maxYawChange, 1.2);
    EXPECT_GT(t.forward, 0.9);
    EXPECT_LT(t.lateral, 0.05);
    EXPECT_NEAR(angleDifference(dense.back().yaw, 0.0), 0.0, 1e-9);
    EXPECT_LE(worstExcess(peaksAtPoses(teb.profile().atPoses()), robot, nullptr, true), 0.02);
  }
}

// A long lateral move: walking forward is faster than strafing, so the omni model turns too.
TEST(TebOptimizer, LongLateralMoveFacesTheMotionInOmni) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  teb.optimize(sideStepInput(robot, 6.0, false), sameHeadingAtGoal());
  const Travel t = travelOf(teb.resampled(0.02));
  SCOPED_TRACE(teb.report().summary());
  EXPECT_GT(t.maxYawChange, 1.2);
  EXPECT_LT(teb.report().duration, 20.0);  // strafing alone takes more than 30 s
}

// A via point with heading and dwell: the band holds exactly that pose for at least the dwell time.
TEST(TebOptimizer, DwellHoldsThePose) {
  const RobotModel robot = jueyingMini();
  for (const bool withHeading : {true, false}) {
    TebOptimizer teb(robot);
    TebTask task;
    ViaPoint via;
    via.x = 2.0, via.y = 0.0, via.dwell = 2.0;
    if (withHeading) via.yaw = M_PI / 2;
    task.via_points = {via};
    const Trajectory out = teb.optimize(timeFeasibly(straightPoses(0, 0, 4, 0, 0), robot), task);
    SCOPED_TRACE(teb.report().summary());
    // The longest stretch of time spent exactly at the via position with one heading.
    double held = 0.0, heading = 0.0;
    const auto& s = out.samples();
    for (std::size_t i = 0; i + 1 < s.size(); ++i)
      if (std::hypot(s[i].x - 2.0, s[i].y) < 1e-9 && std::hypot(s[i + 1].x - 2.0, s[i + 1].y) < 1e-9 &&
          std::fabs(angleDifference(s[i + 1].yaw, s[i].yaw)) < 1e-9 && s[i + 1].t - s[i].t > held)
        held = s[i + 1].t - s[i].t, heading = s[i].yaw;
    EXPECT_GE(held, 2.0 - 1e-9);
    if (withHeading) {
      EXPECT_NEAR(angleDifference(heading, M_PI / 2), 0.0, 1e-9);
    }
    // Standing still throughout: zero velocity in the dense profile inside the dwell.
    const double t0 = std::find_if(s.begin(), s.end(), [](const TrajectorySample& q) { return std::hypot(q.x - 2.0, q.y) < 1e-9; })->t;
    for (double t = t0 + 0.01; t < t0 + held - 0.01; t += 0.05) {
      const TrajectorySample q = teb.profile().at(t);
      EXPECT_LT(std::hypot(q.vx, q.vy) + std::fabs(q.wz), 1e-9) << "t=" << t;
    }
    EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
  }
}

// A via point off the path, with a heading: the band passes through it exactly, facing that way.
TEST(TebOptimizer, ViaPointWithHeadingIsPassedExactly) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  TebTask task;
  ViaPoint via;
  via.x = 2.0, via.y = 0.4, via.yaw = 0.5;
  task.via_points = {via};
  teb.optimize(timeFeasibly(straightPoses(0, 0, 4, 0, 0), robot), task);
  bool passed = false;
  for (std::size_t i = 0; i < teb.band().poseCount(); ++i) {
    const auto& p = teb.band().pose(i);
    if (std::hypot(p[0] - 2.0, p[1] - 0.4) < 1e-12) {
      passed = true;
      EXPECT_NEAR(angleDifference(p[2], 0.5), 0.0, 1e-12);
      EXPECT_EQ(teb.band().viaIndex(i), 0);
    }
  }
  EXPECT_TRUE(passed);
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
}

// A 0.55 m gap in a wall for a 0.6 m x 0.4 m robot: sideways (0.6 m across) it cannot pass, so the
// band must turn to face the gap even though the input strafes through it.
TEST(TebOptimizer, RotatesToPassANarrowGap) {
  const RobotModel robot = jueyingMini();
  OccupancyGrid grid = freeGrid(8.0, 6.0);
  fillBox(grid, 3.9, 0.0, 4.1, 3.0 - 0.275);
  fillBox(grid, 3.9, 3.0 + 0.275, 4.1, 6.0);
  const Costmap costmap(grid, robot);
  TebConfig config;
  config.min_obstacle_dist = 0.05;
  TebOptimizer teb(robot, config);
  teb.setCostmap(costmap);
  const Trajectory input = timeFeasibly(straightPoses(2.0, 3.0, 6.0, 3.0, M_PI / 2), robot);
  ASSERT_GT(collidingSamples(input.resampled(0.02), robot, grid), 0) << "the sideways input must not fit";
  TebTask task;
  task.goal_yaw = M_PI / 2;
  const Trajectory out = teb.optimize(input, task);
  SCOPED_TRACE(teb.report().summary());
  const Trajectory dense = out.resampled(0.01);
  EXPECT_EQ(collidingSamples(dense, robot, grid), 0);
  EXPECT_TRUE(teb.report().clearance.collisionFree());
  for (const auto& q : dense.samples()) {
    if (std::fabs(q.x - 4.0) < 0.05) {
      EXPECT_LT(std::fabs(std::sin(q.yaw)), 0.5) << "t=" << q.t << " yaw=" << q.yaw;
    }
  }
  EXPECT_NEAR(angleDifference(dense.back().yaw, M_PI / 2), 0.0, 1e-9);
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
}

// The obstacle term is a soft penalty: when it loses (here: made weak on purpose, two rounds), the
// repair rounds raise its weight until the exact footprint check passes, and say so in the report.
// (Measured: starting weights 0.3, 1 and 3 need 3-4 repair rounds at weight_adapt_factor 30.)
TEST(TebOptimizer, CollisionRepairRoundsRaiseTheObstacleWeightUntilTheFootprintIsFree) {
  const RobotModel robot = jueyingMini();
  // A box whose edge is 0.1 m beside a straight path: the 0.4 m wide footprint overlaps it.
  OccupancyGrid grid = freeGrid(8.0, 6.0);
  fillBox(grid, 3.5, 3.1, 4.5, 4.0);
  const Costmap costmap(grid, robot);
  const Trajectory input = timeFeasibly(straightPoses(1.0, 3.0, 7.0, 3.0, 0.0), robot);
  TebTask task;
  task.goal_yaw = 0.0;
  auto run = [&](int repairRounds, TebReport& report) {
    TebConfig config;
    config.min_obstacle_dist = 0.05;
    config.no_outer_iterations = 2;
    config.weight_obstacle = 1.0;
    config.weight_adapt_factor = 30.0;
    config.no_collision_repair_rounds = repairRounds;
    config.time_budget = 0.0;
    TebOptimizer teb(robot, config);
    teb.setCostmap(costmap);
    const Trajectory out = teb.optimize(input, task);
    report = teb.report();
    return collidingSamples(out.resampled(0.01), robot, grid);
  };
  TebReport without, with;
  ASSERT_GT(run(0, without), 0) << "precondition: the weak obstacle term alone leaves an overlap\n" << without.summary();
  EXPECT_FALSE(without.clearance.collisionFree()) << "the report must say so";
  EXPECT_EQ(without.repair_rounds, 0);
  EXPECT_EQ(run(6, with), 0) << with.summary();
  EXPECT_TRUE(with.clearance.collisionFree());
  EXPECT_GE(with.repair_rounds, 1);
  EXPECT_LE(with.repair_rounds, 6);
  EXPECT_EQ(with.outer_iterations, 2 + with.repair_rounds);
  EXPECT_FALSE(with.fell_back_to_initial);  // the input collides: nothing to fall back to
  EXPECT_LE(with.worstRelativeExcess(), 1e-6);
}

// Warm start: after a first plan, re-planning from a state along it keeps and prunes the band.
TEST(TebOptimizer, WarmStartPrunesThePassedPart) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  const Trajectory plan = timeFeasibly(straightPoses(0, 0, 6, 0, 0), robot);
  const Trajectory first = teb.optimize(plan);
  const std::size_t poses = teb.band().poseCount();
  const TrajectorySample state = first.sampleAt(first.startTime() + 2.0);
  const Trajectory second = teb.replan(plan, state);
  SCOPED_TRACE(teb.report().summary());
  EXPECT_TRUE(teb.lastReplanWasWarm());
  EXPECT_LT(teb.band().poseCount(), poses);
  EXPECT_NEAR(second.front().x, state.x, 1e-9);
  EXPECT_NEAR(second.front().y, state.y, 1e-9);
  EXPECT_NEAR(second.front().t, state.t, 1e-9);
  EXPECT_NEAR(second.back().x, 6.0, 1e-9);
  EXPECT_NEAR(second.duration(), first.duration() - 2.0, 0.1 * first.duration());
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
  // A goal far from the previous one starts afresh.
  const Trajectory other = timeFeasibly(straightPoses(state.x, state.y, 0.0, 4.0, 0), robot);
  teb.replan(other, state);
  EXPECT_FALSE(teb.lastReplanWasWarm());
  EXPECT_NEAR(teb.band().pose(teb.band().poseCount() - 1)[1], 4.0, 1e-9);
}

// A fresh band (cold replan) for a robot walking along the plan with a small measured yaw rate and
// heading error (a tracker's corrections): the band must walk on, not brake. (The start boundary of
// eq. 23 let the yaw rate change by only acc_lim_theta * dT / 2 over the first short segment, and
// candidates that first turned on the spot looked fast to a timing that projects the start velocity
// on the first segment: measured in the loop, bands whose first second moved 0.1 m for a robot
// walking 0.7 m/s.)
TEST(TebOptimizer, AFreshBandKeepsAWalkingRobotWalking) {
  const RobotModel robot = jueyingMini();
  const Trajectory plan = timeFeasibly(straightPoses(0, 0, 12, 0, 0), robot);
  for (const double yawError : {0.0, 0.02, -0.04}) {
    for (const double yawRate : {-0.12, 0.0, 0.08}) {
      TebOptimizer teb(robot);
      // Cruising along the plan (3 m in, 0.72 m/s; the plan's own samples carry no velocity).
      TrajectorySample state = plan.sampleAt(plan.startTime() + 5.0);
      ASSERT_GT(state.x, 2.0);
      ASSERT_LT(state.x, 6.0);
      state.vx = 0.72;
      state.vy = 0.0;
      state.yaw += yawError;
      state.wz = yawRate;
      const Trajectory band = teb.replan(plan, state);
      SCOPED_TRACE(teb.report().summary());
      EXPECT_FALSE(teb.lastReplanWasWarm());
      const Trajectory dense = band.resampled(0.05);
      const TrajectorySample later = dense.sampleAt(state.t + 1.0);
      // Braking at acc_lim_x to rest would cover at most v^2 / (2 a) = 0.28 m in that second.
      EXPECT_GT(later.x - state.x, 0.6) << "yaw error " << yawError << ", yaw rate " << yawRate;
    }
  }
}

// Warm start from a robot cruising along the band, at many points between its poses: the kept band
// must go on at about the robot's speed. (The segment the robot stands on keeps only the remaining
// part of its interval; with its whole interval that segment's velocity fell with the robot's
// position on it, and the stretch to the acceleration limits turned that into a near stop.)
TEST(TebOptimizer, WarmStartFromACruisingRobotKeepsItsSpeed) {
  const RobotModel robot = jueyingMini();
  const Trajectory plan = timeFeasibly(straightPoses(0, 0, 12, 0, 0), robot);
  TebOptimizer reference(robot);
  const Trajectory first = reference.optimize(plan);
  int checked = 0;
  for (double t = 2.0; t <= 5.0 + 1e-9; t += 0.07) {
    const TrajectorySample state = first.sampleAt(first.startTime() + t);
    const double speed = std::hypot(state.vx, state.vy);
    if (speed < 0.9 * robot.max_vel_x) continue;  // cruising only
    TebOptimizer teb(robot);
    teb.optimize(plan);
    const Trajectory warm = teb.replan(plan, state);
    ASSERT_TRUE(teb.lastReplanWasWarm());
    const TrajectorySample ahead = warm.sampleAt(state.t + 0.5);
    const double moved = std::hypot(ahead.x - state.x, ahead.y - state.y);
    EXPECT_GE(moved / 0.5, 0.8 * speed) << "t = " << t << ", robot at x = " << state.x << "\n" << teb.report().summary();
    ++checked;
  }
  EXPECT_GE(checked, 20);
}

// A horizon ends moving: with free_goal_velocity nothing is imposed there, otherwise the input's last
// velocity is the goal velocity (here 0.5 m/s forward, within the limits either way).
TEST(TebOptimizer, FreeGoalVelocityForAHorizon) {
  const RobotModel robot = jueyingMini();
  Trajectory horizon;
  for (int i = 0; i <= 40; ++i) {
    TrajectorySample s;
    s.t = 0.1 * i, s.x = 0.05 * i, s.vx = 0.5;  // already moving at 0.5 m/s, at both ends
    horizon.append(s);
  }
  for (const bool free : {true, false}) {
    TebOptimizer teb(robot);
    TebTask task;
    task.free_goal_velocity = free;
    teb.optimize(horizon, task);
    SCOPED_TRACE(teb.report().summary());
    EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
    const BandProfile profile = teb.profile();
    const auto& knots = profile.knots();
    const double endSpeed = knots.back().v.vx;
    if (free) {
      EXPECT_DOUBLE_EQ(endSpeed, knots[knots.size() - 2].v.vx);  // moves on at its last speed
      EXPECT_GT(endSpeed, 0.5);                                   // and speeds up: nothing holds it back
    } else {
      EXPECT_NEAR(endSpeed, 0.5, 1e-9);
    }
  }
}

// The time budget is a hard stop: the result is still stretched within the limits.
TEST(TebOptimizer, TimeBudgetStopsTheRoundsButNotTheChecks) {
  const RobotModel robot = jueyingMini();
  TebConfig config;
  config.time_budget = 1e-9;
  TebOptimizer teb(robot, config);
  teb.optimize(timeFeasibly(straightPoses(0, 0, 6, 0, 0), robot));
  EXPECT_TRUE(teb.report().time_budget_hit);
  EXPECT_EQ(teb.report().outer_iterations, 0);
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
}

TEST(TebOptimizer, BadInputIsAnInputError) {
  const RobotModel robot = jueyingMini();
  TebOptimizer teb(robot);
  EXPECT_THROW(teb.optimize(Trajectory{}), InputError);
  Trajectory backwards = timeFeasibly(straightPoses(0, 0, 1, 0, 0), robot);
  backwards.samples()[3].t = backwards.samples()[2].t;
  try {
    teb.optimize(backwards);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 3"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'t'"), std::string::npos) << e.what();
  }
  Trajectory nan = timeFeasibly(straightPoses(0, 0, 1, 0, 0), robot);
  nan.samples()[2].x = std::nan("");
  EXPECT_THROW(teb.optimize(nan), InputError);
  TebTask task;
  ViaPoint via;
  via.dwell = -1.0;
  task.via_points = {via};
  EXPECT_THROW(teb.optimize(timeFeasibly(straightPoses(0, 0, 1, 0, 0), robot), task), InputError);
  // The omni model on a robot that cannot strafe.
  TebConfig omni;
  omni.model = TebModel::Omni;
  EXPECT_THROW(TebOptimizer(jueyingMiniDiff(), omni), InputError);
  TebConfig bad;
  bad.dt_ref = -1.0;
  EXPECT_THROW(TebOptimizer(robot, bad), InputError);
}

}  // namespace
}  // namespace kinonav::test

namespace kinonav::test {
namespace {

struct RandomCase {
  OccupancyGrid grid;
  Trajectory input;
  bool nearObstacles = false;
};

RandomCase makeRandomCase(std::mt19937& rng, const RobotModel& robot, bool nearObstacles, bool diff) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int attempt = 0;; ++attempt) {
    const double length = 1.5 + 6.5 * unit(rng);
    const int mode = diff ? 0 : static_cast<int>(unit(rng) * 3);
    const auto poses = randomSmoothPath(rng, 0.0, 0.0, length, mode);
    Eigen::Vector2d lo(1e9, 1e9), hi(-1e9, -1e9);
    for (const auto& p : poses) lo = lo.cwiseMin(p.head<2>()), hi = hi.cwiseMax(p.head<2>());
    RandomCase c;
    c.grid = freeGrid(hi.x() - lo.x() + 6.0, hi.y() - lo.y() + 6.0, 0.05, lo.x() - 3.0, lo.y() - 3.0);
    c.input = timeFeasibly(poses, robot);
    c.nearObstacles = nearObstacles;
    if (!nearObstacles) return c;
    // Boxes beside the path, kept only where the input's footprint grown by 3 cm still clears them.
    const RobotModel grown = grownRobot(robot, 0.03);
    const Trajectory dense = c.input.resampled(0.02);
    int placed = 0;
    for (int tries = 0; tries < 40 && placed < 6; ++tries) {
      const auto& p = poses[static_cast<std::size_t>(unit(rng) * (poses.size() - 1))];
      const std::size_t j = static_cast<std::size_t>(&p - &poses[0]);
      const Eigen::Vector2d dir = j + 1 < poses.size() ? (poses[j + 1] - p).head<2>().normalized() : (p - poses[j - 1]).head<2>().normalized();
      const Eigen::Vector2d side = (unit(rng) < 0.5 ? 1.0 : -1.0) * Eigen::Vector2d(-dir.y(), dir.x());
      const double size = 0.3 + 0.7 * unit(rng);
      const double gap = 0.03 + 0.35 * unit(rng);
      const Eigen::Vector2d centre = p.head<2>() + side * (robot.circumscribedRadius() * (0.6 + 0.4 * unit(rng)) + gap + 0.5 * size);
      OccupancyGrid trial = c.grid;
      fillBox(trial, centre.x() - 0.5 * size, centre.y() - 0.5 * size, centre.x() + 0.5 * size, centre.y() + 0.5 * size);
      if (collidingSamples(dense, grown, trial) == 0) c.grid = trial, ++placed;
    }
    if (placed >= 2 || attempt > 20) return c;
  }
}

// The property test: seeded random feasible inputs, in free space and near obstacles.
// 60 omni and 20 diff-drive random feasible inputs, free and near obstacles, optimised with `base`.
void checkRandomFeasibleInputs(const TebConfig& base) {
  const RobotModel omni = jueyingMini();
  const RobotModel diffRobot = jueyingMiniDiff();
  std::mt19937 rng(20240611);
  double worstPoses = 0.0, worstFields = 0.0, worstRatio = 0.0, worstRatioNear = 0.0, minClearance = 1e9;
  std::string worstName, worstFieldName;
  int cases = 0, fallbacks = 0;
  double totalOut = 0.0, totalMs = 0.0;
  for (int k = 0; k < 80; ++k) {
    const bool diff = k >= 60;
    const bool near = k % 2 == 1;
    const RobotModel& robot = diff ? diffRobot : omni;
    RandomCase c = makeRandomCase(rng, robot, near, diff);
    const Costmap costmap(c.grid, robot);
    TebConfig cfg = base;
    cfg.time_budget = 0;  // no deadline in a test (the same work on a loaded machine)
    TebOptimizer teb(robot, cfg);
    teb.setCostmap(costmap);
    const Trajectory out = teb.optimize(c.input);
    const TebReport& rep = teb.report();
    SCOPED_TRACE("case " + std::to_string(k) + (near ? " near obstacles" : " free") + (diff ? " diff" : " omni") +
                 "\n" + rep.summary());
    ++cases;
    // 1. Limits, measured independently at the band poses and on the dense output's fields.
    std::string name, fieldName;
    const double excessPoses = worstExcess(peaksAtPoses(out), robot, &name, diff);
    const double excessFields = worstExcess(peaksOfFields(teb.resampled(0.05)), robot, &fieldName, diff);
    EXPECT_LE(excessPoses, 0.02) << name;
    EXPECT_LE(excessFields, 0.02) << fieldName;
    if (excessPoses > worstPoses) worstPoses = excessPoses, worstName = name;
    if (excessFields > worstFields) worstFields = excessFields, worstFieldName = fieldName;
    // 2. Footprint: exact polygon vs occupied cells every 2 cm of time.
    EXPECT_EQ(collidingSamples(densePoses(out, 0.02), robot, c.grid), 0);
    EXPECT_TRUE(rep.clearance.collisionFree());
    minClearance = std::min(minClearance, rep.clearance.min_clearance);
    // 3. Duration. Precisely: gamma_t * T_out <= R(B_0), the objective of the initial band (the input
    //    at the band's resolution, stretched to the limits): every term is >= 0 and the result never
    //    costs more than that band. In free space, where no term but time and energy acts on a
    //    feasible input, no longer than the input either (2 %); near obstacles the clearance term may
    //    buy a wider berth with time, within the first bound.
    EXPECT_LE(teb.config().weight_optimaltime * out.duration(), rep.initial_cost + 1e-9);
    if (!near) {
      EXPECT_LE(out.duration(), c.input.duration() * 1.02);
      worstRatio = std::max(worstRatio, out.duration() / c.input.duration());
    } else {
      worstRatioNear = std::max(worstRatioNear, out.duration() / c.input.duration());
    }
    totalOut += out.duration();
    totalMs += rep.solve_time * 1e3;
    fallbacks += rep.fell_back_to_initial ? 1 : 0;
    if (std::getenv("KINONAV_TEB_VERBOSE"))  // one line per case
      std::cout << "case " << k << (diff ? " diff" : " omni") << (near ? " near" : " free") << " excess " << excessPoses << " ("
                << name << ") ratio " << out.duration() / c.input.duration() << " in " << c.input.duration() << " headings "
                << (rep.leg_headings.empty() ? "" : rep.leg_headings[0]) << " stretched " << rep.stretched_intervals
                << (rep.fell_back_to_initial ? " FELLBACK" : "") << " it " << rep.solver_iterations << " ms " << rep.solve_time * 1e3 << "\n";
  }
  std::cout << "[ random TEB ] " << cases << " cases: worst limit excess at poses " << 100 * worstPoses << "% ("
            << worstName << "), on dense fields " << 100 * worstFields << "% (" << worstFieldName
            << "); worst duration out/in " << worstRatio << " in free space, " << worstRatioNear
            << " near obstacles; min clearance " << minClearance << " m; " << fallbacks
            << " kept the initial band; total duration " << totalOut << " s, total solve " << totalMs << " ms\n";
}

// With the default's nearly undamped rounds (initial_trust_region 1e8) this fails unless the last
// round is damped (final_trust_region 1e8: the diff model slips 2-3 % of max_vel_x sideways).
TEST(TebOptimizer, RandomFeasibleInputsRespectLimitsClearObstaclesAndDoNotSlowDown) {
  checkRandomFeasibleInputs(TebConfig{});
}

}  // namespace
}  // namespace kinonav::test
