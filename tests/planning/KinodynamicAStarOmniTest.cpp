// Kinodynamic A* with the omni planning model: plans within the robot's body-frame limits (checked
// on the output trajectory with finite differences), honours start and goal yaw and the start
// velocity, turns rather than crabs, and its heuristic stays below the cost it finds.

#include "kinonav/common/Angles.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/KinodynamicHeuristic.h"
#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/planning/TrajectoryConversion.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/HeadingMetrics.h"

#include "SmallGrids.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <array>
#include <ompl/control/PathControl.h>
#include <ompl/control/PlannerData.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <array>
#include <functional>
#include <cmath>
#include <random>

namespace kinonav {
namespace {

RobotModel robot() { return RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml")); }

std::shared_ptr<const Costmap> emptyMap(double w, double h) {
  return std::make_shared<Costmap>(OccupancyGrid(static_cast<int>(w / 0.05), static_cast<int>(h / 0.05), 0.05), robot(),
                                   CostmapParams{});
}

struct Planned {
  ompl::base::PlannerStatus status;
  Trajectory trajectory;
  double cost = 0.0;
  double duration = 0.0;
  std::shared_ptr<KinodynamicAStar> planner;
};

/// Plans with the setup's configuration (lambda 3 for omni) unless \p lambda > 0.
Planned plan(const std::shared_ptr<const Costmap>& map, const ControlQuery& q, PlanningModel model, double lambda = 0.0,
             const std::function<void(KinodynamicAStar&)>& tweak = {}) {
  ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
  ControlSetupParams params;
  params.model = model;
  const ControlSetup setup = makeControlSetup(map, robot(), params);
  setup.setQuery(q);
  Planned p;
  p.planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
  if (lambda > 0.0) p.planner->setLambdaHeuristic(lambda);
  if (tweak) tweak(*p.planner);
  setup.simple->setPlanner(p.planner);
  p.status = setup.simple->solve(5.0);
  if (setup.simple->haveSolutionPath()) {
    p.trajectory = toTrajectory(setup.simple->getSolutionPath(), 0.05);
    p.duration = setup.simple->getSolutionPath().length();
    p.cost = p.planner->lastStatistics().solutionCost;
  }
  return p;
}

/// Body-frame limits of a trajectory, from its samples alone, within 1 %.
void expectWithinLimits(const Trajectory& t, const RobotModel& r) {
  const double tol = 1.01;
  const auto& s = t.samples();
  auto body = [](const TrajectorySample& q, double& bx, double& by) {
    bx = std::cos(q.yaw) * q.vx + std::sin(q.yaw) * q.vy;
    by = -std::sin(q.yaw) * q.vx + std::cos(q.yaw) * q.vy;
  };
  for (std::size_t i = 0; i < s.size(); ++i) {
    double bx = 0, by = 0;
    body(s[i], bx, by);
    ASSERT_LE(bx, tol * r.max_vel_x) << "t " << s[i].t;
    ASSERT_LE(-bx, tol * r.max_vel_x_backwards + 1e-6) << "t " << s[i].t;
    ASSERT_LE(std::fabs(by), tol * r.max_vel_y) << "t " << s[i].t;
    ASSERT_LE(std::fabs(s[i].wz), tol * r.max_vel_theta) << "t " << s[i].t;
    if (i == 0) continue;
    const double dt = s[i].t - s[i - 1].t;
    if (dt < 1e-6) continue;
    double px = 0, py = 0;
    body(s[i - 1], px, py);
    ASSERT_LE(std::fabs(bx - px) / dt, tol * r.acc_lim_x + 1e-6) << "t " << s[i].t;
    ASSERT_LE(std::fabs(by - py) / dt, tol * r.acc_lim_y + 1e-6) << "t " << s[i].t;
    ASSERT_LE(std::fabs(s[i].wz - s[i - 1].wz) / dt, tol * r.acc_lim_theta + 1e-6) << "t " << s[i].t;
    ASSERT_LE(std::fabs(angleDifference(s[i].yaw, s[i - 1].yaw)) / dt, tol * r.max_vel_theta) << "t " << s[i].t;
  }
}

TEST(KinodynamicAStarOmni, TurnsOnTheSpotWhenFacingAWallItCannotWalkTowards) {
  // A wall 0.23 m ahead of the robot (inscribed radius 0.2 m): every forward primitive ends in
  // the inscribed zone, backward ones exceed max_vel_x_backwards, lateral ones stay in the start's
  // cell. Only turning on the spot, whose first primitives end in the start's own cell, gets out.
  OccupancyGrid grid(200, 120, 0.05);
  for (int cy = 0; cy < grid.height(); ++cy) grid.set(100, cy, CellState::Occupied);  // x in [5.0, 5.05)
  const auto map = std::make_shared<Costmap>(grid, robot(), CostmapParams{});
  ControlQuery q;
  q.start_x = 4.77, q.start_y = 3.05, q.start_yaw = 0.0;
  q.goal_x = 2.0, q.goal_y = 3.05, q.goal_yaw = M_PI;
  const Planned p = plan(map, q, PlanningModel::Omni);
  ASSERT_EQ(p.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << toString(p.planner->lastTermination());
  expectWithinLimits(p.trajectory, robot());
  // It turns (about pi) and walks forward, not backward at 0.1 m/s: well under 27.7 s = 2.77 m / 0.1.
  EXPECT_LT(p.duration, 20.0);
  for (const TrajectorySample& s : p.trajectory.samples()) EXPECT_LT(s.x, 5.0 - 0.2 + 1e-6);
}

TEST(KinodynamicAStarOmni, GoalToTheRightTurnsAndWalksForwardInsteadOfCrabbing) {
  // Start and goal facing +y; the goal 22 m to the robot's right (-x is its left when facing +y).
  const auto map = emptyMap(30.0, 10.0);
  ControlQuery q;
  q.start_x = 4.0, q.start_y = 5.0, q.start_yaw = M_PI / 2;
  q.goal_x = 26.0, q.goal_y = 5.0, q.goal_yaw = M_PI / 2;
  const Planned omni = plan(map, q, PlanningModel::Omni);
  ASSERT_EQ(omni.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  expectWithinLimits(omni.trajectory, robot());
  // Crabbing at 0.2 m/s would take 110 s; walking forward 22 m at 0.75 m/s plus two quarter turns
  // ~ 35 s. (The plan found at the default lambda 3 snakes: about 50 s.)
  EXPECT_LT(omni.duration, 55.0);
  EXPECT_GT(omni.duration, 22.0 / 0.75);
  // It walks forward, not sideways: much of the time at a forward body speed of 0.6 m/s or more.
  int forward = 0;
  for (const TrajectorySample& s : omni.trajectory.samples())
    if (std::cos(s.yaw) * s.vx + std::sin(s.yaw) * s.vy >= 0.6) ++forward;
  EXPECT_GT(forward, static_cast<int>(0.4 * omni.trajectory.size()));
  // Start and goal yaw honoured.
  EXPECT_NEAR(omni.trajectory.front().yaw, M_PI / 2, 1e-9);
  EXPECT_LT(std::fabs(angleDifference(omni.trajectory.back().yaw, M_PI / 2)), 0.1 + 1e-9);
  EXPECT_LT(std::hypot(omni.trajectory.back().x - 26.0, omni.trajectory.back().y - 5.0), 0.1 + 1e-9);
}

TEST(KinodynamicAStarOmni, StartVelocityAndYawRateAreTheTrajectorysFirstSample) {
  const auto map = emptyMap(20.0, 10.0);
  ControlQuery q;
  q.start_x = 3.0, q.start_y = 5.0, q.start_yaw = 0.3;
  q.start_vx = 0.5 * std::cos(0.3), q.start_vy = 0.5 * std::sin(0.3), q.start_wz = 0.2;
  q.goal_x = 15.0, q.goal_y = 3.0, q.goal_yaw = -2.5;
  const Planned p = plan(map, q, PlanningModel::Omni);
  ASSERT_EQ(p.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_NEAR(p.trajectory.front().vx, q.start_vx, 1e-12);
  EXPECT_NEAR(p.trajectory.front().vy, q.start_vy, 1e-12);
  EXPECT_NEAR(p.trajectory.front().wz, 0.2, 1e-12);
  EXPECT_LT(std::fabs(angleDifference(p.trajectory.back().yaw, -2.5)), 0.1 + 1e-9);
  expectWithinLimits(p.trajectory, robot());
}

/// A query's start at rest and its goal as OmniHeuristic sees them.
struct QueryEnds {
  explicit QueryEnds(const ControlQuery& q) : x{q.start_x, q.start_y, q.start_yaw, 0.0, 0.0, 0.0} {
    goal.x = q.goal_x, goal.y = q.goal_y, goal.yaw = q.goal_yaw.value_or(0.0);
    goal.yaw_free = !q.goal_yaw.has_value();
  }
  double x[6];
  OmniTarget goal;
};

TEST(KinodynamicAStarOmni, HeuristicAtTheStartStaysBelowTheCostFound) {
  // lambda = 1, no obstacle bounds in play (empty map): h(start) <= the found solution's cost g.
  const auto map = emptyMap(12.0, 12.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> P(1.5, 10.5), Y(-M_PI, M_PI), D(1.0, 3.5), A(-M_PI, M_PI);
  const OmniLimits limits = OmniLimits::fromRobot(robot());
  const OmniHeuristic h(1.0, limits);
  int solved = 0;
  for (int k = 0; k < 12; ++k) {
    ControlQuery q;
    q.start_x = P(rng), q.start_y = P(rng), q.start_yaw = Y(rng);
    const double d = D(rng), a = A(rng);
    q.goal_x = std::clamp(q.start_x + d * std::cos(a), 1.5, 10.5), q.goal_y = std::clamp(q.start_y + d * std::sin(a), 1.5, 10.5);
    q.goal_yaw = Y(rng);
    const Planned p = plan(map, q, PlanningModel::Omni, 1.0);
    if (p.status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
    ++solved;
    const QueryEnds e(q);
    EXPECT_LE(h.lowerBound(e.x, e.goal), p.cost + 1e-9) << k;
    expectWithinLimits(p.trajectory, robot());
  }
  EXPECT_GE(solved, 8);
}

/// Two rooms joined by a corridor 1 m wide and 2.5 m long (its soft cost is what the rounds' sum adds).
std::shared_ptr<const Costmap> twoRoomsMap() {
  OccupancyGrid grid = test::freeGrid(10.0, 6.0);
  test::occupyRect(grid, 3.75, 0.0, 6.25, 2.5);
  test::occupyRect(grid, 3.75, 3.5, 6.25, 6.0);
  return std::make_shared<const Costmap>(grid, robot(), CostmapParams{});
}

/// The obstacle-aware grids of the planner's omni heuristic for query \p q with makeControlSetup's
/// defaults, the soft-cost-alone one included.
bool buildPlannerGrids(KinodynamicHeuristic& h, const Costmap& map, const ControlQuery& q) {
  const ControlSetupParams defaults;
  HeuristicLimits hl;
  hl.n = 2;
  hl.rho = defaults.rho;
  h.reset(hl);
  GeodesicProblem problem;
  problem.costmap = &map;
  problem.costThreshold = defaults.cost_threshold;
  problem.goalX = q.goal_x, problem.goalY = q.goal_y, problem.startX = q.start_x, problem.startY = q.start_y;
  problem.speed = OmniLimits::fromRobot(robot()).maxPlanarSpeed();
  problem.rhoC = defaults.rho_c;
  return h.buildGeodesic(problem) && h.buildSoftAlone();
}

TEST(KinodynamicAStarOmni, AnytimeRoundsUseTheLargerOfTheSoftCostSumAndTheTimeAndSoftBound) {
  // After the first solution (lambda 3), a round at lambda 1: every node it expands has f - g =
  // max(OmniHeuristic + softCost, timeAndSoftCost), computed here from the same grids; and the
  // sum is the larger at some of them (the rounds' heuristic differs from the first round's).
  const auto map = twoRoomsMap();
  ControlQuery q;
  q.start_x = 1.5, q.start_y = 4.5, q.start_yaw = 2.0, q.goal_x = 8.5, q.goal_y = 1.5, q.goal_yaw = -2.5;
  KinodynamicHeuristic h;
  ASSERT_TRUE(buildPlannerGrids(h, *map, q));
  const OmniHeuristic omni(ControlSetupParams{}.rho, OmniLimits::fromRobot(robot()));
  const QueryEnds e(q);
  std::vector<std::array<double, 8>> expanded;  // state, g, f
  const Planned p = plan(map, q, PlanningModel::Omni, 3.0, [&](KinodynamicAStar& planner) {
    planner.setAnytime(true);
    planner.setAnytimeInitialLambda(3.0);
    planner.setAnytimeSecondLambda(1.0);
    planner.setMaxExpansions(20000);
    planner.setAnytimeCorridorRadius(0.0);  // every round after the first at lambda 1: f - g = h
    planner.setExpansionCallback([&](const double* x, double g, double f) {
      expanded.push_back({x[0], x[1], x[2], x[3], x[4], x[5], g, f});
    });
  });
  ASSERT_EQ(p.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_FALSE(p.planner->lastSolutions().empty());
  const std::size_t first = p.planner->lastSolutions().front().expansions;
  int checked = 0, matched = 0, sumLarger = 0;
  for (std::size_t i = first + 1; i < expanded.size(); ++i) {
    const double* x = expanded[i].data();
    const double tGeo = h.minimumTime(x[0], x[1]), timeAndSoft = h.timeAndSoftCost(x[0], x[1]);
    const double sum = omni.lowerBound(x, e.goal, tGeo) + h.softCost(x[0], x[1]);
    const double expected = std::max(sum, timeAndSoft);
    ++checked;
    if (std::fabs(expanded[i][7] - expanded[i][6] - expected) <= 1e-9 * std::max(1.0, expected)) ++matched;
    if (sum > timeAndSoft + 1e-6) ++sumLarger;
  }
  EXPECT_GT(checked, 100);
  // Shot ends keep the h they were made with; every other node is on the rounds' heuristic (with
  // the first round's max(OmniHeuristic, timeAndSoftCost), 401 of 19 925 matched).
  EXPECT_GE(matched, checked * 99 / 100);
  EXPECT_GT(sumLarger, checked / 2);
}

TEST(KinodynamicAStarOmni, EffortTimeBoundPlusSoftCostAloneStaysBelowTheLambdaOneCost) {
  // The anytime rounds' omni bound: OmniHeuristic's effort + rho T bound plus the grid bound on
  // rho_c integral F ds alone (KinodynamicHeuristic::softCost), against the cost of the lambda = 1
  // plan (itself above the true optimum) on random queries between walls, with random yaws. It
  // must also be useful: above the first round's max(OmniHeuristic, time-plus-soft grid) on some.
  const auto map = twoRoomsMap();
  const OmniHeuristic omni(ControlSetupParams{}.rho, OmniLimits::fromRobot(robot()));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> X(0.6, 3.2), Y(0.6, 5.4), Yaw(-M_PI, M_PI);
  int checked = 0, tighter = 0;
  for (int k = 0; k < 40 && checked < 8; ++k) {
    ControlQuery q;
    q.start_x = X(rng), q.start_y = Y(rng), q.goal_x = 10.0 - X(rng), q.goal_y = Y(rng);
    q.start_yaw = Yaw(rng), q.goal_yaw = Yaw(rng);
    if (map->cost(q.start_x, q.start_y) >= costs::kInscribed ||
        map->cost(q.goal_x, q.goal_y) >= costs::kInscribed)
      continue;
    KinodynamicHeuristic h;
    ASSERT_TRUE(buildPlannerGrids(h, *map, q));
    const double tGeo = h.minimumTime(q.start_x, q.start_y);
    if (tGeo == KinodynamicHeuristic::kUnreachable) continue;
    const Planned p = plan(map, q, PlanningModel::Omni, 1.0);
    if (p.status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
    ++checked;
    const QueryEnds e(q);
    const double effortAndTime = omni.lowerBound(e.x, e.goal, tGeo);
    const double sum = effortAndTime + h.softCost(q.start_x, q.start_y);
    EXPECT_LE(sum, p.cost + 1e-9) << k;
    if (sum > std::max(effortAndTime, h.timeAndSoftCost(q.start_x, q.start_y)) + 1e-6) ++tighter;
  }
  EXPECT_GE(checked, 6);
  EXPECT_GE(tighter, 1);
}

TEST(KinodynamicAStarOmni, TurnWalkTurnShotPlansAnOpenQueryStraightAndCheaper) {
  // The README's example: from (5, 5) facing +x to (5, 25) facing -x on the empty 30 m map. The
  // straight plan turns pi / 2 left, walks 20 m, turns pi / 2 left: pi rad of yaw, no reversal.
  const RobotModel r = robot();
  const auto map = std::make_shared<const Costmap>(loadMap(test::sourcePath("maps/empty_30m.yaml")), r, CostmapParams{});
  ControlQuery q;
  q.start_x = 5.0, q.start_y = 5.0, q.start_yaw = 0.0;
  q.goal_x = 5.0, q.goal_y = 25.0, q.goal_yaw = 3.1416;
  // Turn-walk-turn alone (no arc shots, in shots or guidance jumps) against the cubic.
  const Planned line = plan(map, q, PlanningModel::Omni, 0.0, [](KinodynamicAStar& a) { a.setArcShots(false); });
  const Planned cubic = plan(map, q, PlanningModel::Omni, 0.0, [](KinodynamicAStar& a) {
    a.setLineShotDistance(0.0);
    a.setArcShots(false);
  });
  ASSERT_EQ(line.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(cubic.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  expectWithinLimits(line.trajectory, r);
  const HeadingMetrics h = measureHeading(line.trajectory);
  EXPECT_LE(h.turn_travelled, 3.3);
  EXPECT_EQ(h.yaw_rate_reversals, 0u);
  EXPECT_LE(line.cost, cubic.cost);
  EXPECT_LT(line.duration, 36.0);  // 20 m at 0.75 m/s and two quarter turns: 34.6 s time-optimal
  EXPECT_LT(std::hypot(line.trajectory.back().x - 5.0, line.trajectory.back().y - 25.0), 0.1 + 1e-9);
}

TEST(KinodynamicAStarOmni, ArcShotsPlanTurnsFasterThanTurnWalkTurn) {
  // Empty 30 m map, from rest: a goal that asks a 90-degree turn (8 m ahead, 6 m to the left,
  // facing +y) and the README's U-turn above. The arc shot walks its turns; within every
  // robot-frame limit, on the goal.
  const RobotModel r = robot();
  const auto map = std::make_shared<const Costmap>(loadMap(test::sourcePath("maps/empty_30m.yaml")), r, CostmapParams{});
  const std::array<std::array<double, 3>, 2> goals{{{13.0, 11.0, M_PI / 2}, {5.0, 25.0, 3.1416}}};
  for (const std::array<double, 3>& g : goals) {
    ControlQuery q;
    q.start_x = 5.0, q.start_y = 5.0, q.start_yaw = 0.0;
    q.goal_x = g[0], q.goal_y = g[1], q.goal_yaw = g[2];
    const Planned arc = plan(map, q, PlanningModel::Omni);
    const Planned line = plan(map, q, PlanningModel::Omni, 0.0, [](KinodynamicAStar& a) { a.setArcShots(false); });
    ASSERT_EQ(arc.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(line.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    expectWithinLimits(arc.trajectory, r);
    EXPECT_LT(arc.duration, line.duration - 1.0) << g[0] << ", " << g[1];
    EXPECT_LT(arc.cost, line.cost);
    EXPECT_LT(std::hypot(arc.trajectory.back().x - g[0], arc.trajectory.back().y - g[1]), 0.1 + 1e-9);
  }
}

TEST(KinodynamicAStarOmni, GuidedPlanWalksOnThroughItsWaypointsInsteadOfStoppingAtEach) {
  // The demo's route across the bundled polygon world: the geodesic guidance jumps from waypoint
  // to waypoint. With jumps that end at rest only, the plan stopped five times before its final
  // stop (at t = 2.8, 9.2, 23.8, 42.4 and 58.1 s of 64.7 s); a jump also ends walking on.
  const RobotModel r = robot();
  const auto map =
      std::make_shared<const Costmap>(loadMap(test::sourcePath("maps/polygon_world_30m.yaml")), r, CostmapParams{});
  ControlQuery q;
  q.start_x = 2.0, q.start_y = 2.0, q.start_yaw = 0.785;
  q.goal_x = 28.0, q.goal_y = 28.0, q.goal_yaw = 0.785;
  const Planned p = plan(map, q, PlanningModel::Omni);
  ASSERT_EQ(p.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  expectWithinLimits(p.trajectory, r);
  int stops = 0;  // from walking (> 0.3 m/s) to standing (< 0.05 m/s), the final stop excluded
  bool walking = false;
  for (const TrajectorySample& s : p.trajectory.samples()) {
    const double v = std::hypot(s.vx, s.vy);
    if (v > 0.3) walking = true;
    if (walking && v < 0.05) ++stops, walking = false;
  }
  EXPECT_LE(stops - 1, 2) << "duration " << p.duration;
}

/// Children of the root (at rest) after one expansion, shots and guidance off: by the sign of their
/// yaw acceleration {alpha < 0, alpha = 0, alpha > 0}, and [3] the turns on the spot (no body
/// acceleration, alpha != 0).
std::array<int, 4> rootChildrenByTurn(unsigned int yawRateCells) {
  const auto map = emptyMap(10.0, 10.0);
  ControlQuery q;
  q.start_x = 5.0, q.start_y = 5.0, q.start_yaw = 0.3;
  q.goal_x = 8.0, q.goal_y = 8.0, q.goal_yaw = 1.0;
  const Planned p = plan(map, q, PlanningModel::Omni, 0.0, [&](KinodynamicAStar& a) {
    a.setYawRateCells(yawRateCells);
    a.setMaxExpansions(1);
    a.setShotDistance(0.0);
    a.setLineShotDistance(0.0);
    a.setJumpDistance(0.0);
  });
  ompl::base::PlannerData data(p.planner->getSpaceInformation());
  p.planner->getPlannerData(data);
  std::array<int, 4> count{0, 0, 0, 0};
  const unsigned int root = data.getStartIndex(0);
  std::vector<unsigned int> children;
  data.getEdges(root, children);
  for (unsigned int c : children) {
    const auto& edge = static_cast<const ompl::control::PlannerDataEdgeControl&>(data.getEdge(root, c));
    const double* u = edge.getControl()->as<ompl::control::RealVectorControlSpace::ControlType>()->values;
    ++count[u[2] < 0.0 ? 0 : u[2] > 0.0 ? 2 : 1];
    if (u[0] == 0.0 && u[1] == 0.0 && u[2] != 0.0) ++count[3];
  }
  return count;
}

TEST(KinodynamicAStarOmni, YawRateCellsKeepATurnThatStartsApartFromItsStraightTwin) {
  // From rest, a primitive of yaw acceleration acc_lim_theta turns 0.07 rad in tau = 0.5 s: it ends
  // in the position and yaw cell of its twin with the same body acceleration and no turn, which
  // costs less effort, and the turn on the spot ends in the start's own, closed, cell. With cells
  // of x, y and yaw only, the search could not start a turn where it moves less than a cell per
  // primitive (the demo's plan crawled through a gap with its heading 0.6 rad off its way). With
  // the three yaw-rate cells every turning child keeps a cell of its own.
  const std::array<int, 4> cells = rootChildrenByTurn(3);
  EXPECT_GT(cells[1], 0);
  EXPECT_GE(cells[0], cells[1]);
  EXPECT_GE(cells[2], cells[1]);
  EXPECT_EQ(cells[3], 2);  // the turns on the spot, left and right
  // Without them (the former cells) the turns on the spot are lost, and turning children with them.
  const std::array<int, 4> none = rootChildrenByTurn(1);
  EXPECT_EQ(none[3], 0);
  EXPECT_LT(none[0] + none[2], cells[0] + cells[2]);
  EXPECT_THROW(KinodynamicAStar(makeControlSetup(emptyMap(5.0, 5.0), robot(), ControlSetupParams{})
                                    .simple->getSpaceInformation())
                   .setYawRateCells(2),
               std::invalid_argument);
}

TEST(KinodynamicAStarOmni, ModelParameterMustMatchTheProblem) {
  const auto map = emptyMap(10.0, 10.0);
  ControlQuery q;
  q.start_x = 2.0, q.start_y = 2.0, q.goal_x = 8.0, q.goal_y = 8.0;
  for (PlanningModel problem : {PlanningModel::Isotropic, PlanningModel::Omni}) {
    ControlSetupParams params;
    params.model = problem;
    const ControlSetup setup = makeControlSetup(map, robot(), params);
    setup.setQuery(q);
    auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
    ASSERT_TRUE(planner->params().setParam("model", problem == PlanningModel::Omni ? "isotropic" : "omni"));
    setup.simple->setPlanner(planner);
    EXPECT_THROW(setup.simple->solve(1.0), ompl::Exception);
  }
  EXPECT_THROW(KinodynamicAStar(makeControlSetup(map, robot()).simple->getSpaceInformation()).setModel("holonomic"),
               std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
