// The evasion planner on its own. Every manoeuvre it returns is verified independently of its
// code: the pose's footprint against the grid's cells (brute force over cell squares) and against
// each obstacle's disc sampled finely along its predicted path over the whole horizon (Shape's
// own distance), the manoeuvre sample by sample in space-time, the robot's body-frame limits and
// the kinematics (positions against integrated velocities). Property tests over seeded random
// maps and obstacle configurations; hand-made cases where an evasion must exist and where none can.

#include "kinonav/navigation/EvasionPlanner.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/navigation/Shape.h"

#include "StandInPlanners.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {

const RobotModel kRobot = test::testRobot();  // Jueying Mini limits, 0.6 x 0.4 m

/// Brute force: the footprint's distance to the grid's occupied cells (squares) and the border.
double gridClearance(const OccupancyGrid& g, const std::vector<Eigen::Vector2d>& footprint, double cap) {
  Eigen::Vector2d lo = footprint.front(), hi = footprint.front();
  for (const auto& v : footprint) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  const double x0 = g.originX(), y0 = g.originY();
  if (lo.x() < x0 || lo.y() < y0 || hi.x() > x0 + g.widthMeters() || hi.y() > y0 + g.heightMeters()) return 0.0;
  double d = std::min({cap, lo.x() - x0, lo.y() - y0, x0 + g.widthMeters() - hi.x(), y0 + g.heightMeters() - hi.y()});
  const double r = g.resolution();
  const int cx0 = static_cast<int>(std::floor((lo.x() - cap - x0) / r)), cx1 = static_cast<int>(std::floor((hi.x() + cap - x0) / r));
  const int cy0 = static_cast<int>(std::floor((lo.y() - cap - y0) / r)), cy1 = static_cast<int>(std::floor((hi.y() + cap - y0) / r));
  for (int cy = std::max(0, cy0); cy <= std::min(g.height() - 1, cy1); ++cy)
    for (int cx = std::max(0, cx0); cx <= std::min(g.width() - 1, cx1); ++cx) {
      if (g.at(cx, cy) == CellState::Free) continue;
      const Eigen::Vector2d cLo(x0 + cx * r, y0 + cy * r);
      d = std::min(d, geometry::polygonBoxDistance(footprint, cLo, cLo + Eigen::Vector2d::Constant(r)));
    }
  return d;
}

/// Brute force: least distance (0 = touching or overlapping) of the footprint to the obstacle's
/// disc sampled every 1 mm of its path over [t0, t1].
double sampledSweep(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& o, double t0, double t1) {
  const double length = o.velocity.norm() * (t1 - t0);
  const int n = std::max(1, static_cast<int>(std::ceil(length / 1e-3)));
  double d = 1e9;
  for (int k = 0; k <= n; ++k)
    d = std::min(d, Shape::disc(o.positionAt(t0 + (t1 - t0) * k / n), o.radius).distanceTo(footprint));
  return d;
}

/// Distance of the footprint to the disc (negative overlap depth is not needed: <= 0 = touching).
double discGap(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& o, double t) {
  const Shape disc = Shape::disc(o.positionAt(t), o.radius);
  return disc.intersects(footprint) ? 0.0 : disc.distanceTo(footprint);
}

/// Everything the planner promises about a found manoeuvre, checked independently.
void verifyManoeuvre(const EvasionPlanner& planner, const OccupancyGrid& grid, const EvasionRequest& request,
                     const EvasionResult& r, const std::string& label) {
  const EvasionParams& p = planner.params();
  const RobotModel& robot = planner.robot();
  ASSERT_TRUE(r.found) << label;
  ASSERT_GE(r.trajectory.size(), 1u) << label;
  const auto& samples = r.trajectory.samples();
  const TrajectorySample& s0 = samples.front();
  EXPECT_DOUBLE_EQ(s0.t, request.start.t) << label;
  EXPECT_DOUBLE_EQ(s0.x, request.start.x) << label;
  EXPECT_DOUBLE_EQ(s0.y, request.start.y) << label;
  const TrajectorySample& end = samples.back();
  EXPECT_NEAR(end.x, r.x, 1e-9) << label;
  EXPECT_NEAR(end.y, r.y, 1e-9) << label;
  EXPECT_NEAR(angleDifference(end.yaw, r.yaw), 0.0, 1e-9) << label;
  EXPECT_NEAR(std::hypot(end.vx, end.vy), 0.0, 1e-9) << label;
  EXPECT_NEAR(end.wz, 0.0, 1e-9) << label;
  EXPECT_LE(r.arrival, request.start.t + p.horizon + 1e-9) << label;
  EXPECT_NEAR(end.t, r.arrival, 1e-9) << label;

  // The pose: clear of the grid by static_margin and of every swept disc by margin.
  const auto footprint = robot.footprintAt(r.x, r.y, r.yaw);
  EXPECT_GE(gridClearance(grid, footprint, 1.0), p.static_margin - 1e-6) << label;
  for (const auto& o : request.obstacles) {
    // Sampling every 1 mm can miss at most 0.5 mm of the capsule.
    EXPECT_GE(sampledSweep(footprint, o, request.start.t, request.start.t + p.pose_horizon), p.margin - 5e-4)
        << label << ", obstacle " << o.id;
  }

  // The manoeuvre, sample by sample: within the limits, consistent, collision-free in space-time.
  double startGap = 1e9;
  for (const auto& o : request.obstacles) startGap = std::min(startGap, discGap(robot.footprintAt(s0.x, s0.y, s0.yaw), o, s0.t));
  const double threshold = std::min(p.path_margin, startGap);
  const double tol = 1e-6;
  const double brakingEnd = planner.brakingTrajectory(request.start).endTime();
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const TrajectorySample& s = samples[i];
    if (i > 0) {
      const TrajectorySample& a = samples[i - 1];
      ASSERT_GT(s.t, a.t) << label;
      const double h = s.t - a.t;
      EXPECT_LE(h, p.time_step + 1e-9) << label;
      // Positions are the trapezoidal integral of the velocities (exact for piecewise-linear speed).
      EXPECT_NEAR(s.x - a.x, 0.5 * (s.vx + a.vx) * h, 2e-3) << label << " i = " << i;
      EXPECT_NEAR(s.y - a.y, 0.5 * (s.vy + a.vy) * h, 2e-3) << label << " i = " << i;
      EXPECT_NEAR(angleDifference(s.yaw, a.yaw), 0.5 * (s.wz + a.wz) * h, 2e-3) << label << " i = " << i;
      const double fpGap = gridClearance(grid, robot.footprintAt(s.x, s.y, s.yaw), 0.05);
      EXPECT_GT(fpGap, 0.0) << label << " static collision at t = " << s.t;
      for (const auto& o : request.obstacles) {
        EXPECT_GE(discGap(robot.footprintAt(s.x, s.y, s.yaw), o, s.t), threshold - 1e-6)
            << label << " obstacle " << o.id << " at t = " << s.t;
        // Between samples the robot and the disc move less than path_margin: never touching.
        const TrajectorySample mid = r.trajectory.sampleAt(0.5 * (a.t + s.t));
        if (threshold >= p.path_margin) {
          EXPECT_GT(discGap(robot.footprintAt(mid.x, mid.y, mid.yaw), o, mid.t), 0.0) << label << " t = " << mid.t;
        }
      }
    }
    const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
    const double bvx = c * s.vx + sn * s.vy, bvy = -sn * s.vx + c * s.vy;
    const double bax = c * s.ax + sn * s.ay, bay = -sn * s.ax + c * s.ay;
    const bool braking = s.t <= brakingEnd + 1e-9;
    if (!braking) {  // the braking part starts from whatever the robot does (checked on its own)
      EXPECT_LE(bvx, robot.max_vel_x + tol) << label;
      EXPECT_GE(bvx, -robot.max_vel_x_backwards - tol) << label;
      EXPECT_LE(std::fabs(bvy), robot.max_vel_y + tol) << label;
      EXPECT_LE(std::hypot(bvx, bvy), robot.max_vel_trans + tol) << label;
      EXPECT_LE(std::fabs(bax), robot.acc_lim_x + tol) << label;
      EXPECT_LE(std::fabs(bay), robot.acc_lim_y + tol) << label;
    }
    EXPECT_LE(std::fabs(s.wz), std::max(robot.max_vel_theta, std::fabs(request.start.wz)) + tol) << label;
  }
  EXPECT_TRUE(planner.clearOf(r.trajectory, request.start.t, request.obstacles, threshold, true)) << label;
}

OccupancyGrid openGrid() { return OccupancyGrid(200, 200, 0.05); }  // 10 m x 10 m, free

Costmap costmapOf(const OccupancyGrid& g) { return Costmap(g, kRobot); }

TrajectorySample atRest(double x, double y, double yaw, double t = 0.0) {
  TrajectorySample s;
  s.t = t;
  s.x = x;
  s.y = y;
  s.yaw = yaw;
  return s;
}

PredictedObstacle walker(Eigen::Vector2d at, Eigen::Vector2d velocity, double radius = 0.3, int id = 0, double stamp = 0.0) {
  PredictedObstacle o;
  o.id = id;
  o.position = at;
  o.velocity = velocity;
  o.radius = radius;
  o.stamp = stamp;
  return o;
}

}  // namespace

TEST(EvasionPlanner, RejectsBadParametersNamingTheField) {
  EvasionParams p;
  p.horizon = 0.0;
  try {
    EvasionPlanner planner(kRobot, p);
    FAIL() << "accepted horizon = 0";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("horizon"), std::string::npos) << e.what();
  }
  p = EvasionParams{};
  p.margin = -0.1;
  EXPECT_THROW(EvasionPlanner(kRobot, p), InputError);
  p = EvasionParams{};
  p.time_step = std::nan("");
  EXPECT_THROW(EvasionPlanner(kRobot, p), InputError);
  RobotModel still = kRobot;
  still.acc_lim_theta = 0.0;
  EXPECT_THROW(EvasionPlanner(still, EvasionParams{}), InputError);
  // Bad input to plan(): non-finite obstacle.
  const EvasionPlanner planner(kRobot);
  const OccupancyGrid g = openGrid();
  EvasionRequest request;
  request.start = atRest(5, 5, 0);
  request.obstacles = {walker({std::nan(""), 1.0}, {0, 0})};
  EXPECT_THROW(planner.plan(costmapOf(g), request), InputError);
}

TEST(EvasionPlanner, SweptDistanceMatchesSampledCapsule) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), vel(-1.0, 1.0), rad(0.0, 0.6), ang(-M_PI, M_PI);
  for (int trial = 0; trial < 300; ++trial) {
    const auto footprint = kRobot.footprintAt(pos(rng) / 3, pos(rng) / 3, ang(rng));
    const PredictedObstacle o = walker({pos(rng), pos(rng)}, {vel(rng), vel(rng)}, rad(rng), trial, 0.5);
    const double t0 = 0.5 + std::fabs(vel(rng)), t1 = t0 + 3.0 * std::fabs(vel(rng));
    const double exact = EvasionPlanner::sweptDistance(footprint, o, t0, t1);
    const double sampled = sampledSweep(footprint, o, t0, t1);
    if (sampled > 1e-3) {
      EXPECT_NEAR(exact, sampled, 1e-3) << "trial " << trial;  // 1 mm sampling
    } else {
      EXPECT_LE(exact, 1e-3) << "trial " << trial;  // overlapping: negative (or touching)
    }
  }
}

TEST(EvasionPlanner, BrakingComesToRestWithinTheLimits) {
  const EvasionPlanner planner(kRobot);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> speed(0.0, 0.75), ang(-M_PI, M_PI), wz(-0.7, 0.7);
  for (int trial = 0; trial < 100; ++trial) {
    TrajectorySample s = atRest(1.0, 2.0, ang(rng), 10.0);
    const double heading = s.yaw + 0.3 * ang(rng) / M_PI;  // mostly forward
    const double v = speed(rng);
    s.vx = v * std::cos(heading);
    s.vy = v * std::sin(heading);
    s.wz = wz(rng);
    const Trajectory b = planner.brakingTrajectory(s);
    ASSERT_GE(b.size(), 1u);
    EXPECT_DOUBLE_EQ(b.front().t, s.t);
    EXPECT_NEAR(std::hypot(b.back().vx, b.back().vy), 0.0, 1e-9) << trial;
    EXPECT_NEAR(b.back().wz, 0.0, 1e-9) << trial;
    // Constant deceleration a along the velocity, within the body-frame limits at the start's
    // heading, so at least the smaller (lateral) one and at most their hypot: stopping distance
    // v^2 / (2 a). The yaw rate likewise within acc_lim_theta.
    const double stop = std::hypot(b.back().x - s.x, b.back().y - s.y);
    EXPECT_LE(stop, v * v / (2.0 * kRobot.acc_lim_y) + 1e-12) << trial;
    EXPECT_GE(stop, v * v / (2.0 * std::hypot(kRobot.acc_lim_x, kRobot.acc_lim_y)) - 1e-12) << trial;
    for (const auto& si : b.samples()) {
      const double c = std::cos(s.yaw), sn = std::sin(s.yaw);
      EXPECT_LE(std::fabs(c * si.ax + sn * si.ay), kRobot.acc_lim_x + 1e-9) << trial;
      EXPECT_LE(std::fabs(-sn * si.ax + c * si.ay), kRobot.acc_lim_y + 1e-9) << trial;
    }
    EXPECT_NEAR(angleDifference(b.back().yaw, s.yaw), s.wz * std::fabs(s.wz) / (2.0 * kRobot.acc_lim_theta), 1e-9) << trial;
    for (std::size_t i = 1; i < b.size(); ++i) {
      const auto& a = b.samples()[i - 1];
      const auto& c = b.samples()[i];
      EXPECT_LE(c.t - a.t, planner.params().time_step + 1e-12);
      EXPECT_LE(std::hypot(c.vx, c.vy), std::hypot(a.vx, a.vy) + 1e-12);  // only slowing down
      EXPECT_LE(std::fabs(c.wz), std::fabs(a.wz) + 1e-12);
      EXPECT_LE(std::fabs(c.wz - a.wz), kRobot.acc_lim_theta * (c.t - a.t) + 1e-9);
      // Trapezoidal integration is exact for linear velocity, off by a*h^2/8 in the step it stops.
      EXPECT_NEAR(c.x - a.x, 0.5 * (a.vx + c.vx) * (c.t - a.t), 1e-3);
      EXPECT_NEAR(angleDifference(c.yaw, a.yaw), 0.5 * (a.wz + c.wz) * (c.t - a.t), 1e-3);
    }
  }
}

TEST(EvasionPlanner, NoObstacleNoThreatAndStayingPutIsBest) {
  const EvasionPlanner planner(kRobot);
  const OccupancyGrid g = openGrid();
  EvasionRequest request;
  request.start = atRest(5, 5, 0.3);
  EXPECT_FALSE(planner.threatened(request.start, {}));
  const EvasionResult r = planner.plan(costmapOf(g), request);
  verifyManoeuvre(planner, g, request, r, "no obstacle");
  EXPECT_EQ(r.manoeuvre, Manoeuvre::Brake);
  EXPECT_NEAR(r.x, 5.0, 1e-12);
  // A walker going away from the robot does not threaten it either.
  request.obstacles = {walker({5.0, 6.5}, {0.0, 0.4})};
  EXPECT_FALSE(planner.threatened(request.start, request.obstacles));
}

TEST(EvasionPlanner, StepsOutOfAWalkersLane) {
  // A walker 3 m away walks straight at the resting robot at 0.4 m/s: it must leave the lane.
  const EvasionPlanner planner(kRobot);
  const OccupancyGrid g = openGrid();
  EvasionRequest request;
  request.start = atRest(5, 5, 0.0, 20.0);
  request.obstacles = {walker({5.0, 8.0}, {0.0, -0.4}, 0.3, 4, 20.0)};
  request.preferred = Eigen::Vector2d(9.0, 5.0);
  ASSERT_TRUE(planner.threatened(request.start, request.obstacles));
  const EvasionResult r = planner.plan(costmapOf(g), request);
  verifyManoeuvre(planner, g, request, r, "walker");
  EXPECT_GT(std::fabs(r.x - 5.0), 0.3 + 0.3 + planner.params().margin - 1e-9);  // out of the lane (disc + half length)
  EXPECT_GT(r.x, 5.0) << "towards the preferred side, forward: " << r.message;
  EXPECT_FALSE(planner.threatened(r.trajectory.back(), request.obstacles)) << r.message;
}

TEST(EvasionPlanner, StartsFromTheCurrentVelocity) {
  // Walking at 0.6 m/s towards a walker's lane: the manoeuvre goes on from that velocity.
  const EvasionPlanner planner(kRobot);
  const OccupancyGrid g = openGrid();
  EvasionRequest request;
  request.start = atRest(3.8, 5, 0.0, 5.0);
  request.start.vx = 0.6;
  request.obstacles = {walker({4.5, 7.0}, {0.0, -0.4}, 0.3, 1, 5.0)};
  ASSERT_TRUE(planner.threatened(request.start, request.obstacles));
  const EvasionResult r = planner.plan(costmapOf(g), request);
  verifyManoeuvre(planner, g, request, r, "moving");
  const TrajectorySample& s1 = r.trajectory.samples().at(1);
  EXPECT_LE(std::fabs(s1.vx - 0.6), kRobot.acc_lim_x * 0.05 + 1e-9) << r.message;
  EXPECT_LE(std::fabs(s1.vy), kRobot.acc_lim_y * 0.05 + 1e-9) << r.message;
}

TEST(EvasionPlanner, ReportsThatNoEvasionExistsInAPocket) {
  // The robot in a dead-end pocket barely larger than itself, a walker predicted to come in.
  OccupancyGrid g = openGrid();
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) {
      const double x = (cx + 0.5) * 0.05, y = (cy + 0.5) * 0.05;
      const bool inPocket = x > 4.5 && x < 5.5 && y > 4.6 && y < 9.9;  // 1 m wide, open only at y = 9.9 (none)
      if (!inPocket) g.set(cx, cy, CellState::Occupied);
    }
  const EvasionPlanner planner(kRobot);
  EvasionRequest request;
  request.start = atRest(5.0, 5.2, M_PI / 2);
  request.obstacles = {walker({5.0, 7.5}, {0.0, -0.4})};
  ASSERT_TRUE(planner.threatened(request.start, request.obstacles));
  const EvasionResult r = planner.plan(costmapOf(g), request);
  EXPECT_FALSE(r.found) << r.message;
  EXPECT_NE(r.message.find("no evasion"), std::string::npos) << r.message;
  EXPECT_EQ(r.candidates, r.rejected_static + r.rejected_sweep + r.rejected_path + r.rejected_slow);
  EXPECT_GT(r.rejected_static, 0u);
  EXPECT_GT(r.rejected_sweep, 0u);
  // The same pocket without the walker: staying is fine.
  request.obstacles.clear();
  EXPECT_TRUE(planner.plan(costmapOf(g), request).found);
}

TEST(EvasionPlanner, RandomConfigurationsGiveSafeManoeuvresOrReportNone) {
  std::mt19937 rng(20261212);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const EvasionPlanner planner(kRobot);
  int found = 0, none = 0, threatened = 0, evaded = 0;
  for (int trial = 0; trial < 200; ++trial) {
    // A 10 m x 10 m map with 6-12 random boxes.
    OccupancyGrid g = openGrid();
    const int boxes = 6 + static_cast<int>(unit(rng) * 7);
    for (int k = 0; k < boxes; ++k) {
      const int x0 = static_cast<int>(unit(rng) * 190), y0 = static_cast<int>(unit(rng) * 190);
      const int w = 4 + static_cast<int>(unit(rng) * 26), h = 4 + static_cast<int>(unit(rng) * 26);
      test::occupyCells(g, x0, y0, std::min(200, x0 + w), std::min(200, y0 + h));
    }
    // A free start pose, possibly walking.
    EvasionRequest request;
    for (int attempt = 0;; ++attempt) {
      ASSERT_LT(attempt, 1000);
      request.start = atRest(1.0 + 8.0 * unit(rng), 1.0 + 8.0 * unit(rng), M_PI * (2.0 * unit(rng) - 1.0), 3.0 * trial);
      if (gridClearance(g, kRobot.footprintAt(request.start.x, request.start.y, request.start.yaw), 0.5) >= 0.3) break;
    }
    if (unit(rng) < 0.5) {
      const double v = 0.6 * unit(rng);
      request.start.vx = v * std::cos(request.start.yaw);
      request.start.vy = v * std::sin(request.start.yaw);
      request.start.wz = 0.4 * (2.0 * unit(rng) - 1.0);
    }
    // 1-3 obstacles 1-3.5 m away heading roughly at the robot, 0.1-0.8 m/s, radius 0.2-0.6 m.
    const int n = 1 + static_cast<int>(unit(rng) * 3);
    for (int k = 0; k < n; ++k) {
      const double bearing = 2.0 * M_PI * unit(rng), range = 1.0 + 2.5 * unit(rng);
      const Eigen::Vector2d at = Eigen::Vector2d(request.start.x, request.start.y) +
                                 range * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      const double heading = bearing + M_PI + 0.5 * (2.0 * unit(rng) - 1.0);
      const double speed = 0.1 + 0.7 * unit(rng);
      request.obstacles.push_back(walker(at, speed * Eigen::Vector2d(std::cos(heading), std::sin(heading)),
                                         0.2 + 0.4 * unit(rng), k, request.start.t - 0.1 * unit(rng)));
    }
    if (unit(rng) < 0.5) request.preferred = Eigen::Vector2d(10.0 * unit(rng), 10.0 * unit(rng));
    const std::string label = "trial " + std::to_string(trial);
    const bool threat = planner.threatened(request.start, request.obstacles);
    threatened += threat;
    const EvasionResult r = planner.plan(costmapOf(g), request);
    if (r.found) {
      ++found;
      evaded += threat && r.manoeuvre != Manoeuvre::Brake;
      verifyManoeuvre(planner, g, request, r, label);
    } else {
      ++none;
      EXPECT_FALSE(r.message.empty()) << label;
      if (r.message.find("no evasion") != std::string::npos) {
        EXPECT_EQ(r.candidates, r.rejected_static + r.rejected_sweep + r.rejected_path + r.rejected_slow) << label;
        // Staying where braking ends was a candidate: it must really be unsafe.
        const TrajectorySample rest = planner.brakingTrajectory(request.start).back();
        const auto fp = kRobot.footprintAt(rest.x, rest.y, rest.yaw);
        double sweep = 1e9;
        for (const auto& o : request.obstacles)
          sweep = std::min(sweep, sampledSweep(fp, o, request.start.t, request.start.t + planner.params().pose_horizon));
        EXPECT_TRUE(sweep < planner.params().margin + 1e-3 || gridClearance(g, fp, 1.0) < planner.params().static_margin + 1e-3)
            << label << ": " << r.message;
      }
    }
  }
  RecordProperty("found", found);
  RecordProperty("none", none);
  RecordProperty("threatened", threatened);
  RecordProperty("evaded", evaded);
  // Most random threats have a way out; the checks above would be vacuous otherwise.
  EXPECT_GE(threatened, 120);
  EXPECT_GE(evaded, 100) << "found " << found << ", none " << none;
}

TEST(EvasionPlanner, ClearOfSeesAManoeuvreThroughAPredictedDisc) {
  const EvasionPlanner planner(kRobot);
  Trajectory line;  // 1 m along +x in 2 s
  for (int k = 0; k <= 40; ++k) {
    TrajectorySample s = atRest(5.0 + k * 0.025, 5.0, 0.0, 10.0 + 0.05 * k);
    s.vx = 0.5;
    line.append(s);
  }
  // A walker crossing x = 5.5 at t = 11 s (when the robot is there) vs one a second later.
  const PredictedObstacle hit = walker({5.5, 5.4}, {0.0, -0.4}, 0.3, 0, 10.0);
  const PredictedObstacle miss = walker({5.5, 6.4}, {0.0, -0.4}, 0.3, 0, 10.0);
  EXPECT_FALSE(planner.clearOf(line, 10.0, {hit}, 0.05, false));
  EXPECT_TRUE(planner.clearOf(line, 10.0, {miss}, 0.05, false));
  // A walker along x = 6 that arrives after the line has ended there: only the end held for the
  // rest of the horizon (to t = 16 s) is in its way.
  const PredictedObstacle later = walker({6.0, 7.5}, {0.0, -0.4}, 0.3, 0, 10.0);
  EXPECT_TRUE(planner.clearOf(line, 10.0, {later}, 0.05, false));
  EXPECT_FALSE(planner.clearOf(line, 10.0, {later}, 0.05, true));
}

TEST(EvasionPlanner, APointRobotIsItsCentre) {
  RobotModel point = kRobot;
  point.footprint.clear();
  point.footprint_radius = 0.0;
  const EvasionPlanner planner(point);
  const OccupancyGrid g = openGrid();
  EvasionRequest request;
  request.start = atRest(5, 5, 0.0);
  const PredictedObstacle o = walker({5.0, 7.0}, {0.0, -0.4}, 0.3);
  request.obstacles = {o};
  EXPECT_TRUE(planner.threatened(request.start, request.obstacles));
  EXPECT_NEAR(EvasionPlanner::sweptDistance({{5.5, 5.0}}, o, 0.0, 6.0), 0.5 - 0.3, 1e-12);
  const EvasionResult r = planner.plan(costmapOf(g), request);
  ASSERT_TRUE(r.found) << r.message;
  const Eigen::Vector2d p(r.x, r.y);
  EXPECT_GE(geometry::pointSegmentDistance(p, o.positionAt(0.0), o.positionAt(6.0)) - o.radius,
            planner.params().margin - 1e-9);
  for (const auto& s : r.trajectory.samples())
    EXPECT_GE((Eigen::Vector2d(s.x, s.y) - o.positionAt(s.t)).norm() - o.radius, planner.params().path_margin - 1e-9);
}

namespace {
/// Brute force: the footprint's distance to the obstacle's disc placed every 1 mm along its trail
/// where that point is within reachableOnTrail(t) of its position (radius plus the tolerance).
double sampledTrail(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& o, double t) {
  double d = 1e9;
  const double reach = o.reachableOnTrail(t);
  for (std::size_t k = 0; k + 1 < o.trail.size(); ++k) {
    const Eigen::Vector2d a = o.trail[k], b = o.trail[k + 1];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 1e-3)));
    for (int i = 0; i <= n; ++i) {
      const Eigen::Vector2d q = a + (b - a) * (static_cast<double>(i) / n);
      if ((q - o.position).norm() > reach) continue;
      d = std::min(d, Shape::disc(q, o.radius + o.trail_tolerance).distanceTo(footprint));
    }
  }
  return d;
}

/// Where a walker that goes back along its trail at trail_speed from its position is at \p t.
Eigen::Vector2d retraced(const PredictedObstacle& o, double t) {
  double left = o.trail_speed * (t - o.stamp);
  for (std::size_t k = o.trail.size() - 1; k > 0; --k) {
    const Eigen::Vector2d a = o.trail[k], b = o.trail[k - 1];
    const double length = (b - a).norm();
    if (left <= length) return a + (b - a) * (left / length);
    left -= length;
  }
  return o.trail.front();
}
}  // namespace

TEST(EvasionPlanner, TrailDistanceMatchesSampledTrail) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-3.0, 3.0), rad(0.0, 0.5), ang(-M_PI, M_PI), t(0.0, 8.0);
  for (int trial = 0; trial < 300; ++trial) {
    const auto footprint = kRobot.footprintAt(pos(rng) / 3, pos(rng) / 3, ang(rng));
    PredictedObstacle o = walker({0.0, 0.0}, {0.0, 0.0}, rad(rng), trial, 0.5);
    const int points = 2 + trial % 5;
    for (int k = 0; k < points; ++k) o.trail.emplace_back(pos(rng), pos(rng));
    o.position = o.trail.back();
    o.trail_tolerance = 0.05 * (trial % 3);
    o.trail_speed = 0.1 + 0.1 * (trial % 6);
    const double at = 0.5 + t(rng);
    const double exact = EvasionPlanner::trailDistance(footprint, o, at);
    const double sampled = sampledTrail(footprint, o, at);
    if (sampled > 1e-3 && sampled < 1e8) {
      EXPECT_NEAR(exact, sampled, 1e-3) << "trial " << trial;
    } else if (sampled <= 1e-3) {
      EXPECT_LE(exact, 1e-3) << "trial " << trial;
    }
  }
  PredictedObstacle none = walker({0.0, 0.0}, {0.0, 0.0});
  EXPECT_TRUE(std::isinf(EvasionPlanner::trailDistance(kRobot.footprintAt(1, 1, 0), none, 5.0)));
}

TEST(EvasionPlanner, KeepsClearOfAWalkerThatMayComeBackAlongItsTrail) {
  // The walker has walked up x = 5.6 from y = 2 to y = 6.5 and stands at its end (it is turning:
  // the velocity estimate is zero). The robot at rest at (5.2, 4.0) facing +y reaches 0.1 m into
  // the lane the walker's disc swept. By its velocity the walker stays where it is, so staying here
  // would do; a walker that comes back down its trail at its speed walks into the robot. The manoeuvre and
  // the pose must keep clear of it; without trails they do not.
  const OccupancyGrid g = openGrid();
  PredictedObstacle o = walker({5.6, 6.5}, {0.0, 0.0}, 0.3, 0, 0.0);
  o.trail = {{5.6, 2.0}, {5.6, 6.5}};
  o.trail_speed = 0.45;
  EvasionRequest request;
  request.start = atRest(5.2, 4.0, M_PI / 2);
  request.obstacles = {o};
  ASSERT_NEAR(EvasionPlanner::trailDistance(kRobot.footprintAt(5.2, 4.0, M_PI / 2), o, 100.0), -0.1, 1e-9);
  ASSERT_GT(EvasionPlanner::trailDistance(kRobot.footprintAt(5.2, 4.0, M_PI / 2), o, 0.0), 1.5);  // reach 0: where it is
  const auto closestRetrace = [&](const EvasionResult& r) {
    double d = 1e9;
    for (double t = 0.0; t <= 6.0 + 1e-9; t += 0.01) {
      const TrajectorySample s = r.trajectory.sampleAt(std::min(t, r.trajectory.endTime()));
      d = std::min(d, Shape::disc(retraced(o, t), o.radius).distanceTo(kRobot.footprintAt(s.x, s.y, s.yaw)));
    }
    return d;
  };
  EvasionParams withoutTrails;
  withoutTrails.trails = false;
  const EvasionPlanner blind(kRobot, withoutTrails);
  EXPECT_FALSE(blind.threatened(request.start, request.obstacles));
  const EvasionResult old = blind.plan(costmapOf(g), request);
  ASSERT_TRUE(old.found) << old.message;
  EXPECT_LE(closestRetrace(old), 0.0) << "without trails the evasion should stay in the walker's way";

  const EvasionPlanner planner(kRobot);
  EXPECT_TRUE(planner.threatened(request.start, request.obstacles));
  const EvasionResult r = planner.plan(costmapOf(g), request);
  ASSERT_TRUE(r.found) << r.message;
  EXPECT_GE(closestRetrace(r), planner.params().path_margin - 1e-6);
  // The pose is off the whole trail by margin (the walker may go anywhere on it within 20 s).
  const auto pose = kRobot.footprintAt(r.x, r.y, r.yaw);
  double offTrail = 1e9;
  for (double y = 2.0; y <= 6.5; y += 0.001) offTrail = std::min(offTrail, Shape::disc({5.6, y}, o.radius).distanceTo(pose));
  EXPECT_GE(offTrail, planner.params().margin - 1e-3);
  EXPECT_TRUE(planner.clearOf(r.trajectory, 0.0, request.obstacles, planner.params().path_margin, true, true));
}
