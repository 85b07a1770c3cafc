#include "kinonav/planning/GeometricSetup.h"

#include "kinonav/collision/PointValidityChecker.h"
#include "kinonav/collision/ProblemContext.h"
#include "kinonav/collision/SE2ValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/GridAStar.h"

#include "BoxRobot.h"
#include "SmallGrids.h"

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
  test::occupyCells(g, 96, 0, 104, 110);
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

TEST(GeometricSetup, GridAStarByNameTakesItsGridFromTheProblem) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto costmap = room();
  for (const GeometricSpace space : {GeometricSpace::Plane, GeometricSpace::SE2}) {
    GeometricSetupParams params;
    params.space = space;
    const GeometricSetup setup = makeGeometricSetup(costmap, robot(), params);
    const ProblemContext* context = problemContextOf(*setup.simple->getSpaceInformation());
    ASSERT_NE(context, nullptr);
    EXPECT_EQ(context->costmap, costmap);
    ASSERT_TRUE(context->robot.has_value());
    EXPECT_EQ(context->robot->name, "rect");
    const auto planner = setup.allocatePlanner("grid_astar");
    setup.setStartAndGoal(2.0, 2.0, 0.0, 8.0, 2.0, 0.0, 0.1);
    setup.simple->setPlanner(planner);
    ASSERT_EQ(setup.simple->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    const auto* grid = dynamic_cast<const GridAStar*>(planner.get());
    ASSERT_NE(grid, nullptr);
    // The plane at threshold 253 plans on the costmap's own cells; SE(2) on cells of its resolution.
    EXPECT_EQ(grid->getCostmap(), space == GeometricSpace::Plane ? costmap : nullptr);
    const double length = setup.simple->getSolutionPath().length();
    // The same as a GridAStar given that grid by hand.
    auto byHand = std::make_shared<GridAStar>(setup.simple->getSpaceInformation());
    if (space == GeometricSpace::Plane)
      byHand->setCostmap(costmap);
    else
      byHand->setResolution(costmap->resolution());
    setup.simple->clear();
    setup.simple->setPlanner(byHand);
    ASSERT_EQ(setup.simple->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(setup.simple->getSolutionPath().length(), length);
    expectPathValid(setup.simple->getSolutionPath(), setup);
  }
}

}  // namespace
}  // namespace kinonav
