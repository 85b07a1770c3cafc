#include "kinonav/benchmarking/DeadlinePlanner.h"

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <chrono>
#include <limits>
#include <memory>
#include <stdexcept>

namespace ob = ompl::base;

namespace {

using Clock = std::chrono::steady_clock;

/// Plans until its termination condition fires; counts the calls before that.
class SpinPlanner : public ob::Planner {
public:
  explicit SpinPlanner(const ob::SpaceInformationPtr& si) : ob::Planner(si, "spin") {
    params().declareParam<double>("width", [this](double w) { width_ = w; }, [this] { return width_; });
    addPlannerProgressProperty("spins INTEGER", [this] { return std::to_string(spins); });
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    spins = 0;
    while (!ptc()) ++spins;
    return ob::PlannerStatus::TIMEOUT;
  }
  long spins = 0;
  double width_ = 1.0;
};

ob::SpaceInformationPtr plane() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 1.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

/// \p inner wrapped with \p limit, given a problem and set up.
std::unique_ptr<kinonav::DeadlinePlanner> readyDeadlinePlanner(const std::shared_ptr<SpinPlanner>& inner, double limit) {
  auto timed = std::make_unique<kinonav::DeadlinePlanner>(inner, limit);
  timed->setProblemDefinition(std::make_shared<ob::ProblemDefinition>(inner->getSpaceInformation()));
  timed->setup();
  return timed;
}

TEST(DeadlinePlanner, StopsAtItsDeadlineWhenTheOuterConditionNeverFires) {
  auto inner = std::make_shared<SpinPlanner>(plane());
  const auto timed = readyDeadlinePlanner(inner, 0.05);
  // As OMPL's Benchmark calls it: a condition evaluated by a helper thread every 0.1 s; this one never fires.
  const auto t0 = Clock::now();
  const ob::PlannerStatus status = timed->ob::Planner::solve([] { return false; }, 0.1);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
  EXPECT_GE(seconds, 0.05);
  EXPECT_LT(seconds, 30.0);  // without the deadline it never returns
  EXPECT_GT(inner->spins, 0);
}

TEST(DeadlinePlanner, TheOuterConditionStillEndsTheRun) {
  auto inner = std::make_shared<SpinPlanner>(plane());
  const auto timed = readyDeadlinePlanner(inner, 1e6);
  long calls = 0;
  timed->solve(ob::PlannerTerminationCondition([&calls] { return ++calls > 1000; }));
  EXPECT_EQ(inner->spins, 1000);
}

TEST(DeadlinePlanner, ShowsTheInnerPlannersNameParametersAndProgress) {
  const auto si = plane();
  auto inner = std::make_shared<SpinPlanner>(si);
  kinonav::DeadlinePlanner timed(inner, 0.5);
  timed.rename("spin_0.5s");
  EXPECT_EQ(timed.getName(), "spin_0.5s");
  EXPECT_EQ(inner->getName(), "spin_0.5s");
  ASSERT_TRUE(timed.params().hasParam("width"));
  EXPECT_TRUE(timed.params().setParam("width", "2.5"));
  EXPECT_DOUBLE_EQ(inner->width_, 2.5);
  EXPECT_EQ(timed.getPlannerProgressProperties().count("spins INTEGER"), 1u);
}

TEST(DeadlinePlanner, RejectsANonPositiveLimit) {
  const auto si = plane();
  EXPECT_THROW(kinonav::DeadlinePlanner(std::make_shared<SpinPlanner>(si), 0.0), std::invalid_argument);
  EXPECT_THROW(kinonav::DeadlinePlanner(std::make_shared<SpinPlanner>(si), std::numeric_limits<double>::infinity()),
               std::invalid_argument);
}

}  // namespace
