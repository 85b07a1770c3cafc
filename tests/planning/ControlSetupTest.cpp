#include "kinonav/planning/ControlSetup.h"

#include "BoxRobot.h"
#include "KinodynamicTestSupport.h"
#include "TestSupport.h"
#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/collision/ProblemContext.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/OmniGoal.h"
#include "kinonav/planning/OmniPropagator.h"
#include "SmallGrids.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdio>
#include <map>

namespace kinonav::test {
namespace {

RobotModel jueying() { return jueyingBox("test"); }

std::shared_ptr<const Costmap> roomCostmap() {
  OccupancyGrid g(200, 160, 0.05);  // 10 m x 8 m
  occupyCells(g, 96, 0, 104, 110);
  return std::make_shared<Costmap>(g, jueying(), CostmapParams{});
}

TEST(ControlSetup, BuildsThePapersFrontEndProblem) {
  auto setup = makeControlSetup(roomCostmap(), jueying(), {});
  const auto& si = setup.simple->getSpaceInformation();
  const auto& b = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  EXPECT_DOUBLE_EQ(b.low[0], 0.0);
  EXPECT_DOUBLE_EQ(b.high[0], 10.0);
  EXPECT_DOUBLE_EQ(b.high[1], 8.0);
  EXPECT_DOUBLE_EQ(b.low[2], -0.75);
  EXPECT_DOUBLE_EQ(b.high[3], 0.75);  // lateral velocity bound is the forward one (x, y plan only)
  const auto& cb = si->getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
  EXPECT_DOUBLE_EQ(cb.low[1], -1.0);
  EXPECT_DOUBLE_EQ(cb.high[0], 1.0);
  EXPECT_NE(dynamic_cast<const DoubleIntegratorPropagator*>(si->getStatePropagator().get()), nullptr);
  const auto* checker = dynamic_cast<const DoubleIntegratorValidityChecker*>(si->getStateValidityChecker().get());
  ASSERT_NE(checker, nullptr);
  EXPECT_DOUBLE_EQ(checker->options().max_speed, 0.75);
  EXPECT_NEAR(si->getStateValidityCheckingResolution() * si->getStateSpace()->getMaximumExtent(), 0.05, 1e-12);
  EXPECT_EQ(setup.simple->getProblemDefinition()->getOptimizationObjective(), setup.objective);
  EXPECT_DOUBLE_EQ(setup.objective->rhoC(), 5.0);  // the documented default
}

TEST(ControlSetup, BuildsTheOmniProblemFromTheRobotFilesBodyFrameLimits) {
  RobotModel r = jueying();
  r.max_vel_x_backwards = 0.1;
  r.max_vel_theta = 0.7;
  r.acc_lim_theta = 0.52;
  ControlSetupParams params;
  params.model = PlanningModel::Omni;
  auto setup = makeControlSetup(roomCostmap(), r, params);
  EXPECT_EQ(setup.model, PlanningModel::Omni);
  const auto& si = setup.simple->getSpaceInformation();
  ASSERT_EQ(si->getStateDimension(), 6u);
  const auto& b = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  EXPECT_DOUBLE_EQ(b.low[2], -M_PI);
  EXPECT_DOUBLE_EQ(b.high[5], 0.7);
  EXPECT_NEAR(b.high[3], std::hypot(0.75, 0.2), 1e-12);  // no max_vel_trans in this robot: the box's corner
  const auto& cb = si->getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
  EXPECT_DOUBLE_EQ(cb.high[0], 1.0);
  EXPECT_DOUBLE_EQ(cb.high[1], 0.17);
  EXPECT_DOUBLE_EQ(cb.high[2], 0.52);
  EXPECT_NE(omniPropagatorOf(*si), nullptr);
  ControlQuery q;
  q.start_x = 2.0, q.start_y = 2.0, q.start_yaw = 4.0, q.goal_x = 3.0, q.goal_y = 2.0, q.goal_yaw = 1.0;
  setup.setQuery(q);
  const double* s0 = setup.simple->getProblemDefinition()->getStartState(0)->as<ob::RealVectorStateSpace::StateType>()->values;
  EXPECT_NEAR(s0[2], 4.0 - 2 * M_PI, 1e-12);  // wrapped into (-pi, pi]
  EXPECT_NE(dynamic_cast<const OmniGoal*>(setup.simple->getGoal().get()), nullptr);
  // A robot file without the turn limits cannot plan the omni model: the error names the field.
  EXPECT_NE(inputErrorMessage([&] { makeControlSetup(roomCostmap(), jueying(), params); }).find("max_vel_theta"),
            std::string::npos);
  std::map<std::string, std::string> planner{{"model", "omni"}, {"tau", "0.5"}};
  EXPECT_EQ(takePlanningModel(planner, PlanningModel::Isotropic, "test"), PlanningModel::Omni);
  EXPECT_EQ(planner.count("model"), 0u);
  planner["model"] = "sideways";
  EXPECT_NE(inputErrorMessage([&] { takePlanningModel(planner, PlanningModel::Isotropic, "test"); }).find("sideways"),
            std::string::npos);
}

TEST(ControlSetup, KinodynamicAStarPlansOnItWithoutExtraConfiguration) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto setup = makeControlSetup(roomCostmap(), jueying(), {});
  setup.setStartAndGoal(2.0, 2.0, 0.0, 0.0, 8.0, 2.0);
  auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setLambdaHeuristic(2.0);
  setup.simple->setPlanner(planner);  // speed bound and resolution come from the problem (ProblemContext)
  ASSERT_EQ(setup.simple->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto& path = setup.simple->getSolutionPath();
  const auto* checker =
      dynamic_cast<const DoubleIntegratorValidityChecker*>(setup.simple->getSpaceInformation()->getStateValidityChecker().get());
  expectPathFeasible(path, *setup.simple->getSpaceInformation(), Limits{0.75, 0.75, 1.0}, [&](const double* x) {
    return checker->positionAndSpeedValid(x[0], x[1], 0.0, 0.0);
  });
}

TEST(ControlSetup, AStartAboveTheSpeedLimitIsNotRejectedByTheChecker) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto setup = makeControlSetup(roomCostmap(), jueying(), {});
  setup.setStartAndGoal(2.0, 6.0, 0.0, -0.8, 8.0, 2.0);  // 0.8 m/s > 0.75 m/s, heading down
  auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setLambdaHeuristic(2.0);
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto& path = setup.simple->getSolutionPath();
  // Only the first control may start above the limit.
  expectPathFeasible(path, *setup.simple->getSpaceInformation(), Limits{0.75, 0.75, 1.0},
                     [](const double*) { return true; }, 0.051);
}

TEST(ControlSetup, FullSpeedSolutionsPassOmplsPathCheckInBothModels) {
  // OMPL's PathControl::check() (and the "correct solution" column of ompl::tools::Benchmark)
  // re-propagates every control step by step and asks the checker at every step. The plans run at
  // the speed bound, where a rotation or a sum of accelerations lands a rounding error beyond it.
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const RobotModel robot = RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml"));
  for (const PlanningModel model : {PlanningModel::Isotropic, PlanningModel::Omni}) {
    ControlSetupParams params;
    params.model = model;
    const auto setup = makeControlSetup(roomCostmap(), robot, params);
    const double queries[][4] = {{1.0, 1.0, 9.0, 7.0}, {1.0, 7.0, 9.0, 1.0}, {2.0, 4.0, 8.5, 6.5}, {1.0, 1.0, 9.0, 1.0}};
    for (const auto& q : queries) {
      setup.setStartAndGoal(q[0], q[1], 0.0, 0.0, q[2], q[3]);
      auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
      setup.simple->setPlanner(planner);
      ASSERT_EQ(setup.simple->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
      const auto& path = setup.simple->getSolutionPath();
      EXPECT_TRUE(path.check()) << "model " << static_cast<int>(model) << " from " << q[0] << ", " << q[1];
      setup.simple->clear();
    }
  }
}

TEST(ControlSetup, BadInputNamesTheFieldAndValue) {
  RobotModel slow = jueying();
  slow.source = "robots/slow.yaml";
  slow.acc_lim_x = 0.0;
  try {
    makeControlSetup(roomCostmap(), slow, {});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robots/slow.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("acc_lim_x"), std::string::npos) << e.what();
  }
  ControlSetupParams bad;
  bad.rho = -1.0;
  EXPECT_THROW(makeControlSetup(roomCostmap(), jueying(), bad), InputError);
  auto setup = makeControlSetup(roomCostmap(), jueying(), {});
  try {
    setup.setStartAndGoal(2.0, 2.0, 0.0, 0.0, 12.0, 2.0, 0.1, 0.1, "command line");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("goal"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("12"), std::string::npos) << e.what();
  }
}


TEST(ControlSetup, SoftCostBoundInTheHeuristicKeepsTheOptimumAndSavesExpansions) {
  // A 1.4 m corridor: F > 0 across all of it (l2 = 0.8 m), so its soft cost cannot be avoided and
  // the heuristic's time-plus-soft bound (GeodesicDistance with rate rho / v_max + rho_c F) sees
  // it. With lambda = 1 both heuristics are admissible (the obstacle-aware time bound is on in both
  // runs): the same optimum, fewer expansions with the soft bound.
  OccupancyGrid g(200, 160, 0.05);
  for (int x = 40; x < 160; ++x)
    for (int y : {52, 53, 80, 81}) g.set(x, y, CellState::Occupied);  // walls at y = 2.6 and 4.0 m
  for (int y = 0; y < 160; ++y)
    if (y < 54 || y > 79) g.set(100, y, CellState::Occupied);  // the corridor is the only way
  const auto map = std::make_shared<Costmap>(g, jueying(), CostmapParams{});
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  double cost[2] = {0.0, 0.0};
  std::size_t expansions[2] = {0, 0};
  for (int withBound = 0; withBound < 2; ++withBound) {
    auto setup = makeControlSetup(map, jueying(), {});
    setup.setStartAndGoal(1.0, 6.0, 0.0, 0.0, 9.0, 6.0);
    auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
    planner->setLambdaHeuristic(1.0);
    planner->setSoftCostHeuristic(withBound == 1);
    planner->setMaxExpansions(1000000);
    setup.simple->setPlanner(planner);
    ASSERT_EQ(setup.simple->solve(ompl::base::timedPlannerTerminationCondition(120.0)),
              ompl::base::PlannerStatus::EXACT_SOLUTION);
    cost[withBound] = planner->lastStatistics().solutionCost;
    expansions[withBound] = planner->lastStatistics().expansions;
  }
  EXPECT_NEAR(cost[1], cost[0], 0.02 * cost[0]);
  EXPECT_LT(expansions[1], expansions[0]);
  std::printf("[ soft bound ] cost %.3f vs %.3f, expansions %zu vs %zu (without / with the bound)\n", cost[0],
              cost[1], expansions[0], expansions[1]);
}

TEST(ControlSetup, ClearRadiusShortcutSavesValidityChecks) {
  // Kinodynamic A* accepts a motion inside kinonav's checker's clear radius without checking its
  // samples; a subclass of the checker (the same answers, another type) turns the shortcut off,
  // and with it the continuous centre check between samples (CentrePath: it needs the checker's
  // own costmap test), so the two searches differ where that check rejects a motion whose samples
  // are valid. Both solve; the shortcut saves more than half of the validity checks.
  struct SameCheckerOtherType : DoubleIntegratorValidityChecker {
    using DoubleIntegratorValidityChecker::DoubleIntegratorValidityChecker;
  };
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto map = roomCostmap();
  const double queries[3][4] = {{1.0, 1.0, 9.0, 1.0}, {1.0, 7.0, 9.0, 2.0}, {2.0, 4.0, 8.5, 6.5}};
  for (const auto& q : queries) {
    SearchStatistics stats[2];
    for (int shortcut = 0; shortcut < 2; ++shortcut) {
      auto setup = makeControlSetup(map, jueying(), {});
      const auto si = setup.simple->getSpaceInformation();
      if (shortcut == 0) {
        const auto* ours = static_cast<const DoubleIntegratorValidityChecker*>(si->getStateValidityChecker().get());
        si->setStateValidityChecker(std::make_shared<SameCheckerOtherType>(si, map, ours->options()));
      }
      setup.setStartAndGoal(q[0], q[1], 0.0, 0.0, q[2], q[3]);
      auto planner = std::make_shared<KinodynamicAStar>(si);
      setup.simple->setPlanner(planner);
      ASSERT_EQ(setup.simple->solve(ompl::base::timedPlannerTerminationCondition(30.0)),
                ompl::base::PlannerStatus::EXACT_SOLUTION);
      stats[shortcut] = planner->lastStatistics();
    }
    EXPECT_LT(stats[1].validityChecks, stats[0].validityChecks / 2);
  }
}

TEST(ControlSetup, PlannersByNameAreReadyToSolveBothModels) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  for (const PlanningModel model : {PlanningModel::Isotropic, PlanningModel::Omni}) {
    ControlSetupParams params;
    params.model = model;
    RobotModel robot = jueying();
    robot.max_vel_theta = 0.7;
    robot.acc_lim_theta = 0.5;
    const ControlSetup setup = makeControlSetup(roomCostmap(), robot, params);
    // The problem tells its planners the costmap and the robot.
    const ProblemContext* context = problemContextOf(*setup.simple->getSpaceInformation());
    ASSERT_NE(context, nullptr);
    EXPECT_EQ(context->costmap, setup.costmap);
    ASSERT_TRUE(context->robot.has_value());
    EXPECT_EQ(context->robot->name, "test");
    // Allocated by name, with the model's default lambda; a parameter overrides it.
    const auto byName = setup.allocatePlanner("kinodynamic_astar");
    auto* kastar = dynamic_cast<KinodynamicAStar*>(byName.get());
    ASSERT_NE(kastar, nullptr);
    EXPECT_DOUBLE_EQ(kastar->getLambdaHeuristic(), model == PlanningModel::Omni ? 3.0 : 2.0);
    EXPECT_DOUBLE_EQ(dynamic_cast<KinodynamicAStar&>(*setup.allocatePlanner("kinodynamic_astar", {{"lambda_heuristic", "1.5"}}))
                         .getLambdaHeuristic(),
                     1.5);
    // The same search as a planner given the speed bound, the costmap resolution and lambda by hand.
    auto byHand = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
    byHand->setMaxSpeed(setup.max_speed);
    byHand->setCollisionResolution(setup.costmap->resolution());
    byHand->setLambdaHeuristic(model == PlanningModel::Omni ? 3.0 : 2.0);
    double costs[2] = {0.0, 0.0};
    std::size_t expansions[2] = {0, 0};
    int k = 0;
    for (const ompl::base::PlannerPtr& planner : {byName, std::static_pointer_cast<ompl::base::Planner>(byHand)}) {
      setup.setStartAndGoal(2.0, 2.0, 0.0, 0.0, 8.0, 2.0);
      setup.simple->setPlanner(planner);
      ASSERT_EQ(setup.simple->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << toString(model);
      const auto& stats = dynamic_cast<KinodynamicAStar&>(*planner).lastStatistics();
      costs[k] = stats.solutionCost;
      expansions[k++] = stats.expansions;
      setup.simple->clear();
    }
    EXPECT_EQ(expansions[0], expansions[1]) << toString(model);
    EXPECT_EQ(costs[0], costs[1]) << toString(model);
  }
}

}  // namespace
}  // namespace kinonav::test
