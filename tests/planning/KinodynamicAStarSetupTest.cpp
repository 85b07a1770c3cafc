// Kinodynamic A*'s setup() builds the obstacle-aware heuristic's grids of its problem, and every
// solve of that problem restarts them: no solve allocates a grid, and the first and the later
// solves of one planner (and a planner that never ran setup() itself) expand the same nodes with
// the same costs.

#include "kinonav/planning/KinodynamicAStar.h"

#include "SmallGrids.h"
#include "TestSupport.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/util/Console.h>

#include <array>
#include <memory>
#include <vector>

namespace kinonav::test {
namespace {

namespace ob = ompl::base;

/// A 10 m x 6 m room with a wall from below and a block in the middle of the way.
ControlSetup wallAndBlockProblem(const RobotModel& robot, PlanningModel model) {
  OccupancyGrid g = freeGrid(10.0, 6.0);
  occupyRect(g, 3.0, 0.0, 3.5, 4.0);
  occupyRect(g, 6.0, 2.0, 7.0, 3.5);
  ControlSetupParams params;
  params.model = model;
  ControlSetup setup = makeControlSetup(std::make_shared<Costmap>(g, robot, CostmapParams{}), robot, params);
  ControlQuery q;
  q.start_x = 1.0, q.start_y = 1.0, q.start_yaw = 0.0;
  q.goal_x = 9.0, q.goal_y = 1.5, q.goal_yaw = 0.0;
  setup.setQuery(q);
  return setup;
}

/// Each expansion's position (x, y) and g, in order.
using Expansions = std::vector<std::array<double, 3>>;

Expansions solveOnce(KinodynamicAStar& planner, const ob::ProblemDefinitionPtr& pdef) {
  Expansions out;
  planner.setExpansionCallback([&out](const double* x, double g, double) { out.push_back({x[0], x[1], g}); });
  planner.clear();
  pdef->clearSolutionPaths();
  // Bounded by max_expansions, not by time: the same budget in every solve.
  EXPECT_TRUE(planner.solve(ob::plannerNonTerminatingCondition()));
  planner.setExpansionCallback(nullptr);
  return out;
}

void expectSolvesRestartTheSetupGrids(PlanningModel model, bool anytime, unsigned int budget) {
  const RobotModel robot = RobotModel::fromYaml(sourcePath("robots/jueying_mini.yaml"));
  const ControlSetup setup = wallAndBlockProblem(robot, model);
  const auto si = setup.simple->getSpaceInformation();
  const auto pdef = setup.simple->getProblemDefinition();
  const auto configure = [&](KinodynamicAStar& p) {
    p.setAnytime(anytime);
    p.setMaxExpansions(budget);
    p.setProblemDefinition(pdef);
  };
  KinodynamicAStar planner(si);
  configure(planner);
  planner.setup();
  // The first solution's grids and (anytime, isotropic) the finer rounds' ones, (anytime, omni)
  // the soft-cost-alone grid: time, and time plus soft cost (rho_c > 0).
  const std::size_t built = planner.heuristicGridsAllocated();
  EXPECT_EQ(built, anytime ? (model == PlanningModel::Omni ? 3u : 4u) : 2u);
  const Expansions first = solveOnce(planner, pdef);
  const Expansions second = solveOnce(planner, pdef);
  EXPECT_EQ(planner.heuristicGridsAllocated(), built);  // restarted, not allocated
  ASSERT_GT(first.size(), 100u);
  EXPECT_EQ(first, second);
  if (anytime) {
    EXPECT_GE(planner.lastRounds().size(), 2u);
  }
  // A planner whose solve() runs setup() itself builds the same grids and makes the same search.
  KinodynamicAStar fresh(si);
  configure(fresh);
  EXPECT_EQ(solveOnce(fresh, pdef), first);
  EXPECT_EQ(fresh.heuristicGridsAllocated(), built);
}

class KinodynamicAStarSetupTest : public ::testing::Test {
protected:
  void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(KinodynamicAStarSetupTest, IsotropicSolvesRestartTheGridsSetupBuilt) {
  expectSolvesRestartTheSetupGrids(PlanningModel::Isotropic, false, 100000);
}

TEST_F(KinodynamicAStarSetupTest, IsotropicAnytimeSolvesRestartTheGridsOfBothResolutions) {
  expectSolvesRestartTheSetupGrids(PlanningModel::Isotropic, true, 6000);
}

TEST_F(KinodynamicAStarSetupTest, OmniAnytimeSolvesRestartTheGridsSetupBuilt) {
  expectSolvesRestartTheSetupGrids(PlanningModel::Omni, true, 3000);
}

}  // namespace
}  // namespace kinonav::test
