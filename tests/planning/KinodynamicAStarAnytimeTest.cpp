// The anytime (ARA*-style) iterations of Kinodynamic A*: the first solution is the one-shot
// search's, the later ones are cheaper and valid, and the last one is the lambda = 1 optimum where
// the search graph is exact (one lattice state per cell).

#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/SearchCorridor.h"

#include "KinodynamicTestSupport.h"
#include "TestSupport.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/TrajectoryConversion.h"
#include "kinonav/robot/RobotModel.h"
#include "SmallGrids.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <array>
#include <limits>
#include <random>
#include <stdexcept>

namespace kinonav::test {
namespace {

OccupancyGrid gridWithBlocks(double w, double h, const std::vector<std::array<double, 4>>& blocks) {
  OccupancyGrid g = freeGrid(w, h);
  for (const auto& b : blocks) occupyRect(g, b[0], b[1], b[2], b[3]);
  return g;
}

/// kinonav's own problem as `kinonav plan` builds it on a 12 m x 8 m map with two walls.
ControlSetup twoWallProblem(const RobotModel& robot, PlanningModel model) {
  const auto map = std::make_shared<Costmap>(
      gridWithBlocks(12.0, 8.0, {{{4.0, 0.0, 4.5, 5.0}}, {{7.5, 3.0, 8.0, 8.0}}}), robot, CostmapParams{});
  ControlSetupParams params;
  params.model = model;
  return makeControlSetup(map, robot, params);
}

/// The omni query across twoWallProblem's map: (1.5, 1.5, yaw 0) to (10.5, 6.5, yaw pi / 2).
ControlQuery twoWallOmniQuery() {
  ControlQuery q;
  q.start_x = 1.5, q.start_y = 1.5, q.start_yaw = 0.0;
  q.goal_x = 10.5, q.goal_y = 6.5, q.goal_yaw = M_PI / 2;
  return q;
}

struct SolveRun {
  ob::PlannerStatus status;
  double cost = 0.0;
  std::size_t expansions = 0;
  std::vector<AnytimeSolution> solutions;
};

/// One solve of \p p with lambda, anytime and the cells of \p configure.
template <typename Configure>
SolveRun solveWith(Problem2D& p, double lambda, bool anytime, const Configure& configure, double seconds = 30.0) {
  p.pdef->clearSolutionPaths();
  KinodynamicAStar planner(p.si);
  planner.setProblemDefinition(p.pdef);
  planner.setCollisionResolution(p.map->resolution());
  planner.setLambdaHeuristic(lambda);
  planner.setAnytime(anytime);
  // The first round at lambda itself (0 = lambda_heuristic), not at the default initial lambda 6,
  // so that it is the one-shot search at lambda; configure may set another.
  planner.setAnytimeInitialLambda(0.0);
  planner.setMaxExpansions(2000000);
  configure(planner);
  planner.setup();
  SolveRun r;
  r.status = planner.solve(ob::timedPlannerTerminationCondition(seconds));
  r.cost = planner.lastStatistics().solutionCost;
  r.expansions = planner.lastStatistics().expansions;
  r.solutions = planner.lastSolutions();
  return r;
}

/// Every solution the problem definition holds is collision-free and within the limits.
void expectEverySolutionValid(const Problem2D& p, std::size_t expected) {
  const auto solutions = p.pdef->getSolutions();
  ASSERT_EQ(solutions.size(), expected);
  for (const auto& s : solutions) {
    EXPECT_FALSE(s.approximate_);
    const auto& path = *s.path_->as<oc::PathControl>();
    const auto* checker = static_cast<const DiscValidityChecker*>(p.si->getStateValidityChecker().get());
    expectPathFeasible(path, *p.si, p.limits, [checker](const double* x) { return checker->discClear(x[0], x[1]); });
    EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  }
}

/// The problem definition holds \p expected solutions, each ending in the goal; \p check sees each
/// one's trajectory every 0.05 s.
template <typename Check>
void expectEverySolutionEndsInTheGoal(const ob::ProblemDefinitionPtr& pdef, std::size_t expected, const Check& check) {
  ASSERT_EQ(pdef->getSolutions().size(), expected);
  for (const auto& s : pdef->getSolutions()) {
    const auto& path = *s.path_->as<oc::PathControl>();
    EXPECT_TRUE(pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
    const Trajectory t = toTrajectory(path, 0.05);
    for (const TrajectorySample& q : t.samples()) check(q);
  }
}

/// Costs strictly decreasing, expansions non-decreasing, and lambda never rising from one global
/// round's solution to the next (corridor rounds run at their own lambda in between).
void expectStrictlyDecreasing(const std::vector<AnytimeSolution>& solutions) {
  double lastGlobalLambda = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < solutions.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(solutions[k].cost, solutions[k - 1].cost) << "solution " << k;
      EXPECT_GE(solutions[k].expansions, solutions[k - 1].expansions);
    }
    if (!solutions[k].corridor) {
      EXPECT_LE(solutions[k].lambda, lastGlobalLambda);
      lastGlobalLambda = solutions[k].lambda;
    }
  }
}

class KinodynamicAStarAnytimeTest : public ::testing::Test {
protected:
  void SetUp() override { ompl::msg::setLogLevel(std::getenv("KA_DEBUG") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN); }
};

// Positions p0 + k tau^2 / 2 and velocities l tau (acceleration steps of 1, tau = 0.5): with cells
// of exactly that size around the start, every cell holds one lattice state, so the search graph
// does not depend on the order of arrivals and ARA* at lambda = 1 must end at the A* optimum.
constexpr double kLatticeCell = 0.125;
constexpr double kLatticeVelocityCell = 0.5;
const auto latticeCells = [](KinodynamicAStar& planner) {
  planner.setTau(0.5);
  planner.setMu(1);
  planner.setResolution(kLatticeCell);
  planner.setVelocityResolution(kLatticeVelocityCell);
};

/// The 8 m x 6 m map of the lattice tests with its two blocks.
auto twoBlockMap() { return makeCostmap(gridWithBlocks(8.0, 6.0, {{{3.0, 1.0, 3.6, 4.5}}, {{5.2, 2.5, 5.8, 6.0}}}), 0.3); }

/// A random start and goal at lattice cell centres of the 8 m x 6 m map, both clear and at least
/// 2 m apart, set on \p p (at rest, goal within 0.1 m and 0.1 m/s); false when the draw is not.
bool setLatticeQuery(Problem2D& p, std::mt19937& rng) {
  std::uniform_int_distribution<int> cellX(4, 58), cellY(4, 42);
  const double sx = (cellX(rng) + 0.5) * kLatticeCell, sy = (cellY(rng) + 0.5) * kLatticeCell;
  const double gx = (cellX(rng) + 0.5) * kLatticeCell, gy = (cellY(rng) + 0.5) * kLatticeCell;
  const auto* checker = static_cast<const DiscValidityChecker*>(p.si->getStateValidityChecker().get());
  if (!checker->clear(sx, sy) || !checker->clear(gx, gy) || std::hypot(gx - sx, gy - sy) < 2.0) return false;
  setStartGoal(p, sx, sy, gx, gy, 0.1, 0.0, 0.0, 0.1);
  return true;
}

TEST_F(KinodynamicAStarAnytimeTest, OnAnExactLatticeTheLastSolutionIsTheLambdaOneOptimum) {
  std::mt19937 rng(5);
  const auto map = twoBlockMap();
  int compared = 0, improved = 0;
  for (int query = 0; query < 12; ++query) {
    Problem2D p = makeProblem2D(map, Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0);
    if (!setLatticeQuery(p, rng)) continue;
    const SolveRun optimum = solveWith(p, 1.0, false, latticeCells);
    if (optimum.status != ob::PlannerStatus::EXACT_SOLUTION) continue;  // unreachable from the lattice
    const SolveRun oneShot = solveWith(p, 3.0, false, latticeCells);
    const SolveRun anytime = solveWith(p, 3.0, true, latticeCells);
    ASSERT_EQ(anytime.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(anytime.solutions.empty());
    // The first solution is the one-shot search's, found after as many expansions.
    EXPECT_EQ(anytime.solutions.front().cost, oneShot.cost);
    EXPECT_EQ(anytime.solutions.front().expansions, oneShot.expansions);
    expectStrictlyDecreasing(anytime.solutions);
    expectEverySolutionValid(p, anytime.solutions.size());
    // The budget allowed every iteration: the last is the lambda = 1 optimum.
    EXPECT_NEAR(anytime.cost, optimum.cost, 1e-9 * optimum.cost) << "query " << query;
    EXPECT_EQ(anytime.solutions.back().cost, anytime.cost);
    ++compared;
    if (anytime.solutions.size() > 1) ++improved;
  }
  EXPECT_GE(compared, 5);
  EXPECT_GE(improved, 3);  // lambda 3 is not already optimal on most of them
}

TEST_F(KinodynamicAStarAnytimeTest, AnInitialLambdaStartsWithThatOneShotSolutionAndStillEndsAtTheOptimum) {
  // anytime_initial_lambda = 6: the first iteration is the one-shot lambda = 6 search (on some
  // queries fewer expansions than lambda 3's), then anytime_second_lambda = 1.4, 1.35, ... 1 on the
  // same nodes.
  std::mt19937 rng(9);
  const auto map = twoBlockMap();
  const auto startHigh = [](KinodynamicAStar& planner) {
    latticeCells(planner);
    planner.setAnytimeInitialLambda(6.0);
  };
  int compared = 0, fewer = 0;
  for (int query = 0; query < 12; ++query) {
    Problem2D p = makeProblem2D(map, Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0);
    if (!setLatticeQuery(p, rng)) continue;
    EXPECT_EQ(KinodynamicAStar(p.si).getAnytimeInitialLambda(), 6.0);  // the default
    const SolveRun optimum = solveWith(p, 1.0, false, latticeCells);
    if (optimum.status != ob::PlannerStatus::EXACT_SOLUTION) continue;
    const SolveRun oneShot6 = solveWith(p, 6.0, false, latticeCells);
    const SolveRun oneShot3 = solveWith(p, 3.0, false, latticeCells);
    // The initial lambda applies to the anytime search only.
    const SolveRun ignored = solveWith(p, 3.0, false, startHigh);
    EXPECT_EQ(ignored.expansions, oneShot3.expansions);
    EXPECT_EQ(ignored.cost, oneShot3.cost);
    const SolveRun anytime = solveWith(p, 3.0, true, startHigh);
    ASSERT_EQ(anytime.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(anytime.solutions.empty());
    EXPECT_EQ(anytime.solutions.front().lambda, 6.0);
    EXPECT_EQ(anytime.solutions.front().cost, oneShot6.cost);
    EXPECT_EQ(anytime.solutions.front().expansions, oneShot6.expansions);
    expectStrictlyDecreasing(anytime.solutions);
    expectEverySolutionValid(p, anytime.solutions.size());
    EXPECT_NEAR(anytime.cost, optimum.cost, 1e-9 * optimum.cost) << "query " << query;
    ++compared;
    if (oneShot6.expansions < oneShot3.expansions) ++fewer;
  }
  EXPECT_GE(compared, 5);
  EXPECT_GE(fewer, 1);
}

/// \p run(p, query) for each of \p count random lattice queries (seed \p seed) on twoBlockMap()
/// that setLatticeQuery accepts.
template <typename Run>
void forEachLatticeQuery(unsigned seed, int count, const Run& run) {
  std::mt19937 rng(seed);
  const auto map = twoBlockMap();
  for (int query = 0; query < count; ++query) {
    Problem2D p = makeProblem2D(map, Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0);
    if (setLatticeQuery(p, rng)) run(p, query);
  }
}

/// An anytime planner on \p p with the lattice cells and a budget every round fits in.
void prepareLatticeAnytime(KinodynamicAStar& planner, Problem2D& p) {
  p.pdef->clearSolutionPaths();
  planner.setProblemDefinition(p.pdef);
  planner.setCollisionResolution(p.map->resolution());
  latticeCells(planner);
  planner.setAnytime(true);
  planner.setMaxExpansions(2000000);
}

TEST_F(KinodynamicAStarAnytimeTest, RoundsJumpToTheSecondLambdaThenStepDownEachWithinItsBound) {
  // The schedule: the first round at the initial lambda, the second at anytime_second_lambda (1.4
  // for the isotropic model, or lambda_heuristic when it is 0), then steps of anytime_lambda_step
  // (0.05) to 1. Each finished round is ARA*'s: its solution costs at most lambda times the optimum
  // (the heuristic is consistent on this exact lattice; 0.5 % for the goal tolerance's last stretch).
  std::mt19937 rng(5);
  const auto map = twoBlockMap();
  int compared = 0;
  for (int query = 0; query < 12; ++query) {
    Problem2D p = makeProblem2D(map, Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0);
    if (!setLatticeQuery(p, rng)) continue;
    const SolveRun optimum = solveWith(p, 1.0, false, latticeCells);
    if (optimum.status != ob::PlannerStatus::EXACT_SOLUTION) continue;
    for (const double second : {-1.0, 0.0, 2.0}) {
      KinodynamicAStar planner(p.si);
      prepareLatticeAnytime(planner, p);
      planner.setLambdaHeuristic(3.0);
      planner.setAnytimeInitialLambda(6.0);
      planner.setAnytimeCorridorRadius(0.0);  // the global rounds alone
      if (second >= 0.0) planner.setAnytimeSecondLambda(second);
      planner.setup();
      ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
      EXPECT_EQ(planner.getAnytimeSecondLambda(), second < 0.0 ? 1.4 : second);
      const auto& rounds = planner.lastRounds();
      ASSERT_GE(rounds.size(), 2u);
      EXPECT_EQ(rounds[0].lambda, 6.0);
      EXPECT_EQ(rounds[1].lambda, second < 0.0 ? 1.4 : second == 0.0 ? 3.0 : 2.0);
      std::size_t expansions = 0;
      for (std::size_t k = 0; k < rounds.size(); ++k) {
        const AnytimeRound& r = rounds[k];
        if (k >= 2) {
          EXPECT_NEAR(r.lambda, std::max(1.0, rounds[k - 1].lambda - 0.05), 1e-12) << "round " << k;
        }
        EXPECT_TRUE(r.finished) << "round " << k;  // the budget allows every round
        EXPECT_LE(r.reexpansions, r.expansions);
        if (k > 0) {
          EXPECT_EQ(r.startCost, rounds[k - 1].endCost);
        }
        EXPECT_LE(r.endCost, r.startCost);
        EXPECT_LE(r.endCost, r.lambda * optimum.cost * 1.005) << "round " << k << " at lambda " << r.lambda;
        expansions += r.expansions;
      }
      EXPECT_EQ(rounds.back().lambda, 1.0);
      EXPECT_EQ(expansions, planner.lastStatistics().expansions);
      EXPECT_EQ(rounds.back().endCost, planner.lastStatistics().solutionCost);
      EXPECT_NEAR(planner.lastStatistics().solutionCost, optimum.cost, 1e-9 * optimum.cost) << "query " << query;
    }
    ++compared;
  }
  EXPECT_GE(compared, 5);
  KinodynamicAStar planner(makeProblem2D(map, Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0).si);
  EXPECT_THROW(planner.setAnytimeSecondLambda(0.5), std::invalid_argument);
  EXPECT_THROW(planner.setAnytimeSecondLambda(-1.0), std::invalid_argument);
  EXPECT_TRUE(planner.params().setParam("anytime_second_lambda", "1.2"));
  EXPECT_EQ(planner.getAnytimeSecondLambda(), 1.2);
}

TEST_F(KinodynamicAStarAnytimeTest, WithTheDefaultCellsSolutionsImproveAndEndNearTheLambdaOneResult) {
  // Default cells: a cell's node is the cheapest arrival found so far, not the first one closed,
  // so the last solution can differ a little from the one-shot lambda = 1 search's (either way).
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> x(0.5, 7.5), y(0.5, 5.5);
  const auto map = makeCostmap(gridWithBlocks(8.0, 6.0, {{{3.0, 1.0, 3.6, 4.5}}, {{5.2, 2.5, 5.8, 6.0}}}), 0.6);
  const auto defaults = [](KinodynamicAStar& planner) { planner.setMaxSpeed(1.0); };
  int improved = 0, queries = 0;
  double worst = 0.0;
  while (queries < 8) {
    Problem2D p = makeProblem2D(map, Limits{1.0, 1.0, 1.0}, 0.2, 1.0, 1.0);
    const double sx = x(rng), sy = y(rng), gx = x(rng), gy = y(rng);
    const auto* checker = static_cast<const DiscValidityChecker*>(p.si->getStateValidityChecker().get());
    if (!checker->clear(sx, sy) || !checker->clear(gx, gy) || std::hypot(gx - sx, gy - sy) < 3.0) continue;
    ++queries;
    setStartGoal(p, sx, sy, gx, gy);
    const SolveRun oneShot = solveWith(p, 2.0, false, defaults);
    const SolveRun optimum = solveWith(p, 1.0, false, defaults);
    const SolveRun anytime = solveWith(p, 2.0, true, defaults);
    ASSERT_EQ(anytime.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(optimum.status, ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(anytime.solutions.front().cost, oneShot.cost);
    EXPECT_EQ(anytime.solutions.front().expansions, oneShot.expansions);
    expectStrictlyDecreasing(anytime.solutions);
    expectEverySolutionValid(p, anytime.solutions.size());
    if (anytime.solutions.size() > 1) ++improved;
    const double gap = std::fabs(anytime.cost - optimum.cost) / optimum.cost;
    worst = std::max(worst, gap);
    EXPECT_LT(gap, 0.02) << "one-shot lambda 2: " << oneShot.cost << ", lambda 1: " << optimum.cost
                         << ", anytime last: " << anytime.cost;
  }
  EXPECT_GE(improved, 4);
  RecordProperty("worst_gap_to_lambda_1", std::to_string(worst));
}

TEST_F(KinodynamicAStarAnytimeTest, TheLatticeGaugeAndFinerGridsKeepTheIsotropicOptimum) {
  // kinonav's isotropic problem (its checker feeds the obstacle-aware heuristic): the anytime
  // search with the velocity gauge (on by default in anytime mode) and heuristic grids of 0.1 m
  // from the second iteration ends at the cost of the plain lambda = 1 search, with fewer
  // expansions for lambda = 1 than that search needs.
  const RobotModel robot = RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml"));
  const ControlSetup setup = twoWallProblem(robot, PlanningModel::Isotropic);
  ControlQuery q;
  q.start_x = 1.5, q.start_y = 1.5, q.goal_x = 10.5, q.goal_y = 6.5;
  setup.setQuery(q);
  const auto pdef = setup.simple->getProblemDefinition();
  const auto run = [&](bool anytime, double lambda, int gauge, double resolution) {
    auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
    planner->setAnytime(anytime);
    planner->setLambdaHeuristic(lambda);
    planner->setVelocityGaugeHeuristic(gauge);
    planner->setAnytimeHeuristicResolution(resolution);
    planner->setAnytimeInitialLambda(0.0);  // the first round at lambda, as the one-shot twin
    planner->setMaxExpansions(2000000);
    planner->setProblemDefinition(pdef);
    pdef->clearSolutionPaths();
    EXPECT_EQ(planner->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
    return planner;
  };
  const auto plain = run(false, 1.0, 0, 0.0);
  const auto gauged = run(false, 1.0, 1, 0.0);
  EXPECT_LT(gauged->lastStatistics().expansions, plain->lastStatistics().expansions);
  EXPECT_NEAR(gauged->lastStatistics().solutionCost, plain->lastStatistics().solutionCost,
              0.005 * plain->lastStatistics().solutionCost);
  const auto oneShot = run(false, 2.0, 1, 0.0);
  const auto anytime = run(true, 2.0, -1, 0.1);
  const auto& solutions = anytime->lastSolutions();
  ASSERT_GE(solutions.size(), 2u);
  // The first iteration is the one-shot search with the same heuristic.
  EXPECT_EQ(solutions.front().cost, oneShot->lastStatistics().solutionCost);
  EXPECT_EQ(solutions.front().expansions, oneShot->lastStatistics().expansions);
  expectStrictlyDecreasing(solutions);
  EXPECT_EQ(anytime->lastStatistics().finalLambda, 1.0);
  EXPECT_NEAR(solutions.back().cost, plain->lastStatistics().solutionCost, 0.005 * plain->lastStatistics().solutionCost);
  // Every reported path ends in the goal, and its trajectory every 0.05 s is valid for the
  // problem's checker and within the speed bound (1 %).
  const auto si = setup.simple->getSpaceInformation();
  ob::ScopedState<> state(si);
  expectEverySolutionEndsInTheGoal(pdef, solutions.size(), [&](const TrajectorySample& p) {
    const double values[4] = {p.x, p.y, 0.0, 0.0};  // the checker at rest: the planner owns the speeds
    for (int i = 0; i < 4; ++i) state[i] = values[i];
    ASSERT_TRUE(si->isValid(state.get())) << "t " << p.t << " at " << p.x << ", " << p.y;
    ASSERT_LE(std::hypot(p.vx, p.vy), 1.01 * robot.max_vel_x) << "t " << p.t;
  });
}

TEST_F(KinodynamicAStarAnytimeTest, TheOmniModelImprovesToo) {
  // The omni problem as kinonav plan builds it (body-frame limits of jueying_mini), lambda 3 -> 1.
  const RobotModel robot = RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml"));
  const ControlSetup setup = twoWallProblem(robot, PlanningModel::Omni);
  setup.setQuery(twoWallOmniQuery());
  const auto pdef = setup.simple->getProblemDefinition();
  std::vector<double> costs;
  std::size_t firstExpansions[2] = {0, 0};
  for (bool anytime : {false, true}) {
    auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
    planner->setAnytime(anytime);
    planner->setAnytimeInitialLambda(0.0);  // the first round at lambda_heuristic (3), as the one-shot search
    planner->setMaxExpansions(400000);
    planner->setProblemDefinition(pdef);
    pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(planner->omniModel());
    const auto& solutions = planner->lastSolutions();
    ASSERT_FALSE(solutions.empty());
    firstExpansions[anytime] = solutions.front().expansions;
    costs.push_back(solutions.front().cost);
    // Shots are dropped by their cost only once there is an incumbent (the rounds after the first).
    if (!anytime) {
      EXPECT_EQ(planner->lastStatistics().shotsOverBudget, 0u);
      continue;
    }
    EXPECT_GT(planner->lastStatistics().shotsOverBudget, 0u);
    ASSERT_GE(solutions.size(), 2u);
    expectStrictlyDecreasing(solutions);
    // Every reported path ends in the goal, and its trajectory every 0.05 s is valid for the
    // problem's checker and within the body-frame limits (1 %).
    const auto si = setup.simple->getSpaceInformation();
    ob::ScopedState<> state(si);
    expectEverySolutionEndsInTheGoal(pdef, solutions.size(), [&](const TrajectorySample& q) {
      // The checker at rest: the planner owns the velocity limits (checked below, as in the omni tests).
      const double values[6] = {q.x, q.y, q.yaw, 0.0, 0.0, 0.0};
      for (int i = 0; i < 6; ++i) state[i] = values[i];
      ASSERT_TRUE(si->isValid(state.get())) << "t " << q.t << " at " << q.x << ", " << q.y;
      const double bx = std::cos(q.yaw) * q.vx + std::sin(q.yaw) * q.vy;
      const double by = -std::sin(q.yaw) * q.vx + std::cos(q.yaw) * q.vy;
      ASSERT_LE(bx, 1.01 * robot.max_vel_x) << "t " << q.t;
      ASSERT_LE(-bx, 1.01 * robot.max_vel_x_backwards + 1e-6) << "t " << q.t;
      ASSERT_LE(std::fabs(by), 1.01 * robot.max_vel_y) << "t " << q.t;
      ASSERT_LE(std::fabs(q.wz), 1.01 * robot.max_vel_theta) << "t " << q.t;
    });
  }
  EXPECT_EQ(costs[0], costs[1]);  // the first anytime solution is the one-shot's
  EXPECT_EQ(firstExpansions[0], firstExpansions[1]);
}

/// The planar positions of each solution an anytime solve reports (the intermediate solution callback).
struct ReportedPaths {
  std::vector<std::vector<double>> xy;
  std::vector<double> costs;
  void attach(const ob::ProblemDefinitionPtr& pdef) {
    pdef->setIntermediateSolutionCallback(
        [this](const ob::Planner*, const std::vector<const ob::State*>& states, const ob::Cost cost) {
          std::vector<double> points;
          for (const ob::State* s : states) {
            const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            points.push_back(v[0]);
            points.push_back(v[1]);
          }
          xy.push_back(std::move(points));
          costs.push_back(cost.value());
        });
  }
};

/// expectStrictlyDecreasing, and every corridor round's solutions lie in the corridor (radius, the
/// planner's cell size, the position bounds) around the incumbent the round began with. Returns how
/// many solutions came from corridor rounds.
std::size_t expectCorridorSolutionsInTheirCorridors(const KinodynamicAStar& planner, const ReportedPaths& paths,
                                                    const ob::RealVectorBounds& bounds) {
  const auto& solutions = planner.lastSolutions();
  EXPECT_EQ(paths.costs.size(), solutions.size());
  if (paths.costs.size() != solutions.size()) return 0;
  expectStrictlyDecreasing(solutions);
  for (std::size_t k = 0; k < solutions.size(); ++k) EXPECT_EQ(paths.costs[k], solutions[k].cost);
  std::size_t inCorridors = 0;
  for (const AnytimeRound& r : planner.lastRounds()) {
    if (!r.corridor) continue;
    EXPECT_EQ(r.lambda, planner.getAnytimeCorridorLambda());
    // The incumbent the round began with, and the solutions the round reported (cheaper, down to its end cost).
    const auto incumbent = std::find(paths.costs.begin(), paths.costs.end(), r.startCost);
    EXPECT_NE(incumbent, paths.costs.end());
    if (incumbent == paths.costs.end()) continue;
    SearchCorridor corridor;
    corridor.build(paths.xy[incumbent - paths.costs.begin()], planner.getAnytimeCorridorRadius(), planner.getResolution(),
                   bounds.low[0], bounds.low[1], bounds.high[0], bounds.high[1]);
    for (std::size_t k = 0; k < solutions.size(); ++k) {
      if (!(solutions[k].cost < r.startCost && solutions[k].cost >= r.endCost)) continue;
      EXPECT_TRUE(solutions[k].corridor) << "solution " << k;
      ++inCorridors;
      for (std::size_t i = 0; i + 1 < paths.xy[k].size(); i += 2)
        EXPECT_TRUE(corridor.contains(paths.xy[k][i], paths.xy[k][i + 1]))
            << "solution " << k << " state " << i / 2 << " at " << paths.xy[k][i] << ", " << paths.xy[k][i + 1];
    }
  }
  return inCorridors;
}

/// forEachLatticeQuery's queries that the one-shot lambda = 1 search solves, each solved by an
/// anytime planner with corridor rounds of 0.5 m at lambda 1 and what \p configure sets:
/// run(p, query, planner, the lambda = 1 optimum).
template <typename Configure, typename Run>
void forEachCorridorQuery(unsigned seed, int count, const Configure& configure, const Run& run) {
  forEachLatticeQuery(seed, count, [&](Problem2D& p, int query) {
    const SolveRun optimum = solveWith(p, 1.0, false, latticeCells);
    if (optimum.status != ob::PlannerStatus::EXACT_SOLUTION) return;
    KinodynamicAStar planner(p.si);
    prepareLatticeAnytime(planner, p);
    planner.setAnytimeCorridorRadius(0.5);
    planner.setAnytimeCorridorLambda(1.0);
    configure(planner, p);
    planner.setup();
    ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    run(p, query, planner, optimum.cost);
  });
}

TEST_F(KinodynamicAStarAnytimeTest, CorridorRoundsImproveWithinTheirCorridorsAndEverySolutionIsValid) {
  // Isotropic lattice problems: corridor rounds of 0.5 m at lambda 1 after the first solution and
  // after each round that lowered the cost (at 1.5 the heuristic, tight here, leaves them nothing to do); every reported path is valid, the corridor rounds'
  // ones lie in their corridors, and the global rounds still end at the lambda = 1 optimum.
  int compared = 0;
  std::size_t corridorSolutions = 0;
  ReportedPaths paths;
  const auto attach = [&](KinodynamicAStar&, Problem2D& p) {
    paths = ReportedPaths{};
    paths.attach(p.pdef);
  };
  forEachCorridorQuery(11, 12, attach, [&](Problem2D& p, int query, KinodynamicAStar& planner, double optimum) {
    corridorSolutions += expectCorridorSolutionsInTheirCorridors(
        planner, paths, p.si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds());
    expectEverySolutionValid(p, planner.lastSolutions().size());
    ASSERT_GE(planner.lastRounds().size(), 2u);
    EXPECT_TRUE(planner.lastRounds()[1].corridor);
    EXPECT_FALSE(planner.lastRounds().back().corridor);
    EXPECT_EQ(planner.lastRounds().back().lambda, 1.0);
    EXPECT_NEAR(planner.lastStatistics().solutionCost, optimum, 1e-9 * optimum) << "query " << query;
    ++compared;
  });
  EXPECT_GE(compared, 5);
  EXPECT_GT(corridorSolutions, 0u);  // the corridor rounds did improve

  KinodynamicAStar planner(makeProblem2D(twoBlockMap(), Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0).si);
  EXPECT_THROW(planner.setAnytimeCorridorRadius(-0.5), std::invalid_argument);
  EXPECT_THROW(planner.setAnytimeCorridorLambda(0.9), std::invalid_argument);
  EXPECT_TRUE(planner.params().setParam("anytime_corridor_radius", "1.5"));
  EXPECT_TRUE(planner.params().setParam("anytime_corridor_lambda", "1.25"));
  EXPECT_EQ(planner.getAnytimeCorridorRadius(), 1.5);
  EXPECT_EQ(planner.getAnytimeCorridorLambda(), 1.25);
}

TEST_F(KinodynamicAStarAnytimeTest, ACorridorRoundStopsAtItsExpansionCapAndTheGlobalRoundsGoOnToTheOptimum) {
  // Corridor rounds of 0.5 m at lambda 1 with a small cap (max(30, 2 x the expansions before the
  // round)): no corridor round expands more than its cap, a round that reaches it is followed by a
  // global round, and the global rounds still end at the lambda = 1 optimum with every solution valid.
  int compared = 0, capped = 0;
  const auto smallCap = [](KinodynamicAStar& planner, Problem2D&) {
    planner.setAnytimeCorridorExpansionFactor(2.0);
    planner.setAnytimeCorridorMinExpansions(30);
  };
  forEachCorridorQuery(11, 12, smallCap, [&](Problem2D& p, int query, KinodynamicAStar& planner, double optimum) {
    expectStrictlyDecreasing(planner.lastSolutions());
    expectEverySolutionValid(p, planner.lastSolutions().size());
    const auto& rounds = planner.lastRounds();
    std::size_t before = 0;  // the solve's expansions before each round
    for (std::size_t k = 0; k < rounds.size(); ++k) {
      const AnytimeRound& r = rounds[k];
      if (r.corridor) {
        const std::size_t cap = std::max<std::size_t>(30, 2 * before);
        EXPECT_EQ(planner.corridorExpansionCap(before), cap);
        EXPECT_LE(r.expansions, cap) << "query " << query << " round " << k;
        if (!r.finished && k + 1 < rounds.size()) {
          EXPECT_EQ(r.expansions, cap) << "query " << query << " round " << k;
          EXPECT_FALSE(rounds[k + 1].corridor) << "query " << query << " round " << k;
          ++capped;
        }
      }
      before += r.expansions;
    }
    EXPECT_EQ(before, planner.lastStatistics().expansions);
    EXPECT_EQ(rounds.back().lambda, 1.0);
    EXPECT_TRUE(rounds.back().finished);
    EXPECT_NEAR(planner.lastStatistics().solutionCost, optimum, 1e-9 * optimum) << "query " << query;
    ++compared;
  });
  EXPECT_GE(compared, 5);
  EXPECT_GT(capped, 0);  // the cap did stop corridor rounds

  KinodynamicAStar planner(makeProblem2D(twoBlockMap(), Limits{1.0, 0.0, 1.0}, 0.2, 1.0, 0.0).si);
  EXPECT_EQ(planner.getAnytimeCorridorExpansionFactor(), 20.0);
  EXPECT_EQ(planner.getAnytimeCorridorMinExpansions(), 2000u);
  EXPECT_EQ(planner.corridorExpansionCap(50), 2000u);
  EXPECT_EQ(planner.corridorExpansionCap(1000), 20000u);
  EXPECT_THROW(planner.setAnytimeCorridorExpansionFactor(-1.0), std::invalid_argument);
  EXPECT_TRUE(planner.params().setParam("anytime_corridor_expansion_factor", "0"));
  EXPECT_TRUE(planner.params().setParam("anytime_corridor_min_expansions", "500"));
  EXPECT_EQ(planner.getAnytimeCorridorMinExpansions(), 500u);
  EXPECT_EQ(planner.corridorExpansionCap(1000), std::numeric_limits<std::size_t>::max());  // 0: no cap
}

TEST_F(KinodynamicAStarAnytimeTest, ACorridorRoundCoveringTheMapIsTheGlobalRoundAtItsLambda) {
  // With a corridor larger than the map, the round after the first solution opens every node, so
  // it is the global round at the same lambda: same open list, expansions, solutions and cost.
  int compared = 0;
  forEachLatticeQuery(13, 16, [&](Problem2D& p, int query) {
    std::vector<AnytimeRound> rounds[2];
    std::vector<AnytimeSolution> solutions[2];
    for (int corridor = 0; corridor < 2; ++corridor) {
      KinodynamicAStar planner(p.si);
      prepareLatticeAnytime(planner, p);
      if (corridor != 0) {
        planner.setAnytimeCorridorRadius(100.0);
        planner.setAnytimeCorridorLambda(1.6);
      } else {
        planner.setAnytimeCorridorRadius(0.0);
        planner.setAnytimeSecondLambda(1.6);
      }
      planner.setup();
      ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
      rounds[corridor] = planner.lastRounds();
      solutions[corridor] = planner.lastSolutions();
    }
    ASSERT_GE(rounds[0].size(), 2u);
    ASSERT_GE(rounds[1].size(), 2u);
    EXPECT_FALSE(rounds[0][1].corridor);
    EXPECT_TRUE(rounds[1][1].corridor);
    for (const auto& r : rounds) EXPECT_EQ(r[1].lambda, 1.6);
    EXPECT_EQ(rounds[1][1].open, rounds[0][1].open) << "query " << query;
    EXPECT_EQ(rounds[1][1].expansions, rounds[0][1].expansions) << "query " << query;
    EXPECT_EQ(rounds[1][1].reexpansions, rounds[0][1].reexpansions) << "query " << query;
    EXPECT_EQ(rounds[1][1].endCost, rounds[0][1].endCost) << "query " << query;
    // The solutions of the first two rounds.
    const std::size_t through = rounds[0][0].expansions + rounds[0][1].expansions;
    std::vector<double> costs[2];
    for (int c = 0; c < 2; ++c)
      for (const AnytimeSolution& s : solutions[c])
        if (s.expansions <= through) costs[c].push_back(s.cost);
    EXPECT_EQ(costs[1], costs[0]) << "query " << query;
    ++compared;
  });
  EXPECT_GE(compared, 5);
}

TEST_F(KinodynamicAStarAnytimeTest, OmniCorridorRoundsImproveWithinTheirCorridors) {
  // The omni problem of TheOmniModelImprovesToo with corridor rounds of 1.5 m at lambda 1.75.
  const RobotModel robot = RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml"));
  const ControlSetup setup = twoWallProblem(robot, PlanningModel::Omni);
  setup.setQuery(twoWallOmniQuery());
  const auto pdef = setup.simple->getProblemDefinition();
  const auto si = setup.simple->getSpaceInformation();
  auto planner = std::make_shared<KinodynamicAStar>(si);
  planner->setAnytime(true);
  planner->setAnytimeCorridorRadius(1.5);
  planner->setAnytimeCorridorLambda(1.75);
  // Uncapped: with the default cap (2000 expansions here) the corridor rounds end before they improve.
  planner->setAnytimeCorridorExpansionFactor(0.0);
  planner->setMaxExpansions(60000);
  planner->setProblemDefinition(pdef);
  pdef->clearSolutionPaths();
  ReportedPaths paths;
  paths.attach(pdef);
  ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
  pdef->setIntermediateSolutionCallback(nullptr);
  ASSERT_TRUE(planner->omniModel());
  ASSERT_GE(planner->lastSolutions().size(), 2u);
  EXPECT_GT(expectCorridorSolutionsInTheirCorridors(*planner, paths,
                                                    si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds()),
            0u);
  ob::ScopedState<> state(si);
  expectEverySolutionEndsInTheGoal(pdef, planner->lastSolutions().size(), [&](const TrajectorySample& s) {
    const double values[6] = {s.x, s.y, s.yaw, 0.0, 0.0, 0.0};
    for (int i = 0; i < 6; ++i) state[i] = values[i];
    ASSERT_TRUE(si->isValid(state.get())) << "t " << s.t << " at " << s.x << ", " << s.y;
  });
}

}  // namespace
}  // namespace kinonav::test
