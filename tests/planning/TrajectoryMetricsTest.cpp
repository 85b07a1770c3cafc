#include "kinonav/planning/TrajectoryMetrics.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryConversion.h"

#include "BoxRobot.h"
#include "SmallGrids.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace kinonav {
namespace {

RobotModel rectangleRobot() { return test::jueyingBox("rect"); }

/// 20 m x 10 m, free, with a wall along y in [7, 10) when \p wall.
Costmap roomCostmap(bool wall) {
  OccupancyGrid g(400, 200, 0.05);
  if (wall)
    test::occupyCells(g, 0, 140, 400, 200);
  CostmapParams p;
  p.inflation_radius = 1.0;
  return Costmap(g, rectangleRobot(), p);
}

oc::SpaceInformationPtr doubleIntegratorSpace(double amax) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  space->setBounds(-100, 100);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-amax);
  cb.setHigh(amax);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<DoubleIntegratorPropagator>(si));
  si->setup();
  return si;
}

/// Straight line along x at constant speed v from (x0, y) for duration T, sampled every dt.
Trajectory line(double x0, double y, double v, double T, double dt, double yaw = 0.0) {
  Trajectory t;
  const int n = static_cast<int>(std::round(T / dt));
  for (int k = 0; k <= n; ++k) {
    TrajectorySample s;
    s.t = k * dt;
    s.x = x0 + v * s.t;
    s.y = y;
    s.yaw = yaw;
    s.vx = v;
    t.append(s);
  }
  return t;
}

TEST(TrajectoryMetrics, RandomControlPathsMatchTheirExactIntegrals) {
  const Costmap free = roomCostmap(false);  // F = 0 away from the border: check with rho_c = 0 anyway
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const double amax = 1.0;
    const auto si = doubleIntegratorSpace(amax);
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> acc(-amax, amax), dur(0.05, 0.8);
    oc::PathControl path(si);
    ob::State* s = si->allocState();
    ob::State* next = si->allocState();
    oc::Control* c = si->allocControl();
    double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    x[0] = 5.0;
    x[1] = 5.0;
    x[2] = 0.2;
    x[3] = -0.1;
    path.append(s);
    double effort = 0.0, duration = 0.0, maxSpeed = std::hypot(x[2], x[3]), maxAcc = 0.0, maxU2 = 0.0;
    double length = 0.0;
    const int pieces = 4 + static_cast<int>(seed % 10);
    for (int k = 0; k < pieces; ++k) {
      double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
      u[0] = acc(rng);
      u[1] = acc(rng);
      const double d = dur(rng);
      const double* p = s->as<ob::RealVectorStateSpace::StateType>()->values;
      // Brute-force length: |v| integrated with the midpoint rule on 2000 steps.
      for (int j = 0; j < 2000; ++j) {
        const double t = (j + 0.5) * d / 2000;
        length += std::hypot(p[2] + u[0] * t, p[3] + u[1] * t) * d / 2000;
      }
      si->getStatePropagator()->propagate(s, c, d, next);
      path.append(next, c, d);
      const double* q = next->as<ob::RealVectorStateSpace::StateType>()->values;
      // Velocity is affine in t: its norm is largest at an end of the control.
      maxSpeed = std::max(maxSpeed, std::hypot(q[2], q[3]));
      maxAcc = std::max({maxAcc, std::abs(u[0]), std::abs(u[1])});
      maxU2 = std::max(maxU2, u[0] * u[0] + u[1] * u[1]);
      effort += (u[0] * u[0] + u[1] * u[1]) * d;
      duration += d;
      std::swap(s, next);
    }
    si->freeState(s);
    si->freeState(next);
    si->freeControl(c);

    TrajectoryMetricsOptions o;
    o.rho = 2.0;
    o.rho_c = 0.0;
    const double dt = 1e-3;
    const TrajectoryMetrics m = measureTrajectory(controlPathTrajectory(path, dt), free, o);
    // The trapezoid rule errs only on the interval around each switch of control: at most dt * max|u|^2 each.
    const double effortBound = (pieces + 1) * dt * maxU2 + 1e-9;
    EXPECT_NEAR(m.duration, duration, 1e-12) << seed;
    EXPECT_NEAR(m.effort, effort, effortBound) << seed;
    EXPECT_NEAR(m.effort, controlEffort(path), effortBound) << seed;
    EXPECT_NEAR(m.kinodynamic_cost, effort + 2.0 * duration, effortBound) << seed;
    EXPECT_NEAR(m.length, length, 1e-4 * length + 1e-6) << seed;
    EXPECT_NEAR(m.max_speed, maxSpeed, 2.0 * amax * dt) << seed;
    EXPECT_NEAR(m.max_acceleration, maxAcc, 1e-12) << seed;
    EXPECT_DOUBLE_EQ(m.speed_violation, 0.0);
  }
}

TEST(TrajectoryMetrics, SoftCostIsTheLineIntegralOfF) {
  const Costmap map = roomCostmap(true);  // wall from y = 7
  // Along y = 6.4 (0.6 m from the wall, inside the inflation) at 0.5 m/s for 20 s: 10 m.
  const Trajectory t = line(2.0, 6.4, 0.5, 20.0, 1e-3);
  TrajectoryMetricsOptions o;
  o.rho = 1.0;
  o.rho_c = 3.0;
  const TrajectoryMetrics m = measureTrajectory(t, map, o);
  double expected = 0.0;  // integral F ds by the midpoint rule on 0.1 mm steps
  const int n = 100000;
  for (int k = 0; k < n; ++k) expected += map.softCost(2.0 + (k + 0.5) * 10.0 / n, 6.4) * 10.0 / n;
  ASSERT_GT(expected, 0.5);  // the line is well inside the inflation
  EXPECT_NEAR(m.soft_cost, expected, 1e-3 * expected);
  EXPECT_NEAR(m.effort, 0.0, 1e-12);
  EXPECT_NEAR(m.kinodynamic_cost, 20.0 + 3.0 * m.soft_cost, 1e-9);
  EXPECT_NEAR(m.length, 10.0, 1e-9);
  EXPECT_NEAR(m.min_clearance, 0.6, map.resolution());
  EXPECT_TRUE(m.collision_free);
}

TEST(TrajectoryMetrics, ReportsLimitViolations) {
  const Costmap map = roomCostmap(false);
  Trajectory t = line(2.0, 5.0, 1.0, 2.0, 0.01);
  t.samples()[50].ax = -1.5;
  t.samples()[60].ay = 1.2;
  TrajectoryMetricsOptions o;
  o.max_speed = 0.75;
  o.max_acceleration = 1.0;
  const TrajectoryMetrics m = measureTrajectory(t, map, o);
  EXPECT_NEAR(m.max_speed, 1.0, 1e-12);
  EXPECT_NEAR(m.speed_violation, 0.25, 1e-12);
  EXPECT_NEAR(m.max_acceleration, 1.5, 1e-12);
  EXPECT_NEAR(m.acceleration_violation, 0.5, 1e-12);
  o.max_speed = 0.0;  // not checked
  o.max_acceleration = 2.0;
  const TrajectoryMetrics n = measureTrajectory(t, map, o);
  EXPECT_EQ(n.speed_violation, 0.0);
  EXPECT_EQ(n.acceleration_violation, 0.0);
}

TEST(TrajectoryMetrics, CentreAndFootprintCollisionChecks) {
  const Costmap map = roomCostmap(true);  // wall from y = 7; l1 = inscribed radius 0.2
  const FootprintChecker footprint(map, rectangleRobot());
  TrajectoryMetricsOptions o;
  // 0.25 m from the wall: the centre is outside the inscribed radius (cost < 253), the rectangle
  // facing along the wall (half width 0.2) is clear, turned across it (half length 0.3) it is not.
  const Trajectory along = line(2.0, 6.75, 0.5, 10.0, 1e-3, 0.0);
  const Trajectory across = line(2.0, 6.75, 0.5, 10.0, 1e-3, M_PI / 2);
  EXPECT_TRUE(measureTrajectory(across, map, o).collision_free);  // centre check
  o.footprint = &footprint;
  const TrajectoryMetrics a = measureTrajectory(along, map, o);
  EXPECT_TRUE(a.collision_free);
  EXPECT_NEAR(a.min_clearance, 0.05, 1e-4);
  const TrajectoryMetrics b = measureTrajectory(across, map, o);
  EXPECT_FALSE(b.collision_free);
  EXPECT_EQ(b.collisions, b.collision_checks);
  EXPECT_EQ(b.min_clearance, 0.0);
  // Checks at most a quarter cell apart along the 5 m path, at most one 0.5 mm sample step closer.
  EXPECT_GE(b.collision_checks, static_cast<std::size_t>(5.0 / 0.0125) + 1);
  EXPECT_LE(b.collision_checks, static_cast<std::size_t>(5.0 / (0.0125 - 0.0005)) + 2);

  o.footprint = nullptr;
  const Trajectory through = line(2.0, 7.5, 0.5, 4.0, 1e-3);  // inside the wall
  const TrajectoryMetrics c = measureTrajectory(through, map, o);
  EXPECT_FALSE(c.collision_free);
  EXPECT_EQ(c.min_clearance, 0.0);
}

TEST(TrajectoryMetrics, KinodynamicAStarPathCostEqualsItsObjective) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  OccupancyGrid g(200, 160, 0.05);  // 10 m x 8 m with a wall in the middle
  test::occupyCells(g, 96, 0, 104, 110);
  auto costmap = std::make_shared<Costmap>(g, rectangleRobot(), CostmapParams{});
  ControlSetupParams params;
  params.rho = 1.5;
  params.rho_c = 0.0;
  ControlSetup setup = makeControlSetup(costmap, rectangleRobot(), params);
  setup.setStartAndGoal(2.0, 2.0, 0.0, 0.0, 8.0, 2.0);
  auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setLambdaHeuristic(2.0);
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  const oc::PathControl& path = setup.simple->getSolutionPath();
  double objective = 0.0, maxU2 = 0.0;
  for (std::size_t k = 0; k < path.getControlCount(); ++k) {
    const double* x = path.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* u = path.getControl(k)->as<oc::RealVectorControlSpace::ControlType>()->values;
    objective += setup.objective->primitiveCost(x, x + 2, u, path.getControlDuration(k));
    maxU2 = std::max(maxU2, u[0] * u[0] + u[1] * u[1]);
  }
  TrajectoryMetricsOptions o;
  o.rho = 1.5;
  o.rho_c = 0.0;
  o.max_speed = 0.75;
  o.max_acceleration = 1.0;
  const double dt = 1e-3;
  const TrajectoryMetrics m = measureTrajectory(controlPathTrajectory(path, dt), *costmap, o);
  EXPECT_NEAR(m.kinodynamic_cost, objective, (path.getControlCount() + 1) * dt * maxU2);
  EXPECT_NEAR(m.duration, path.length(), 1e-12);
  EXPECT_TRUE(m.collision_free);
  EXPECT_LE(m.speed_violation, 1e-9);
  EXPECT_LE(m.acceleration_violation, 1e-9);
}

TEST(TrajectoryMetrics, GeometricPathsAreTimedAndSE2KeepsItsYaw) {
  // A plane path: duration is the time parameterisation's.
  auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
  plane->setBounds(0, 10);
  auto si = std::make_shared<ob::SpaceInformation>(plane);
  si->setup();
  og::PathGeometric p(si);
  ob::ScopedState<> s(si);
  for (auto [x, y] : {std::pair{1.0, 1.0}, {5.0, 1.0}, {5.0, 4.0}}) {
    s[0] = x;
    s[1] = y;
    p.append(s.get());
  }
  SpeedLimits limits;
  limits.max_speed = 0.75;
  limits.max_acceleration = 0.7;
  limits.max_lateral_acceleration = 0.7;
  TimeParameterizationOptions tpo;
  tpo.sample_period = 1e-3;
  const Trajectory t = geometricPathTrajectory(p, limits, tpo);
  const TimeParameterization tp(planarPoints(p), limits, tpo);
  EXPECT_NEAR(t.duration(), tp.duration(), 1e-9);
  EXPECT_NEAR(t.samples()[t.size() / 10].yaw, 0.0, 1e-6);  // along +x on the first line

  // SE(2): the path's own yaw, interpolated along the path.
  auto se2 = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0);
  b.setHigh(10);
  se2->setBounds(b);
  auto si2 = std::make_shared<ob::SpaceInformation>(se2);
  si2->setup();
  og::PathGeometric q(si2);
  ob::ScopedState<ob::SE2StateSpace> a(si2);
  a->setXY(1.0, 1.0);
  a->setYaw(0.5);
  q.append(a.get());
  a->setXY(9.0, 1.0);
  a->setYaw(1.5);
  q.append(a.get());
  const Trajectory u = geometricPathTrajectory(q, limits, tpo);
  EXPECT_NEAR(u.front().yaw, 0.5, 1e-9);
  EXPECT_NEAR(u.back().yaw, 1.5, 1e-9);
  for (const TrajectorySample& x : u.samples()) {
    const double expected = 0.5 + (x.x - 1.0) / 8.0;  // linear in the distance travelled
    ASSERT_NEAR(x.yaw, expected, 1e-6);
  }
}

TEST(TrajectoryMetrics, RejectsBadInput) {
  const Costmap map = roomCostmap(false);
  EXPECT_THROW(measureTrajectory(Trajectory(), map, {}), std::invalid_argument);
  TrajectoryMetricsOptions o;
  o.rho = -1.0;
  EXPECT_THROW(measureTrajectory(line(1, 1, 0.5, 1, 0.01), map, o), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
