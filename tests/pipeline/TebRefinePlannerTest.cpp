// TebRefinePlanner ("plan with X, then refine with TEB"): by registry name and as a plugin module,
// on a real map and on a user's own SpaceInformation; the refined path is checked independently
// (re-integrated controls, dense validity, bounds, start and goal), and a refinement that breaks the
// problem's checks falls back to the inner path with its reason.

#include "kinonav/pipeline/TebRefinePlanner.h"

#include "KinodynamicTestSupport.h"
#include "TestSupport.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/PlannerRegistry.h"

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include <cmath>
#include <cstdlib>
#include <functional>

namespace kinonav::test {
namespace {

namespace og = ompl::geometric;

const auto messageOf = inputErrorMessage;

std::string robotFile() { return sourcePath("robots/jueying_mini.yaml"); }

class TebRefinePlannerTest : public ::testing::Test {
protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    setenv("KINONAV_PLUGIN_PATH", KINONAV_PLUGIN_BUILD_DIR, 1);
    registerPipelinePlanners();
  }
};

/// Independent check of a control solution: every control re-integrated in closed form reaches the
/// next state, the controls are within their bounds, every point ~1 cm apart is valid for the SI,
/// the path starts at the start and ends in the goal.
void expectControlSolutionValid(const oc::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef) {
  const auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
  ASSERT_GT(path->getControlCount(), 0u);
  const auto& cb = si->getControlSpace()->as<oc::RealVectorControlSpace>()->getBounds();
  const auto& sb = si->getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  Limits limits;
  limits.vmax = std::max(std::fabs(sb.low[2]), sb.high[2]);
  limits.amax = std::min(std::fabs(cb.low[0]), cb.high[0]);
  ob::State* probe = si->allocState();
  expectPathFeasible(*path, *si, limits, [&](const double* x) {
    double* v = probe->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 4; ++i) v[i] = x[i];
    return si->isValid(probe);
  });
  si->freeState(probe);
  EXPECT_LT(si->distance(path->getState(0), pdef->getStartState(0)), 1e-9);
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)));
}

/// The refined control path stays near the refined trajectory (its reported tracking deviation).
void expectPathFollowsTheRefinedTrajectory(const oc::PathControl& path, const TebRefineOutcome& outcome) {
  const Trajectory& traj = outcome.trajectory;
  double t = traj.startTime();
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    if (k > 0) t += path.getControlDuration(k - 1);
    const double* x = path.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    const TrajectorySample s = traj.sampleAt(t);
    // traj is sampled every 0.05 s and interpolated linearly
    EXPECT_LE(std::hypot(x[0] - s.x, x[1] - s.y), outcome.tracking_deviation + 0.01) << "t " << t;
  }
  EXPECT_GE(t, traj.endTime() - 1e-9);
  EXPECT_LT(t, traj.endTime() + path.getControlDuration(0));  // whole steps: at most one past the end
  EXPECT_LE(outcome.tracking_deviation, 0.05);
  EXPECT_TRUE(path.check());  // OMPL's own check: whole propagation steps reproduce every state
}

ControlSetup sandboxControlSetup() {
  const RobotModel robot = RobotModel::fromYaml(robotFile());
  auto costmap = std::make_shared<Costmap>(loadMap(sharedMapsDir() + "/ros/tb3_sandbox.yaml"), robot);
  ControlSetup setup = makeControlSetup(costmap, robot);
  setup.setStartAndGoal(-1.5, -1.5, 0.0, 0.0, 1.5, 1.5, 0.1, 0.1);
  return setup;
}

void expectGeometricSolutionValid(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef) {
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  ASSERT_GE(path->getStateCount(), 2u);
  // Every state and every point 1 cm apart between states (the SI's own interpolation).
  og::PathGeometric dense(*path);
  dense.interpolate(static_cast<unsigned int>(std::ceil(path->length() / 0.01)) + 2);
  for (std::size_t i = 0; i < dense.getStateCount(); ++i) ASSERT_TRUE(si->isValid(dense.getState(i))) << i;
  EXPECT_LT(si->distance(path->getState(0), pdef->getStartState(0)), 1e-9);
  EXPECT_TRUE(pdef->getGoal()->isSatisfied(path->getState(path->getStateCount() - 1)));
}

TEST_F(TebRefinePlannerTest, ByNameRefinesKinodynamicAStarOnARealMap) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const ControlSetup setup = sandboxControlSetup();
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  const ob::PlannerPtr planner =
      PlannerRegistry::instance().allocate("teb_refine", si, {{"robot", robotFile()}, {"inner.tau", "0.4"}});
  auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get());
  ASSERT_NE(refine, nullptr);
  EXPECT_EQ(refine->innerName(), "kinodynamic_astar");
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  const TebRefineOutcome& outcome = refine->lastOutcome();
  ASSERT_TRUE(outcome.attempted);
  ASSERT_TRUE(outcome.refined) << outcome.reason;
  EXPECT_TRUE(outcome.reason.empty());
  EXPECT_LE(outcome.report.worstRelativeExcess(), 1e-6);
  ASSERT_TRUE(outcome.report.clearance.checked);
  EXPECT_TRUE(outcome.report.clearance.collisionFree());
  const ob::ProblemDefinitionPtr& pdef = setup.simple->getProblemDefinition();
  EXPECT_EQ(pdef->getSolutionCount(), 1u);
  EXPECT_EQ(pdef->getSolutions().front().plannerName_, "teb_refine");
  expectControlSolutionValid(si, pdef);
  expectPathFollowsTheRefinedTrajectory(*pdef->getSolutionPath()->as<oc::PathControl>(), outcome);

  ob::PlannerData data(si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.properties["teb_refined BOOLEAN"], "1");
  EXPECT_GT(data.numVertices(), 0u);  // the inner planner's search
}

TEST_F(TebRefinePlannerTest, GeometricVariantRefinesGridAStarOnSe2) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const RobotModel robot = RobotModel::fromYaml(robotFile());
  auto costmap = std::make_shared<Costmap>(loadMap(sharedMapsDir() + "/ros/tb3_sandbox.yaml"), robot);
  GeometricSetupParams params;
  params.space = GeometricSpace::SE2;
  const GeometricSetup setup = makeGeometricSetup(costmap, robot, params);
  setup.setStartAndGoal(-1.5, -1.5, 0.0, 1.5, 1.5, 1.57, 0.1);
  const ob::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  // No robot given: the SE(2) validity checker's.
  const ob::PlannerPtr planner = PlannerRegistry::instance().allocate("geometric_teb_refine", si, {{"model", "omni"}});
  auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get());
  ASSERT_NE(refine, nullptr);
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  const TebRefineOutcome& outcome = refine->lastOutcome();
  ASSERT_TRUE(outcome.attempted);
  const ob::ProblemDefinitionPtr& pdef = setup.simple->getProblemDefinition();
  expectGeometricSolutionValid(si, pdef);
  ASSERT_TRUE(outcome.refined) << outcome.reason;
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  EXPECT_EQ(path->getStateCount(), static_cast<std::size_t>(outcome.report.poses));
  EXPECT_NEAR(path->getState(path->getStateCount() - 1)->as<ob::SE2StateSpace::StateType>()->getYaw(), 1.57, 0.1);
}

TEST_F(TebRefinePlannerTest, UsersOwnSpaceInformationWithoutARobot) {
  // The user's planar double integrator with its own validity checker (a disc at 2.5, 2.5) and no
  // kinonav pieces: the robot is the SI's point robot.
  const oc::SpaceInformationPtr si = discDoubleIntegrator();
  si->setStateValidityCheckingResolution(0.002);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si);
  start[0] = 1.0, start[1] = 1.0, start[2] = start[3] = 0.0;
  pdef->addStartState(start);
  pdef->setGoal(std::make_shared<DoubleIntegratorGoal>(si, Eigen::Vector2d(4.0, 4.0), Eigen::Vector2d::Zero(), 0.1, 0.1));

  const ob::PlannerPtr planner = PlannerRegistry::instance().allocate("teb_refine", si);
  auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get());
  // The band's obstacle term needs to see the disc: a costmap of it (the checker stays the user's).
  OccupancyGrid disc(100, 100, 0.05);
  for (int cy = 0; cy < 100; ++cy)
    for (int cx = 0; cx < 100; ++cx)
      if ((disc.cellCenter(cx, cy) - Eigen::Vector2d(2.5, 2.5)).norm() <= 0.5 + 0.036) disc.set(cx, cy, CellState::Occupied);
  RobotModel point;
  refine->setCostmap(std::make_shared<Costmap>(disc, point));
  planner->setProblemDefinition(pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_TRUE(refine->lastOutcome().attempted);
  EXPECT_TRUE(refine->lastOutcome().refined) << refine->lastOutcome().reason;
  expectControlSolutionValid(si, pdef);
  // The point robot's limits: 1 m/s, 1/sqrt 2 m/s^2 per body axis.
  const LimitCheck* acc = refine->lastOutcome().report.limit("acc_lim_x");
  ASSERT_NE(acc, nullptr);
  EXPECT_NEAR(acc->limit, 1.0 / std::sqrt(2.0), 1e-12);
}

TEST_F(TebRefinePlannerTest, ARobotFasterThanTheProblemFallsBackToTheInnerPath) {
  KINONAV_REQUIRE_SHARED_MAPS();
  // The problem allows 0.2 m/s^2 per axis, the robot file claims its own limits (1 m/s^2): the
  // double integrator within its control bounds cannot follow the refined trajectory, so the inner
  // path stays the solution.
  const RobotModel robot = RobotModel::fromYaml(robotFile());
  ASSERT_GT(robot.acc_lim_x, 0.4);
  auto costmap = std::make_shared<Costmap>(loadMap(sharedMapsDir() + "/ros/tb3_sandbox.yaml"), robot);
  RobotModel slow = robot;
  slow.acc_lim_x = 0.2;
  const ControlSetup setup = makeControlSetup(costmap, slow);
  setup.setStartAndGoal(-1.5, -1.5, 0.0, 0.0, -1.5, 0.5, 0.1, 0.1);
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  const ob::PlannerPtr planner = PlannerRegistry::instance().allocate("teb_refine", si, {{"robot", robotFile()}});
  auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get());
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  const TebRefineOutcome& outcome = refine->lastOutcome();
  ASSERT_TRUE(outcome.attempted);
  EXPECT_FALSE(outcome.refined);
  EXPECT_CONTAINS(outcome.reason, "tracking_tolerance");
  const ob::ProblemDefinitionPtr& pdef = setup.simple->getProblemDefinition();
  EXPECT_EQ(pdef->getSolutions().front().plannerName_, refine->innerPlanner()->getName());
  expectControlSolutionValid(si, pdef);
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.properties["teb_refined BOOLEAN"], "0");
}

TEST_F(TebRefinePlannerTest, UnknownObstacleOnTheUsersCheckerIsNeverCutThrough) {
  // A geometric R^2 problem whose checker knows a thin wall the band cannot see (no costmap): the
  // solution, refined or not, never crosses it.
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return !(v[0] > 4.9 && v[0] < 5.1 && v[1] < 8.0);
  });
  si->setStateValidityCheckingResolution(0.001);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  start[0] = 1.05, start[1] = 1.05, goal[0] = 9.05, goal[1] = 1.05;
  pdef->setStartAndGoalStates(start, goal, 0.05);
  const ob::PlannerPtr planner = PlannerRegistry::instance().allocate(
      "geometric_teb_refine", si, {{"robot", sourcePath("robots/point.yaml")}, {"inner.resolution", "0.1"}});
  auto* refine = dynamic_cast<TebRefinePlanner*>(planner.get());
  planner->setProblemDefinition(pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  ASSERT_TRUE(refine->lastOutcome().attempted);
  expectGeometricSolutionValid(si, pdef);
  if (!refine->lastOutcome().refined) {
    EXPECT_CONTAINS(refine->lastOutcome().reason, "invalid");
  }
  std::cout << "[ refine   ] unseen wall: " << (refine->lastOutcome().refined ? "refined" : "kept the inner path: ")
            << refine->lastOutcome().reason << "\n";
}

TEST_F(TebRefinePlannerTest, ParametersAndErrorsNameTheCulprit) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const ControlSetup setup = sandboxControlSetup();
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  PlannerRegistry& reg = PlannerRegistry::instance();
  EXPECT_EQ(reg.entry("teb_refine").kind, PlannerKind::Control);
  EXPECT_EQ(reg.entry("geometric_teb_refine").kind, PlannerKind::Geometric);
  // The inner planner's own parameters appear once it is chosen, after 'inner' itself.
  const ob::PlannerPtr sst = reg.allocate("teb_refine", si, {{"inner", "sst"}, {"inner.goal_bias", "0.2"}});
  auto* refine = dynamic_cast<TebRefinePlanner*>(sst.get());
  EXPECT_EQ(refine->innerName(), "sst");
  EXPECT_TRUE(sst->params().hasParam("inner.selection_radius"));
  EXPECT_FALSE(sst->params().hasParam("inner.tau"));
  std::string bias;
  ASSERT_TRUE(sst->params().getParam("inner.goal_bias", bias));
  EXPECT_EQ(std::stod(bias), 0.2);
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"inner", "nope"}}); }), "nope");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"inner", "grid_astar"}}); }), "geometric planner");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"inner", "teb_refine"}}); }), "refines already");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"inner.bogus", "1"}}); }), "inner.bogus");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"dt_ref", "-1"}}); }), "dt_ref");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"model", "tank"}}); }), "model");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"robot", "/no/such/robot.yaml"}}); }),
                  "/no/such/robot.yaml");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"segment_duration", "0"}}); }), "segment_duration");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("geometric_teb_refine", si); }), "control");

  // A geometric problem of the user's without a robot: setup() says what is missing.
  auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
  plane->setBounds(0.0, 1.0);
  auto gsi = std::make_shared<ob::SpaceInformation>(plane);
  gsi->setStateValidityChecker([](const ob::State*) { return true; });
  gsi->setup();
  const ob::PlannerPtr noRobot = reg.allocate("geometric_teb_refine", gsi);
  noRobot->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(gsi));
  EXPECT_CONTAINS(messageOf([&] { noRobot->setup(); }), "robot");
  auto se3 = std::make_shared<ob::RealVectorStateSpace>(3);
  se3->setBounds(0.0, 1.0);
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("geometric_teb_refine", std::make_shared<ob::SpaceInformation>(se3)); }),
                  "SE(2) or R^2");
}

TEST_F(TebRefinePlannerTest, PluginModulesLoadByNameAndRefine) {
  KINONAV_REQUIRE_SHARED_MAPS();
  PlannerRegistry reg(false);
  EXPECT_EQ(reg.loadPlugin("teb_refine"), "teb_refine");
  EXPECT_EQ(reg.loadPlugin("geometric_teb_refine"), "geometric_teb_refine");
  EXPECT_EQ(reg.entry("teb_refine").origin, std::string(KINONAV_PLUGIN_BUILD_DIR) + "/kinonav_teb_refine.so");
  EXPECT_EQ(reg.entry("teb_refine").kind, PlannerKind::Control);
  EXPECT_EQ(reg.entry("geometric_teb_refine").kind, PlannerKind::Geometric);
  EXPECT_EQ(reg.entry("teb_refine").version, "1.0.0");

  const ControlSetup setup = sandboxControlSetup();
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  const ob::PlannerPtr planner = reg.allocate("teb_refine", si, {{"robot", robotFile()}, {"inner.tau", "0.4"}});
  setup.simple->setPlanner(planner);
  ASSERT_EQ(setup.simple->solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  EXPECT_EQ(data.properties["teb_refined BOOLEAN"], "1");
  EXPECT_EQ(setup.simple->getProblemDefinition()->getSolutions().front().plannerName_, "teb_refine");
  expectControlSolutionValid(si, setup.simple->getProblemDefinition());
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("teb_refine", si, {{"inner", "nope"}}); }), "nope");
  setup.simple->clear();
}

}  // namespace
}  // namespace kinonav::test
