#include "kinonav/benchmarking/DeadlinePlanner.h"

#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ob = ompl::base;

namespace kinonav {

DeadlinePlanner::DeadlinePlanner(ob::PlannerPtr inner, double timeLimit)
    : ob::Planner(inner->getSpaceInformation(), inner->getName()), inner_(std::move(inner)), timeLimit_(timeLimit) {
  if (!(timeLimit > 0.0) || !std::isfinite(timeLimit))
    throw std::invalid_argument("DeadlinePlanner: time limit must be positive and finite, got " + std::to_string(timeLimit));
  specs_ = inner_->getSpecs();
  // The same parameters and progress properties under the same names: the benchmark log records
  // the inner planner's.
  params().include(inner_->params());
  plannerProgressProperties_ = inner_->getPlannerProgressProperties();
}

void DeadlinePlanner::rename(const std::string& name) {
  setName(name);
  inner_->setName(name);
}

ob::PlannerStatus DeadlinePlanner::solve(const ob::PlannerTerminationCondition& ptc) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point deadline =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeLimit_));
  const ob::PlannerTerminationCondition both([&ptc, deadline] { return ptc() || Clock::now() >= deadline; });
  inner_->setProblemDefinition(pdef_);
  return inner_->solve(both);
}

void DeadlinePlanner::setProblemDefinition(const ob::ProblemDefinitionPtr& pdef) {
  ob::Planner::setProblemDefinition(pdef);
  inner_->setProblemDefinition(pdef);
}

void DeadlinePlanner::clear() {
  ob::Planner::clear();
  inner_->clear();
}

void DeadlinePlanner::setup() {
  ob::Planner::setup();
  if (!inner_->isSetup()) inner_->setup();
}

void DeadlinePlanner::checkValidity() { inner_->checkValidity(); }

void DeadlinePlanner::getPlannerData(ob::PlannerData& data) const { inner_->getPlannerData(data); }

}  // namespace kinonav
