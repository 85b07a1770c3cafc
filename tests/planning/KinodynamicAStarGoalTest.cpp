// Kinodynamic A* with the goal types OMPL apps use (GoalState, GoalStates, any
// GoalSampleableRegion, a plain GoalRegion with only distanceGoal) in a user's own 2-D and 3-D
// double integrator (its propagator, its validity checker: six small spheres in a 10 m box).

#include "kinonav/planning/GoalAdapter.h"
#include "kinonav/planning/KinodynamicAStar.h"

#include "KinodynamicTestSupport.h"

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <random>

namespace kinonav::test {
namespace {

constexpr double kSpheres[6][4] = {{3.0, 3.0, 5.0, 0.6}, {5.0, 6.5, 4.0, 0.5}, {7.0, 4.0, 6.0, 0.6},
                                   {4.5, 4.8, 5.0, 0.5}, {6.5, 8.0, 5.0, 0.6}, {8.0, 6.0, 4.0, 0.5}};

/// Six small spheres (discs in 2-D: the first two coordinates) of the downstream app.
bool sphereFree(const double* x, unsigned int n) {
  for (const auto& s : kSpheres) {
    double d2 = 0.0;
    for (unsigned int i = 0; i < n; ++i) d2 += (x[i] - s[i]) * (x[i] - s[i]);
    if (d2 < s[3] * s[3]) return false;
  }
  return true;
}

/// The user's double integrator: explicit sub-steps (exact for constant u), not kinonav's class.
class UserDoubleIntegrator : public oc::StatePropagator {
public:
  UserDoubleIntegrator(const oc::SpaceInformationPtr& si, unsigned int n) : oc::StatePropagator(si), n_(n) {}
  void propagate(const ob::State* from, const oc::Control* c, double duration, ob::State* to) const override {
    const double* x = from->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* y = to->as<ob::RealVectorStateSpace::StateType>()->values;
    std::vector<double> s(x, x + 2 * n_);
    for (unsigned int i = 0; i < n_; ++i) {
      s[i] += duration * (s[n_ + i] + 0.5 * duration * u[i]);
      s[n_ + i] += duration * u[i];
    }
    std::copy(s.begin(), s.end(), y);
  }

private:
  unsigned int n_;
};

/// Position within radius of a point, any velocity: only distanceGoal.
class PositionRegion : public ob::GoalRegion {
public:
  PositionRegion(const ob::SpaceInformationPtr& si, std::vector<double> centre, double radius)
      : ob::GoalRegion(si), centre_(std::move(centre)) {
    setThreshold(radius);
  }
  double distanceGoal(const ob::State* s) const override {
    const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    double d2 = 0.0;
    for (std::size_t i = 0; i < centre_.size(); ++i) d2 += (x[i] - centre_[i]) * (x[i] - centre_[i]);
    return std::sqrt(d2);
  }
  const std::vector<double>& centre() const { return centre_; }

private:
  std::vector<double> centre_;
};

/// The same region, sampleable: positions uniform in the ball, velocities uniform in the bounds.
class SampledPositionRegion : public ob::GoalSampleableRegion {
public:
  SampledPositionRegion(const ob::SpaceInformationPtr& si, std::vector<double> centre, double radius)
      : ob::GoalSampleableRegion(si), region_(si, std::move(centre), radius) {
    setThreshold(radius);
  }
  double distanceGoal(const ob::State* s) const override { return region_.distanceGoal(s); }
  void sampleGoal(ob::State* s) const override {
    double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    const std::size_t n = region_.centre().size();
    std::vector<double> dir(n);
    rng_.uniformInBall(0.9 * getThreshold(), dir);  // a little inside, as a region's sampler would
    for (std::size_t i = 0; i < n; ++i) {
      x[i] = region_.centre()[i] + dir[i];
      x[n + i] = rng_.uniformReal(-1.0, 1.0);
    }
  }
  unsigned int maxSampleCount() const override { return std::numeric_limits<unsigned int>::max(); }

private:
  PositionRegion region_;
  mutable ompl::RNG rng_;
};

struct UserProblem {
  unsigned int n;
  oc::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
};

UserProblem userProblem(unsigned int n) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2 * n);
  ob::RealVectorBounds b(2 * n);
  for (unsigned int i = 0; i < n; ++i) {
    b.setLow(i, 0.0);
    b.setHigh(i, 10.0);
    b.setLow(n + i, -1.0);
    b.setHigh(n + i, 1.0);
  }
  space->setBounds(b);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, n);
  ob::RealVectorBounds cb(n);
  cb.setLow(-1.0);
  cb.setHigh(1.0);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<UserDoubleIntegrator>(si, n));
  si->setStateValidityChecker([n](const ob::State* s) {
    return sphereFree(s->as<ob::RealVectorStateSpace::StateType>()->values, n);
  });
  si->setPropagationStepSize(0.1);
  si->setup();
  UserProblem p{n, si, std::make_shared<ob::ProblemDefinition>(si)};
  ob::ScopedState<ob::RealVectorStateSpace> start(si);
  for (unsigned int i = 0; i < 2 * n; ++i) start[i] = i < n ? 1.0 : 0.0;
  p.pdef->addStartState(start);
  return p;
}

ob::ScopedState<ob::RealVectorStateSpace> stateAt(const UserProblem& p, double at) {
  ob::ScopedState<ob::RealVectorStateSpace> s(p.si);
  for (unsigned int i = 0; i < 2 * p.n; ++i) s[i] = i < p.n ? at : 0.0;
  return s;
}

enum class GoalKind { State, States, Sampleable, Region };

std::shared_ptr<ob::Goal> makeGoal(const UserProblem& p, GoalKind kind) {
  const std::vector<double> centre(p.n, 9.0);
  switch (kind) {
    case GoalKind::State: {
      auto g = std::make_shared<ob::GoalState>(p.si);
      g->setState(stateAt(p, 9.0));
      g->setThreshold(0.3);
      return g;
    }
    case GoalKind::States: {
      auto g = std::make_shared<ob::GoalStates>(p.si);
      g->addState(stateAt(p, 9.0));
      g->addState(stateAt(p, 8.5));
      g->setThreshold(0.3);
      return g;
    }
    case GoalKind::Sampleable: return std::make_shared<SampledPositionRegion>(p.si, centre, 0.3);
    case GoalKind::Region: return std::make_shared<PositionRegion>(p.si, centre, 0.3);
  }
  return nullptr;
}

class KinodynamicAStarGoalTest : public ::testing::TestWithParam<std::tuple<unsigned int, GoalKind>> {
protected:
  void SetUp() override { ompl::msg::setLogLevel(std::getenv("KA_DEBUG") ? ompl::msg::LOG_DEBUG : ompl::msg::LOG_WARN); }
};

TEST_P(KinodynamicAStarGoalTest, SolvesTheDownstreamProblemQuickly) {
  const auto [n, kind] = GetParam();
  ompl::RNG::setSeed(3);
  UserProblem p = userProblem(n);
  p.pdef->setGoal(makeGoal(p, kind));
  KinodynamicAStar planner(p.si);
  planner.setProblemDefinition(p.pdef);
  planner.setResolution(0.5);
  planner.setTau(0.6);
  planner.setMu(1);
  planner.setCollisionResolution(0.1);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::timedPlannerTerminationCondition(20.0)), ob::PlannerStatus::EXACT_SOLUTION);
  // Before goal samples and the region's distance were used, the region took > 100 000 expansions.
  EXPECT_LT(planner.lastStatistics().expansions, 3000u);
  const auto& path = *p.pdef->getSolutionPath()->as<oc::PathControl>();
  EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
  EXPECT_TRUE(path.check());
  expectPathFeasible(path, *p.si, Limits{1.0, 0.0, 1.0}, [n = n](const double* x) { return sphereFree(x, n); });
}

std::string goalTestName(const ::testing::TestParamInfo<std::tuple<unsigned int, GoalKind>>& info) {
  static const char* const names[] = {"GoalState", "GoalStates", "GoalSampleableRegion", "GoalRegion"};
  return std::to_string(std::get<0>(info.param)) + "D_" + names[static_cast<int>(std::get<1>(info.param))];
}

INSTANTIATE_TEST_SUITE_P(GoalTypes, KinodynamicAStarGoalTest,
                         ::testing::Combine(::testing::Values(2u, 3u),
                                            ::testing::Values(GoalKind::State, GoalKind::States, GoalKind::Sampleable,
                                                              GoalKind::Region)),
                         goalTestName);

TEST(GoalAdapter, ProjectsOntoARegionFromItsDistanceAlone) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> coord(0.0, 10.0);
  for (unsigned int n : {2u, 3u}) {
    UserProblem p = userProblem(n);
    const std::vector<double> centre(n, 6.0);
    PositionRegion region(p.si, centre, 0.3);
    GoalAdapter adapter;
    adapter.reset(p.si, &region, n, 0.0);
    ASSERT_TRUE(adapter.isRegion());
    EXPECT_FALSE(adapter.explicitStates());
    for (int k = 0; k < 200; ++k) {
      std::vector<double> x(2 * n), target(2 * n);
      for (unsigned int i = 0; i < n; ++i) x[i] = coord(rng);
      ASSERT_TRUE(adapter.project(x.data(), target.data()));
      EXPECT_LE(adapter.distance(target.data()), 0.15 + 1e-9);  // halfway in
      for (unsigned int i = 0; i < n; ++i) EXPECT_EQ(target[n + i], 0.0);
      // The bound: straight-line distance to the region over the speed, never more.
      const double d = adapter.distance(x.data());
      EXPECT_NEAR(adapter.regionLowerBoundTime(x.data(), 2.0), std::max(0.0, d - 0.3) / 2.0, 1e-12);
    }
  }
}

TEST(GoalAdapter, AVelocityRegionIsNotTakenForAPositionOne) {
  UserProblem p = userProblem(2);
  // Position within 0.3 m AND at rest within 0.1 m/s: samples at rest, but not velocity-free.
  class AtRestRegion : public ob::GoalSampleableRegion {
  public:
    explicit AtRestRegion(const ob::SpaceInformationPtr& si) : ob::GoalSampleableRegion(si) { setThreshold(0.3); }
    double distanceGoal(const ob::State* s) const override {
      const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
      return std::hypot(x[0] - 9.0, x[1] - 9.0) + 3.0 * std::hypot(x[2], x[3]);
    }
    void sampleGoal(ob::State* s) const override {
      double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
      x[0] = x[1] = 9.0;
      x[2] = x[3] = 0.0;
    }
    unsigned int maxSampleCount() const override { return 4; }
  };
  AtRestRegion region(p.si);
  SampledPositionRegion positions(p.si, {9.0, 9.0}, 0.3);
  GoalAdapter adapter;
  ob::ScopedState<> scratch(p.si);
  const auto valid = [](const double*) { return true; };
  const std::vector<double> low{-1.0, -1.0}, high{1.0, 1.0};
  adapter.reset(p.si, &region, 2, 0.0);
  auto targets = adapter.sampleTargets(scratch.get(), 8, valid, low, high);
  ASSERT_EQ(targets.size(), 4u);
  for (const auto& t : targets) EXPECT_FALSE(t.freeVelocity);
  adapter.reset(p.si, &positions, 2, 0.0);
  targets = adapter.sampleTargets(scratch.get(), 8, valid, low, high);
  ASSERT_EQ(targets.size(), 8u);
  for (const auto& t : targets) EXPECT_TRUE(t.freeVelocity);
}

}  // namespace
}  // namespace kinonav::test
