#include "kinonav/planning/PlannerRegistry.h"

#include "kinonav/common/InputError.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/PluginApi.h"

#include "KinodynamicTestSupport.h"
#include "TestSupport.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <dlfcn.h>
#include <map>
#include <memory>
#include <set>

using namespace kinonav;
namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;
using Status = ob::PlannerStatus::StatusType;

namespace {

/// x, y as a projection (OMPL 1.5's own identity projection for dimension <= 2 is broken).
class XYProjection : public ob::ProjectionEvaluator {
public:
  explicit XYProjection(const ob::StateSpace* space) : ob::ProjectionEvaluator(space) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {0.5, 0.5}; }
  void project(const ob::State* s, Eigen::Ref<Eigen::VectorXd> out) const override {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    out[0] = v[0];
    out[1] = v[1];
  }
};

/// R^2 square [0, 10]^2 with a disc obstacle (centre 5, 5, radius 2).
ob::SpaceInformationPtr geometricSpace(int dimension = 2, bool workingProjection = true) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(dimension);
  space->setBounds(0.0, 10.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return std::hypot(v[0] - 5.0, v[1] - 5.0) > 2.0;
  });
  si->setup();  // registers OMPL's own default projection ...
  if (workingProjection) {  // ... which is replaced here
    auto projection = std::make_shared<XYProjection>(space.get());
    projection->setup();
    space->registerDefaultProjection(projection);
  }
  return si;
}

ob::ProblemDefinitionPtr geometricProblem(const ob::SpaceInformationPtr& si) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  start[0] = 1.0;
  start[1] = 1.0;
  goal[0] = 9.0;
  goal[1] = 9.0;
  pdef->setStartAndGoalStates(start, goal, 0.5);
  return pdef;
}

oc::SpaceInformationPtr controlSpace() { return test::discDoubleIntegrator(); }

ob::ProblemDefinitionPtr controlProblem(const ob::SpaceInformationPtr& si) {
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> start(si), goal(si);
  start[0] = 1.0;
  start[1] = 1.0;
  start[2] = start[3] = 0.0;
  goal[0] = 4.0;
  goal[1] = 4.0;
  goal[2] = goal[3] = 0.0;
  pdef->setStartAndGoalStates(start, goal, 0.6);
  return pdef;
}

/// Re-propagates every control of \p path for its exact duration (OMPL's PathControl::check() rounds
/// durations to whole propagation steps) and checks validity every 0.02 s along the way.
bool controlPathValid(const oc::SpaceInformationPtr& si, const oc::PathControl& path) {
  if (path.getStateCount() != path.getControlCount() + 1) return false;
  ob::State* next = si->allocState();
  bool ok = true;
  for (std::size_t i = 0; ok && i < path.getControlCount(); ++i) {
    const double T = path.getControlDuration(i);
    for (double t = 0.0; ok && t < T; t += 0.02) {
      si->getStatePropagator()->propagate(path.getState(i), path.getControl(i), t, next);
      ok = si->isValid(next);
    }
    si->getStatePropagator()->propagate(path.getState(i), path.getControl(i), T, next);
    ok = ok && si->isValid(next) && si->distance(next, path.getState(i + 1)) < 1e-6;
  }
  si->freeState(next);
  return ok;
}

/// Solves until the first exact solution (at most \p seconds, a generous safety limit only): any
/// solution satisfies the objective, so optimizing planners stop at their first one too.
Status solveFirst(const ob::PlannerPtr& planner, const ob::ProblemDefinitionPtr& pdef, double seconds = 60.0) {
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(pdef->getSpaceInformation());
  objective->setCostThreshold(ob::Cost(1e9));
  pdef->setOptimizationObjective(objective);
  planner->setProblemDefinition(pdef);
  planner->setup();
  return planner->solve(ob::plannerOrTerminationCondition(ob::timedPlannerTerminationCondition(seconds),
                                                          ob::exactSolnPlannerTerminationCondition(pdef)));
}

/// A 2-D space without a default projection.
class NoProjectionSpace : public ob::RealVectorStateSpace {
public:
  NoProjectionSpace() : ob::RealVectorStateSpace(2) { setBounds(0.0, 10.0); }
  void registerProjections() override {}
};

const auto messageOf = test::inputErrorMessage;

/// Whether \p path is currently mapped into the process (dlopen with RTLD_NOLOAD loads nothing).
bool isLoaded(const std::string& path) {
  void* h = dlopen(path.c_str(), RTLD_LAZY | RTLD_NOLOAD);
  if (h) dlclose(h);
  return h != nullptr;
}

class PlannerRegistryTest : public ::testing::Test {
protected:
  void SetUp() override {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    setenv("KINONAV_PLUGIN_PATH", (std::string("/nonexistent/dir:") + KINONAV_PLUGIN_BUILD_DIR).c_str(), 1);
  }
};

}  // namespace

TEST_F(PlannerRegistryTest, ListsTheBuiltInsWithUnambiguousNames) {
  PlannerRegistry& reg = PlannerRegistry::instance();
  const auto names = reg.names();
  EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
  for (const char* n : {"kinodynamic_astar", "grid_astar", "sst", "rrt", "kpiece", "pdst", "est", "rrtstar", "prmstar", "bitstar",
                        "rrtconnect", "lazyprmstar", "informed_rrtstar", "fmt", "geometric_rrt", "geometric_kpiece",
                        "geometric_est", "geometric_sst", "geometric_pdst"})
    EXPECT_TRUE(reg.has(n)) << n;
  EXPECT_EQ(reg.entry("rrt").kind, PlannerKind::Control);
  EXPECT_EQ(reg.entry("kpiece").kind, PlannerKind::Control);
  EXPECT_EQ(reg.entry("est").kind, PlannerKind::Control);
  EXPECT_EQ(reg.entry("geometric_rrt").kind, PlannerKind::Geometric);
  EXPECT_EQ(reg.entry("grid_astar").origin, "built-in");
  EXPECT_EQ(reg.entry("kinodynamic_astar").kind, PlannerKind::Control);
  EXPECT_FALSE(reg.entry("sst").description.empty());
  EXPECT_STREQ(toString(PlannerKind::Control), "control");
  const std::string unknown = messageOf([&] { reg.entry("rrt_star"); });
  EXPECT_CONTAINS(unknown, "unknown planner 'rrt_star'");
  EXPECT_CONTAINS(unknown, "rrtstar");
  EXPECT_FALSE(PlannerRegistry(false).has("rrtstar"));
}

TEST_F(PlannerRegistryTest, EveryBuiltInAllocatesAndSolvesAToyProblem) {
  ompl::RNG::setSeed(12345);
  const auto geometric = geometricSpace();
  const auto control = controlSpace();
  PlannerRegistry& reg = PlannerRegistry::instance();
  int solved = 0;
  for (const std::string& name : reg.names()) {
    SCOPED_TRACE(name);
    const PlannerEntry e = reg.entry(name);
    const bool isControl = e.kind == PlannerKind::Control;
    const ob::SpaceInformationPtr si = isControl ? ob::SpaceInformationPtr(control) : geometric;
    const auto pdef = isControl ? controlProblem(si) : geometricProblem(si);
    // The refining decorator needs the robot's limits on a geometric problem.
    std::map<std::string, std::string> params;
    if (name == "geometric_teb_refine") params["robot"] = test::sourcePath("robots/point.yaml");
    ob::PlannerPtr planner = reg.allocate(name, si, params);
    ASSERT_TRUE(planner);
    // LBT-RRT publishes its solution only when time is up: give it 2 s instead of the safety limit.
    ASSERT_EQ(solveFirst(planner, pdef, name == "lbtrrt" ? 2.0 : 60.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(pdef->hasExactSolution());
    if (isControl) {
      auto* path = pdef->getSolutionPath()->as<oc::PathControl>();
      EXPECT_TRUE(controlPathValid(control, *path));
      EXPECT_GT(path->getControlCount(), 0u);
    } else {
      auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
      EXPECT_TRUE(path->check());
      EXPECT_GE(path->length(), std::hypot(8.0, 8.0) - 0.5);  // at least start-goal minus tolerance
    }
    ++solved;
  }
  EXPECT_EQ(solved, static_cast<int>(reg.names().size()));
  EXPECT_GE(solved, 35);
}

TEST_F(PlannerRegistryTest, ParametersAreAppliedAndCheckedStrictly) {
  PlannerRegistry& reg = PlannerRegistry::instance();
  const auto si = geometricSpace();
  auto rrtstar = reg.allocate("rrtstar", si, {{"range", "0.25"}, {"goal_bias", " 0.1 "}});
  std::string value;
  ASSERT_TRUE(rrtstar->params().getParam("range", value));
  EXPECT_DOUBLE_EQ(std::stod(value), 0.25);
  auto grid = reg.allocate("grid_astar", si, {{"cost_weight", "2"}, {"check_motions", "true"}});
  EXPECT_TRUE(std::dynamic_pointer_cast<GridAStar>(grid)->getCheckMotions());
  EXPECT_DOUBLE_EQ(std::dynamic_pointer_cast<GridAStar>(grid)->getCostWeight(), 2.0);

  const std::string unknown = messageOf([&] { reg.allocate("rrtstar", si, {{"rnage", "0.3"}, {"speed", "1"}}); });
  EXPECT_CONTAINS(unknown, "planner 'rrtstar'");
  EXPECT_CONTAINS(unknown, "unknown parameters 'rnage', 'speed'");
  EXPECT_CONTAINS(unknown, "valid parameters: ");
  EXPECT_CONTAINS(unknown, "range [");
  EXPECT_CONTAINS(unknown, "goal_bias");

  const std::string text = messageOf([&] { reg.allocate("rrtstar", si, {{"range", "abc"}}); });
  EXPECT_CONTAINS(text, "'range'");
  EXPECT_CONTAINS(text, "bad value 'abc'");
  // Our setters reject out-of-range values; setParam() returns false.
  const std::string negative = messageOf([&] { reg.allocate("grid_astar", si, {{"cost_weight", "-1"}}); });
  EXPECT_CONTAINS(negative, "planner 'grid_astar'");
  EXPECT_CONTAINS(negative, "'cost_weight'");
  EXPECT_CONTAINS(negative, "bad value '-1'");
  // OMPL's lenient conversions are caught by reading the value back.
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("prm", si, {{"max_nearest_neighbors", "3.7"}}); }), "bad value '3.7'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("prm", si, {{"max_nearest_neighbors", "-1"}}); }), "bad value '-1'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("grid_astar", si, {{"check_motions", "maybe"}}); }),
                  "bad value 'maybe'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("grid_astar", si, {{"check_motions", "2"}}); }), "bad value '2'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("rrtstar", si, {{"range", "1.5x"}}); }), "bad value '1.5x'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("rrtstar", si, {{"range", "true"}}); }), "bad value 'true'");
  EXPECT_NO_THROW(reg.allocate("prm", si, {{"max_nearest_neighbors", "12"}}));
}

TEST_F(PlannerRegistryTest, SpaceInformationKindAndRequirementsAreChecked) {
  PlannerRegistry& reg = PlannerRegistry::instance();
  const auto geometric = geometricSpace();
  const auto control = controlSpace();
  const std::string needsControl = messageOf([&] { reg.allocate("sst", geometric); });
  EXPECT_CONTAINS(needsControl, "planner 'sst'");
  EXPECT_CONTAINS(needsControl, "needs an ompl::control::SpaceInformation");
  const std::string needsGeometric = messageOf([&] { reg.allocate("rrtstar", control); });
  EXPECT_CONTAINS(needsGeometric, "is a geometric planner");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("grid_astar", geometricSpace(3)); }), "dimension 3");
  // Kinodynamic A* needs a double integrator: 2n state dimensions, n controls.
  auto odd = std::make_shared<ob::RealVectorStateSpace>(3);
  odd->setBounds(0.0, 1.0);
  auto oddSi = std::make_shared<oc::SpaceInformation>(odd, std::make_shared<oc::RealVectorControlSpace>(odd, 1));
  const std::string notDoubleIntegrator = messageOf([&] { reg.allocate("kinodynamic_astar", oddSi); });
  EXPECT_CONTAINS(notDoubleIntegrator, "planner 'kinodynamic_astar'");
  EXPECT_CONTAINS(notDoubleIntegrator, "state dimension must be 2n, got 3");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("kinodynamic_astar", geometric); }), "is a control planner");
  auto noProjection = std::make_shared<ob::SpaceInformation>(std::make_shared<NoProjectionSpace>());
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("geometric_kpiece", noProjection); }), "default projection");
  EXPECT_NO_THROW(reg.allocate("rrtconnect", noProjection));
  // OMPL 1.5's broken identity projection is refused instead of aborting in solve().
  const std::string broken = messageOf([&] { reg.allocate("sbl", geometricSpace(2, false)); });
  EXPECT_CONTAINS(broken, "RealVectorIdentityProjectionEvaluator");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("rrtstar", nullptr); }), "no SpaceInformation");
}

TEST_F(PlannerRegistryTest, UserEntriesCanBeAddedButNotDuplicated) {
  PlannerRegistry reg(false);
  PlannerEntry e;
  e.name = "mine";
  e.description = "grid A* with a coarse default";
  e.allocate = [](const ob::SpaceInformationPtr& si) {
    auto p = std::make_shared<GridAStar>(si);
    p->setResolution(0.1);
    return p;
  };
  reg.add(e);
  EXPECT_EQ(reg.entry("mine").origin, "user");
  EXPECT_CONTAINS(messageOf([&] { reg.add(e); }), "already registered");
  EXPECT_NO_THROW(reg.add(e, true));
  PlannerEntry noAllocator;
  noAllocator.name = "broken";
  EXPECT_CONTAINS(messageOf([&] { reg.add(noAllocator); }), "needs an allocator");
  const auto si = geometricSpace();
  auto planner = reg.allocate("mine", si);
  const auto pdef = geometricProblem(si);
  EXPECT_EQ(solveFirst(planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(PlannerRegistryTest, BuiltinRegistrarsReachTheInstanceAndLaterRegistries) {
  PlannerRegistry& reg = PlannerRegistry::instance();
  ASSERT_FALSE(reg.has("registrar_grid"));
  PlannerRegistry earlier(true);
  const auto calls = std::make_shared<int>(0);  // the registrar outlives this test
  const PlannerRegistry::BuiltinRegistrar registrar = [calls] {
    ++*calls;
    PlannerEntry e;
    e.name = "registrar_grid";
    e.description = "grid A* added by a layer above planning";
    e.allocate = [](const ob::SpaceInformationPtr& si) { return std::make_shared<GridAStar>(si); };
    e.origin = "user";
    return std::vector<PlannerEntry>{e};
  };
  PlannerRegistry::addBuiltinRegistrar("test.registrar", registrar);
  EXPECT_EQ(*calls, 1);
  EXPECT_TRUE(reg.has("registrar_grid"));
  EXPECT_EQ(reg.entry("registrar_grid").origin, "built-in");
  EXPECT_FALSE(earlier.has("registrar_grid"));
  PlannerRegistry later(true);
  EXPECT_TRUE(later.has("registrar_grid"));
  EXPECT_EQ(*calls, 2);
  EXPECT_FALSE(PlannerRegistry(false).has("registrar_grid"));
  // The same key again is a no-op.
  PlannerRegistry::addBuiltinRegistrar("test.registrar", registrar);
  EXPECT_EQ(*calls, 2);
  EXPECT_CONTAINS(messageOf([] { PlannerRegistry::addBuiltinRegistrar("test.empty", nullptr); }), "test.empty");
  const auto si = geometricSpace();
  const auto pdef = geometricProblem(si);
  EXPECT_EQ(solveFirst(later.allocate("registrar_grid", si), pdef), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(PlannerRegistryTest, GridAStarPluginLoadsByNameAndSolves) {
  PlannerRegistry reg(false);
  const std::string name = reg.loadPlugin("grid_astar");
  EXPECT_EQ(name, "grid_astar");
  const PlannerEntry e = reg.entry(name);
  EXPECT_EQ(e.origin, std::string(KINONAV_PLUGIN_BUILD_DIR) + "/kinonav_grid_astar.so");
  EXPECT_EQ(e.version, "1.0.0");
  EXPECT_EQ(e.kind, PlannerKind::Geometric);
  EXPECT_EQ(reg.loadPlugin("grid_astar"), "grid_astar");  // again: no-op
  EXPECT_EQ(reg.loadPlugin(e.origin), "grid_astar");      // by path: the same module

  const auto si = geometricSpace();
  const auto fromPlugin = geometricProblem(si);
  auto planner = reg.allocate(name, si, {{"resolution", "0.2"}});
  ASSERT_EQ(solveFirst(planner, fromPlugin), ob::PlannerStatus::EXACT_SOLUTION);
  // Same result as the built-in class.
  const auto builtIn = geometricProblem(si);
  auto reference = std::make_shared<GridAStar>(si);
  reference->setResolution(0.2);
  ASSERT_EQ(solveFirst(reference, builtIn), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_DOUBLE_EQ(fromPlugin->getSolutionPath()->length(), builtIn->getSolutionPath()->length());
  EXPECT_CONTAINS(messageOf([&] { reg.allocate(name, si, {{"bogus", "1"}}); }), "cost_weight");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate(name, geometricSpace(3)); }), "dimension 3");

  // A plugin shadows the built-in of the same name.
  PlannerRegistry withBuiltins;
  withBuiltins.loadPlugin(e.origin);
  EXPECT_EQ(withBuiltins.entry("grid_astar").origin, e.origin);
}

TEST_F(PlannerRegistryTest, KinodynamicAStarPluginLoadsByNameAndSolves) {
  PlannerRegistry reg(false);
  EXPECT_EQ(reg.loadPlugin("kinodynamic_astar"), "kinodynamic_astar");
  const PlannerEntry e = reg.entry("kinodynamic_astar");
  EXPECT_EQ(e.kind, PlannerKind::Control);
  EXPECT_EQ(e.origin, std::string(KINONAV_PLUGIN_BUILD_DIR) + "/kinonav_kinodynamic_astar.so");
  const auto si = controlSpace();
  const auto pdef = controlProblem(si);
  auto planner = reg.allocate("kinodynamic_astar", si, {{"tau", "0.4"}, {"max_expansions", "50000"}});
  ASSERT_EQ(solveFirst(planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
  EXPECT_TRUE(controlPathValid(si, *pdef->getSolutionPath()->as<oc::PathControl>()));
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("kinodynamic_astar", si, {{"tua", "1"}}); }), "'tua'");
  EXPECT_CONTAINS(messageOf([&] { reg.allocate("kinodynamic_astar", geometricSpace()); }), "is a control planner");
}

TEST_F(PlannerRegistryTest, APluginPlannerKeepsItsModuleLoaded) {
  const std::string path = std::string(KINONAV_PLUGIN_BUILD_DIR) + "/kinonav_grid_astar.so";
  ASSERT_FALSE(isLoaded(path)) << "another test left the module loaded";
  const auto si = geometricSpace();
  ob::PlannerPtr planner;
  {
    PlannerRegistry reg(false);
    reg.loadPlugin(path);
    EXPECT_TRUE(isLoaded(path));
    planner = reg.allocate("grid_astar", si);
  }  // the registry is gone; the planner still holds the module
  EXPECT_TRUE(isLoaded(path));
  {
    const auto pdef = geometricProblem(si);
    EXPECT_EQ(solveFirst(planner, pdef), ob::PlannerStatus::EXACT_SOLUTION);
    planner->clear();
  }
  planner.reset();
  EXPECT_FALSE(isLoaded(path));
}

TEST_F(PlannerRegistryTest, BadModulesAreClearInputErrors) {
  PlannerRegistry reg(false);
  const std::string missing = messageOf([&] { reg.loadPlugin("no_such_planner"); });
  EXPECT_CONTAINS(missing, "planner plugin 'no_such_planner'");
  EXPECT_CONTAINS(missing, "module not found");
  EXPECT_CONTAINS(missing, "/nonexistent/dir");
  EXPECT_CONTAINS(missing, KINONAV_PLUGIN_BUILD_DIR);
  EXPECT_CONTAINS(messageOf([&] { reg.loadPlugin("/nonexistent/dir/kinonav_x.so"); }), "no such file");

  test::TempDir dir("plugins");
  const std::string notElf = dir.write("kinonav_text.so", "this is not a shared library\n");
  const std::string garbage = messageOf([&] { reg.loadPlugin(notElf); });
  EXPECT_CONTAINS(garbage, "cannot load planner plugin module");
  EXPECT_CONTAINS(garbage, "kinonav_text.so");

  // A real shared library that is no kinonav plugin: the C math library.
  Dl_info info{};
  ASSERT_NE(dladdr(reinterpret_cast<void*>(static_cast<double (*)(double)>(&::cos)), &info), 0);
  const std::string libm = messageOf([&] { reg.loadPlugin(info.dli_fname); });
  EXPECT_CONTAINS(libm, "not a kinonav planner plugin");
  EXPECT_CONTAINS(libm, "kinonav_plugin_abi_version");

  const std::string testDir = KINONAV_TEST_PLUGIN_DIR;
  const std::string noFactory = messageOf([&] { reg.loadPlugin(testDir + "/kinonav_test_no_factory.so"); });
  EXPECT_CONTAINS(noFactory, "exports no factory 'kinonav_planner_plugin'");
  const std::string wrongAbi = messageOf([&] { reg.loadPlugin(testDir + "/kinonav_test_wrong_abi.so"); });
  EXPECT_CONTAINS(wrongAbi, "ABI version " + std::to_string(plugin::kAbiVersion + 41));
  EXPECT_CONTAINS(wrongAbi, "this kinonav uses version " + std::to_string(plugin::kAbiVersion));
  EXPECT_TRUE(reg.names().empty());
  // Refused modules are unloaded again.
  EXPECT_FALSE(isLoaded(testDir + "/kinonav_test_wrong_abi.so"));
}
