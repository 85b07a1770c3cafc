#include "kinonav/planning/ControlSetup.h"

#include "KinodynamicTestSupport.h"
#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/KinodynamicAStar.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

namespace kinonav::test {
namespace {

RobotModel jueying() {
  RobotModel r;
  r.name = "test";
  r.max_vel_x = 0.75;
  r.max_vel_y = 0.2;
  r.acc_lim_x = 1.0;
  r.acc_lim_y = 0.17;
  r.footprint = {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}};
  return r;
}

std::shared_ptr<const Costmap> roomCostmap() {
  OccupancyGrid g(200, 160, 0.05);  // 10 m x 8 m
  for (int y = 0; y < 110; ++y)
    for (int x = 96; x < 104; ++x) g.set(x, y, CellState::Occupied);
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

TEST(ControlSetup, KinodynamicAStarPlansOnItWithoutExtraConfiguration) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  auto setup = makeControlSetup(roomCostmap(), jueying(), {});
  setup.setStartAndGoal(2.0, 2.0, 0.0, 0.0, 8.0, 2.0);
  auto planner = std::make_shared<KinodynamicAStar>(setup.simple->getSpaceInformation());
  planner->setLambdaHeuristic(2.0);
  setup.simple->setPlanner(planner);  // no configure(): speed bound and resolution come from the setup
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
  setup.configure(*planner);
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(10.0), ompl::base::PlannerStatus::EXACT_SOLUTION);
  const auto& path = setup.simple->getSolutionPath();
  // Only the first control may start above the limit.
  expectPathFeasible(path, *setup.simple->getSpaceInformation(), Limits{0.75, 0.75, 1.0},
                     [](const double*) { return true; }, 0.051);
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

}  // namespace
}  // namespace kinonav::test
