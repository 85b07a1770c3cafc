#include "kinonav/planning/KinodynamicAStar.h"

#include "KinodynamicTestSupport.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/TrajectoryConversion.h"
#include "SmallGrids.h"

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/control/PlannerData.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <random>

namespace kinonav::test {
namespace {

OccupancyGrid emptyGrid(double w, double h, double res = 0.05) { return test::freeGrid(w, h, res); }

void fillRect(OccupancyGrid& g, double x0, double y0, double x1, double y1) { test::occupyRect(g, x0, y0, x1, y1); }

/// 20 m x 12 m with three walls with gaps and a few blocks.
OccupancyGrid clutteredGrid() {
  OccupancyGrid g = emptyGrid(20.0, 12.0);
  fillRect(g, 5.0, 0.0, 5.4, 8.0);
  fillRect(g, 10.0, 4.0, 10.4, 12.0);
  fillRect(g, 15.0, 0.0, 15.4, 7.0);
  fillRect(g, 2.0, 9.0, 3.0, 10.0);
  fillRect(g, 12.0, 1.0, 13.0, 2.5);
  fillRect(g, 17.0, 9.0, 18.5, 10.0);
  return g;
}

const ompl::control::PathControl& solutionPath(const Problem2D& p) {
  return *p.pdef->getSolutionPath()->as<ompl::control::PathControl>();
}

std::shared_ptr<KinodynamicAStar> makePlanner(const Problem2D& p) {
  auto planner = std::make_shared<KinodynamicAStar>(p.si);
  planner->setProblemDefinition(p.pdef);
  planner->setCollisionResolution(p.map->resolution());
  if (p.limits.speed > 0.0) planner->setMaxSpeed(p.limits.speed);
  planner->setup();
  return planner;
}

class KinodynamicAStarTest : public ::testing::Test {
protected:
  void SetUp() override { ompl::msg::setLogLevel(std::getenv("KA_DEBUG") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN); }
};

TEST_F(KinodynamicAStarTest, EmptyMapCostIsNearTheObvpOptimum) {
  // Limits loose enough that the unconstrained OBVP optimum is itself feasible.
  Limits limits{3.0, 0.0, 2.0};
  auto p = makeProblem2D(makeCostmap(emptyGrid(12.0, 8.0)), limits, 0.0, 1.0);
  setStartGoal(p, 1.5, 1.5, 10.0, 6.0, 0.05, 0.0, 0.0, 0.05);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(1.0);
  planner->setTau(0.4);
  planner->setMu(4);
  planner->setResolution(0.05);
  planner->setVelocityResolution(0.1);
  planner->setShotDistance(1.0);  // the shot only closes the last metre
  const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(60.0));
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  const double optimum = obvp(Eigen::Vector2d(1.5, 1.5), Eigen::Vector2d::Zero(), Eigen::Vector2d(10.0, 6.0),
                              Eigen::Vector2d::Zero(), 1.0).cost;
  const double cost = planner->lastStatistics().solutionCost;
  EXPECT_GE(cost, optimum * (1 - 1e-9));  // no trajectory beats the OBVP
  EXPECT_LE(cost, optimum * 1.04) << "optimum " << optimum;
  // The reported cost is the path's effort + rho T (no soft term here).
  const auto& path = solutionPath(p);
  EXPECT_NEAR(controlEffort(path) + 1.0 * path.length(), cost, 1e-9 * cost);
}

TEST_F(KinodynamicAStarTest, PathsRespectEveryBoundAndAvoidObstacles) {
  Limits limits{0.75, 0.75, 1.0};
  auto map = makeCostmap(clutteredGrid());
  const double radius = 0.25;
  DiscValidityChecker check(nullptr, map, radius);
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> X(0.5, 19.5), Y(0.5, 11.5);
  int solved = 0, tried = 0;
  while (tried < 12) {
    const double sx = X(rng), sy = Y(rng), gx = X(rng), gy = Y(rng);
    if (!check.clear(sx, sy) || !check.clear(gx, gy) || std::hypot(gx - sx, gy - sy) < 4.0) continue;
    ++tried;
    auto p = makeProblem2D(map, limits, radius, 1.0, 0.5);
    setStartGoal(p, sx, sy, gx, gy, 0.1);
    auto planner = makePlanner(p);
    planner->setLambdaHeuristic(1.5);
    const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(20.0));
    ASSERT_TRUE(status) << "no path at all";
    const auto& path = solutionPath(p);
    // Checked every 1 cm: the disc must be clear everywhere (the planner checks the margin-inflated
    // checker once per cell of travel; the margin is what covers the chords between its samples).
    expectPathFeasible(path, *p.si, limits, [&](const double* x) { return check.discClear(x[0], x[1]); });
    EXPECT_TRUE(path.check());  // and every propagation step against the checker itself
    if (status == ompl::base::PlannerStatus::EXACT_SOLUTION) {
      ++solved;
      const double* end = path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
      EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
      EXPECT_LE(std::hypot(end[0] - gx, end[1] - gy), 0.1 + 1e-9);
      // The dense trajectory has the same samples as the path (exact shot included).
      const Trajectory traj = toTrajectory(path, 0.05);
      EXPECT_NEAR(traj.duration(), path.length(), 1e-9);
      EXPECT_NEAR(traj.back().x, end[0], 1e-9);
      EXPECT_NEAR(traj.back().vy, end[3], 1e-9);
    }
  }
  EXPECT_GE(solved, 10);
}

// OMPL's PathControl::check() (and so the "correct solution" column of ompl::tools::Benchmark)
// re-propagates every control for round(duration / step) whole propagation steps: every duration
// the planner emits, primitives, keep-acceleration pieces and shot pieces alike, must be whole
// steps, whatever the step size, with a moving start and with shots.
TEST_F(KinodynamicAStarTest, SolutionsPassOmplsPathCheckForAnyPropagationStep) {
  Limits limits{0.75, 0.75, 1.0};
  auto map = makeCostmap(clutteredGrid());
  const double radius = 0.25;
  DiscValidityChecker check(nullptr, map, radius);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> X(0.5, 19.5), Y(0.5, 11.5);
  int checked = 0;
  for (const double step : {0.05, 0.067, 0.1, 0.13}) {
    for (int tried = 0; tried < 3;) {
      const double sx = X(rng), sy = Y(rng), gx = X(rng), gy = Y(rng);
      if (!check.clear(sx, sy) || !check.clear(gx, gy) || std::hypot(gx - sx, gy - sy) < 4.0) continue;
      ++tried;
      auto p = makeProblem2D(map, limits, radius, 1.0, 0.5);
      p.si->setPropagationStepSize(step);
      setStartGoal(p, sx, sy, gx, gy, 0.1, tried == 1 ? 0.3 : 0.0, 0.0);  // one moving start per step
      auto planner = makePlanner(p);
      planner->setShotDistance(3.0);
      const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(20.0));
      if (status != ompl::base::PlannerStatus::EXACT_SOLUTION) continue;
      const auto& path = solutionPath(p);
      EXPECT_TRUE(path.check()) << "step " << step << " query " << tried;
      for (std::size_t i = 0; i < path.getControlCount(); ++i) {
        const double steps = path.getControlDuration(i) / step;
        EXPECT_NEAR(steps, std::round(steps), 1e-9) << "control " << i << " step " << step;
      }
      // Bounds and continuity; collisions at the search's own sample spacing (the check above visits
      // every propagation step; finer sampling is PathsRespectEveryBoundAndAvoidObstacles' business).
      expectPathFeasible(path, *p.si, limits, [](const double*) { return true; });
      ++checked;
    }
  }
  EXPECT_GE(checked, 10);
}

TEST_F(KinodynamicAStarTest, HonoursAShortTerminationCondition) {
  // A large open-plan maze solved with an admissible, slow setting: 10 ms is far too little.
  OccupancyGrid g = emptyGrid(60.0, 60.0, 0.1);
  for (int k = 1; k < 6; ++k) fillRect(g, 10.0 * k, (k % 2) ? 0.0 : 5.0, 10.0 * k + 0.5, (k % 2) ? 55.0 : 60.0);
  Limits limits{0.75, 0.75, 1.0};
  auto p = makeProblem2D(makeCostmap(g), limits, 0.25);
  setStartGoal(p, 2.0, 2.0, 57.0, 57.0);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(1.0);
  planner->setResolution(0.05);
  planner->setVelocityResolution(0.1);
  const auto t0 = std::chrono::steady_clock::now();
  const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(0.010));
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(status, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(planner->lastTermination(), SearchTermination::TerminationCondition);
  EXPECT_LT(elapsed, 0.5);  // loose: 10 ms plus one expansion and the path
  // The approximate path is a real, feasible path ending at the closest node, with that node's velocity.
  const auto& path = solutionPath(p);
  DiscValidityChecker check(nullptr, p.map, 0.25);
  expectPathFeasible(path, *p.si, limits, [&](const double* x) { return check.clear(x[0], x[1]); });
  EXPECT_GT(path.getStateCount(), 1u);
  EXPECT_NEAR(p.pdef->getGoal()->as<ob::GoalRegion>()->distanceGoal(path.getState(path.getStateCount() - 1)),
              planner->lastStatistics().bestGoalDistance, 1e-9);
}

TEST_F(KinodynamicAStarTest, UnreachableGoalGivesApproximatePathWithItsOwnEndVelocity) {
  OccupancyGrid g = emptyGrid(10.0, 8.0);
  fillRect(g, 6.0, 2.0, 9.0, 2.3);  // a closed box around the goal
  fillRect(g, 6.0, 5.7, 9.0, 6.0);
  fillRect(g, 6.0, 2.0, 6.3, 6.0);
  fillRect(g, 8.7, 2.0, 9.0, 6.0);
  Limits limits{0.75, 0.75, 1.0};
  auto p = makeProblem2D(makeCostmap(g), limits, 0.2);
  setStartGoal(p, 1.0, 4.0, 7.5, 4.0);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(2.0);
  planner->setResolution(0.2);
  const auto status = planner->solve(ompl::base::timedPlannerTerminationCondition(60.0));
  EXPECT_EQ(status, ompl::base::PlannerStatus::APPROXIMATE_SOLUTION);
  EXPECT_EQ(planner->lastTermination(), SearchTermination::OpenListExhausted);
  const auto& path = solutionPath(p);
  DiscValidityChecker check(nullptr, p.map, 0.2);
  // Continuity in expectPathFeasible catches an end velocity taken from elsewhere.
  expectPathFeasible(path, *p.si, limits, [&](const double* x) { return check.clear(x[0], x[1]); });
  const double* end = path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>()->values;
  EXPECT_LT(end[0], 6.3);  // outside the box, close to it
  EXPECT_GT(end[0], 5.0);
}

TEST_F(KinodynamicAStarTest, InvalidStartAndGoalAreReported) {
  OccupancyGrid g = emptyGrid(10.0, 8.0);
  fillRect(g, 4.0, 3.0, 6.0, 5.0);
  Limits limits;
  auto p = makeProblem2D(makeCostmap(g), limits, 0.2);
  setStartGoal(p, 5.0, 4.0, 8.0, 4.0);
  auto planner = makePlanner(p);
  EXPECT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(1.0)), ompl::base::PlannerStatus::INVALID_START);
  EXPECT_EQ(planner->lastTermination(), SearchTermination::InvalidStart);
  setStartGoal(p, 1.0, 4.0, 5.0, 4.0);
  planner->clear();
  EXPECT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(1.0)), ompl::base::PlannerStatus::INVALID_GOAL);
  EXPECT_EQ(planner->lastTermination(), SearchTermination::InvalidGoal);
  // Outside the map counts as invalid, not free.
  setStartGoal(p, 1.0, 4.0, 12.0, 4.0);
  planner->clear();
  EXPECT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(1.0)), ompl::base::PlannerStatus::INVALID_GOAL);
}

TEST_F(KinodynamicAStarTest, MovingStartKeepsTheStartAcceleration) {
  Limits limits{0.75, 0.75, 1.0};
  auto map = makeCostmap(clutteredGrid());
  DiscValidityChecker check(nullptr, map, 0.25);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> vel(-0.5, 0.5), acc(-1.0, 1.0);
  for (int trial = 0; trial < 8; ++trial) {
    auto p = makeProblem2D(map, limits, 0.25, 1.0, 0.5);
    const double vx = vel(rng), vy = vel(rng);
    setStartGoal(p, 2.0, 4.0, 8.0, 10.0, 0.1, vx, vy);
    auto planner = makePlanner(p);
    planner->setLambdaHeuristic(1.5);
    const std::vector<double> a0 = {acc(rng), acc(rng)};
    planner->setStartAcceleration(a0);
    ASSERT_TRUE(planner->solve(ompl::base::timedPlannerTerminationCondition(20.0)));
    const auto& path = solutionPath(p);
    ASSERT_GE(path.getControlCount(), 1u);
    const double* u = path.getControl(0)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const double step = 1.0 / planner->getMu();  // lattice step = default jump bound
    for (int i = 0; i < 2; ++i) EXPECT_LE(std::fabs(u[i] - a0[i]), step + 1e-9) << "trial " << trial << " axis " << i;
    expectPathFeasible(path, *p.si, limits, [&](const double* x) { return check.clear(x[0], x[1]); });
  }
  // With a zero jump bound the first control is exactly the start acceleration.
  auto p = makeProblem2D(map, limits, 0.25);
  setStartGoal(p, 2.0, 4.0, 8.0, 10.0, 0.1, 0.4, 0.1);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(1.5);
  planner->setStartAcceleration({0.2, 0.3});
  planner->setMaxStartAccelerationJump(0.0);
  ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(20.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const double* u = solutionPath(p).getControl(0)->as<oc::RealVectorControlSpace::ControlType>()->values;
  EXPECT_DOUBLE_EQ(u[0], 0.2);
  EXPECT_DOUBLE_EQ(u[1], 0.3);
}

TEST_F(KinodynamicAStarTest, StartSlightlyAboveTheSpeedLimitStillPlans) {
  Limits limits{0.75, 0.75, 1.0};
  auto p = makeProblem2D(makeCostmap(emptyGrid(12.0, 8.0)), limits, 0.2);
  setStartGoal(p, 2.0, 4.0, 10.0, 4.0, 0.1, 0.78, 0.0);  // 4 % over
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(1.5);
  ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(20.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  DiscValidityChecker check(nullptr, p.map, 0.2);
  // Only the first control may start above the limit, and it must slow down.
  expectPathFeasible(solutionPath(p), *p.si, limits, [&](const double* x) { return check.clear(x[0], x[1]); }, 0.031);
}

TEST_F(KinodynamicAStarTest, ExpandsInNonDecreasingFWithDecreaseKeys) {
  // Consistent heuristic (lambda = 1): A* takes nodes off the open list in non-decreasing f. A heap
  // whose entries were overwritten in place (the reference's fault) breaks this order.
  Limits limits{0.75, 0.75, 1.0};
  auto p = makeProblem2D(makeCostmap(clutteredGrid()), limits, 0.25, 1.0, 1.0);
  setStartGoal(p, 2.0, 2.0, 8.0, 2.0);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(1.0);
  planner->setResolution(0.25);
  planner->setShotDistance(0.0);
  std::vector<double> fs;
  planner->setExpansionCallback([&](const double*, double, double f) { fs.push_back(f); });
  ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(60.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_GT(fs.size(), 100u);
  EXPECT_GT(planner->lastStatistics().decreaseKeys, 10u);
  for (std::size_t i = 1; i < fs.size(); ++i) ASSERT_GE(fs[i], fs[i - 1] - 1e-9 * fs[i]) << "expansion " << i;
}

TEST_F(KinodynamicAStarTest, PlannerDataHoldsTheTreeAndClearAllowsASecondRun) {
  Limits limits{0.75, 0.75, 1.0};
  auto p = makeProblem2D(makeCostmap(clutteredGrid()), limits, 0.25);
  setStartGoal(p, 2.0, 2.0, 8.0, 6.0);
  auto planner = makePlanner(p);
  planner->setLambdaHeuristic(2.0);
  ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(20.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const double firstCost = planner->lastStatistics().solutionCost;
  ompl::control::PlannerData data(p.si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.numStartVertices(), 1u);
  EXPECT_GE(data.numGoalVertices(), 1u);
  EXPECT_GE(data.numVertices(), planner->lastStatistics().generated);
  EXPECT_EQ(data.numEdges() + 1, data.numVertices());  // a tree
  EXPECT_EQ(data.properties.at("expansions INTEGER"), std::to_string(planner->lastStatistics().expansions));
  // Edges carry controls and durations.
  std::vector<unsigned int> out;
  data.getEdges(data.getStartIndex(0), out);
  ASSERT_FALSE(out.empty());
  const auto& edge = static_cast<const ompl::control::PlannerDataEdgeControl&>(data.getEdge(data.getStartIndex(0), out[0]));
  EXPECT_GT(edge.getDuration(), 0.0);

  planner->clear();
  p.pdef->clearSolutionPaths();
  ASSERT_EQ(planner->solve(ompl::base::timedPlannerTerminationCondition(20.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(planner->lastStatistics().solutionCost, firstCost);  // deterministic
}

TEST_F(KinodynamicAStarTest, ParametersAreDeclaredAndChecked) {
  Limits limits;
  auto p = makeProblem2D(makeCostmap(emptyGrid(5.0, 5.0)), limits, 0.1);
  KinodynamicAStar planner(p.si);
  for (const char* name : {"tau", "mu", "rho", "rho_c", "lambda_heuristic", "resolution", "velocity_resolution",
                           "max_expansions", "shot_distance", "goal_tolerance", "collision_resolution", "max_speed",
                           "max_start_acceleration_jump"})
    EXPECT_TRUE(planner.params().hasParam(name)) << name;
  EXPECT_TRUE(planner.params().setParam("tau", "0.3"));
  EXPECT_DOUBLE_EQ(planner.getTau(), 0.3);
  EXPECT_TRUE(planner.params().setParam("mu", "3"));
  EXPECT_EQ(planner.getMu(), 3u);
  EXPECT_THROW(planner.setTau(0.0), std::invalid_argument);
  EXPECT_THROW(planner.setResolution(-1.0), std::invalid_argument);
  EXPECT_THROW(planner.setMu(0), std::invalid_argument);
}

// ---- A user's own 3-D problem: own validity checker and propagator (the generic path). ----

/// Spheres to avoid inside a 10 m cube.
class SpheresChecker : public ob::StateValidityChecker {
public:
  explicit SpheresChecker(const oc::SpaceInformationPtr& si) : ob::StateValidityChecker(si) {}
  bool isValid(const ob::State* s) const override { return free(s->as<ob::RealVectorStateSpace::StateType>()->values); }
  static bool free(const double* x) {
    const double spheres[][4] = {{5.0, 5.0, 5.0, 2.0}, {2.5, 7.0, 3.0, 1.2}, {7.5, 3.0, 6.0, 1.5}};
    for (const auto& s : spheres)
      if (std::pow(x[0] - s[0], 2) + std::pow(x[1] - s[1], 2) + std::pow(x[2] - s[2], 2) < s[3] * s[3]) return false;
    return true;
  }
};

/// The user's propagator: a double integrator by 4 RK4 sub-steps (exact for this linear system,
/// but not kinonav's class, so the planner must use the generic propagate path).
class UserPropagator : public oc::StatePropagator {
public:
  explicit UserPropagator(const oc::SpaceInformationPtr& si) : oc::StatePropagator(si) {}
  void propagate(const ob::State* from, const oc::Control* c, double duration, ob::State* to) const override {
    const double* x = from->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* y = to->as<ob::RealVectorStateSpace::StateType>()->values;
    double s[6];
    std::copy(x, x + 6, s);
    const double h = duration / 4;
    for (int step = 0; step < 4; ++step)
      for (int i = 0; i < 3; ++i) {
        // RK4 on p' = v, v' = u with constant u reduces to this exact update.
        s[i] += h * (s[3 + i] + 0.5 * h * u[i]);
        s[3 + i] += h * u[i];
      }
    std::copy(s, s + 6, y);
    ++calls;
  }
  mutable std::size_t calls = 0;
};

TEST_F(KinodynamicAStarTest, WorksWithAUsersOwn3DSpaceCheckerAndPropagator) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds b(6);
  for (int i = 0; i < 3; ++i) {
    b.setLow(i, 0.0);
    b.setHigh(i, 10.0);
    b.setLow(3 + i, -1.5);
    b.setHigh(3 + i, 1.5);
  }
  space->setBounds(b);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 3);
  ob::RealVectorBounds cb(3);
  cb.setLow(-1.0);
  cb.setHigh(1.0);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  auto propagator = std::make_shared<UserPropagator>(si);
  si->setStatePropagator(propagator);
  si->setStateValidityChecker(std::make_shared<SpheresChecker>(si));
  si->setPropagationStepSize(0.1);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::RealVectorStateSpace> start(si), goal(si);
  for (int i = 0; i < 6; ++i) start[i] = goal[i] = 0.0;
  start[0] = 1.0; start[1] = 1.0; start[2] = 1.0;
  goal[0] = 9.0; goal[1] = 9.0; goal[2] = 9.0;
  pdef->setStartAndGoalStates(start, goal, 0.3);  // OMPL's own GoalState; no objective set
  KinodynamicAStar planner(si);
  planner.setProblemDefinition(pdef);
  planner.setResolution(0.5);
  planner.setTau(0.6);
  planner.setMu(1);
  planner.setLambdaHeuristic(1.5);
  planner.setCollisionResolution(0.1);
  planner.setup();
  ASSERT_EQ(planner.solve(ompl::base::timedPlannerTerminationCondition(60.0)), ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_GT(propagator->calls, 0u);
  const auto& path = *pdef->getSolutionPath()->as<oc::PathControl>();
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  Limits limits{1.5, 0.0, 1.0};
  expectPathFeasible(path, *si, limits, [](const double* x) { return SpheresChecker::free(x); });
  // Without a KinodynamicObjective the cost is effort + rho T.
  EXPECT_NEAR(planner.lastStatistics().solutionCost, controlEffort(path) + planner.getRho() * path.length(), 1e-9);
}

}  // namespace
}  // namespace kinonav::test
