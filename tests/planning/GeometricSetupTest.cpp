#include "kinonav/planning/GeometricSetup.h"

#include "kinonav/collision/PointValidityChecker.h"
#include "kinonav/collision/SE2ValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/GridAStar.h"

#include "BoxRobot.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace kinonav {
namespace {

RobotModel robot() {
  RobotModel r;
  r.name = "rect";
  r.max_vel_x = 0.75;
  r.acc_lim_x = 1.0;
  r.footprint = test::boxFootprint();
  return r;
}

std::shared_ptr<const Costmap> room() {
  OccupancyGrid g(200, 160, 0.05);  // 10 m x 8 m, a wall with a gap at the top
  for (int y = 0; y < 110; ++y)
    for (int x = 96; x < 104; ++x) g.set(x, y, CellState::Occupied);
  return std::make_shared<Costmap>(g, robot(), CostmapParams{});
}

/// Every state of the path and every point 1 cm apart between them is valid.
void expectPathValid(const og::PathGeometric& path, const GeometricSetup& setup) {
  const auto& si = setup.simple->getSpaceInformation();
  og::PathGeometric dense(path);
  dense.interpolate(static_cast<unsigned int>(std::ceil(path.length() / 0.01)) + 2);
  for (std::size_t i = 0; i < dense.getStateCount(); ++i) ASSERT_TRUE(si->isValid(dense.getState(i))) << i;
}

TEST(GeometricSetup, PlaneProblemWithThePointChecker) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto costmap = room();
  GeometricSetup setup = makeGeometricSetup(costmap, robot());
  const auto& si = setup.simple->getSpaceInformation();
  ASSERT_NE(dynamic_cast<const PointValidityChecker*>(si->getStateValidityChecker().get()), nullptr);
  EXPECT_NEAR(si->getStateValidityCheckingResolution() * si->getStateSpace()->getMaximumExtent(), 0.05, 1e-12);
  setup.setStartAndGoal(2.0, 2.0, 0.0, 8.0, 2.0, 0.0, 0.1);

  auto grid = std::make_shared<GridAStar>(si);
  setup.configure(*grid);
  EXPECT_EQ(grid->getCostmap(), costmap);
  setup.simple->setPlanner(grid);
  ASSERT_EQ(setup.simple->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  expectPathValid(setup.simple->getSolutionPath(), setup);
  EXPECT_GT(setup.simple->getSolutionPath().length(), 2.0 * std::hypot(3.0, 3.5));  // around the wall

  setup.simple->clear();
  setup.simple->setPlanner(std::make_shared<og::RRTConnect>(si));
  ASSERT_EQ(setup.simple->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
  expectPathValid(setup.simple->getSolutionPath(), setup);
}

TEST(GeometricSetup, SE2ProblemWithTheFootprint) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  GeometricSetupParams params;
  params.space = GeometricSpace::SE2;
  GeometricSetup setup = makeGeometricSetup(room(), robot(), params);
  const auto& si = setup.simple->getSpaceInformation();
  ASSERT_NE(dynamic_cast<const SE2ValidityChecker*>(si->getStateValidityChecker().get()), nullptr);
  ASSERT_NE(setup.footprint, nullptr);
  setup.setStartAndGoal(2.0, 2.0, 0.0, 8.0, 2.0, 1.0, 0.2);
  auto grid = std::make_shared<GridAStar>(si);
  setup.configure(*grid);
  EXPECT_EQ(grid->getCostmap(), nullptr);  // cells checked with the footprint
  EXPECT_DOUBLE_EQ(grid->getResolution(), 0.05);
  setup.simple->setPlanner(grid);
  ASSERT_EQ(setup.simple->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
  const og::PathGeometric& path = setup.simple->getSolutionPath();
  for (std::size_t i = 0; i < path.getStateCount(); ++i) {
    const auto* s = path.getState(i)->as<ob::SE2StateSpace::StateType>();
    ASSERT_FALSE(setup.footprint->inCollision(s->getX(), s->getY(), s->getYaw())) << i;
  }
}

TEST(GeometricSetup, ThresholdOtherThanInscribedUsesTheChecker) {
  GeometricSetupParams params;
  params.cost_threshold = 200;
  GeometricSetup setup = makeGeometricSetup(room(), robot(), params);
  auto grid = std::make_shared<GridAStar>(setup.simple->getSpaceInformation());
  setup.configure(*grid);
  EXPECT_EQ(grid->getCostmap(), nullptr);
  EXPECT_DOUBLE_EQ(grid->getResolution(), 0.05);
}

TEST(GeometricSetup, StartOutsideTheMapNamesTheSource) {
  GeometricSetup setup = makeGeometricSetup(room(), robot());
  try {
    setup.setStartAndGoal(2.0, 2.0, 0.0, 12.5, 2.0, 0.0, 0.1, "bench.yaml: queries[1]");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bench.yaml: queries[1]"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("12.5"), std::string::npos) << e.what();
  }
  EXPECT_THROW(setup.setStartAndGoal(2.0, 2.0, 0.0, 8.0, 2.0, 0.0, 0.0), InputError);
}

}  // namespace
}  // namespace kinonav
