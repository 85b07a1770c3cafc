#pragma once
/// \file
/// A planner decorator that keeps a benchmark's time limit: the inner planner's termination
/// condition also fires at a wall-clock deadline checked directly on every call.
///
/// Why: OMPL's Benchmark (1.5) runs each planner as planner->solve(fn, 0.1), so the planner sees a
/// PlannerTerminationCondition whose fn is evaluated by a helper thread once per 0.1 s, in 100
/// sleeps of 1 ms. On a loaded machine each sleep takes several ms and the condition fires
/// 0.1-0.4 s after the limit (0.1 s runs of every planner took 0.33-0.5 s), whatever the planner
/// checks. The decorator adds the deadline the benchmark meant, evaluated in the planner's own
/// thread; OMPL's condition still ends the run too (its memory limit).

#include <ompl/base/Planner.h>

namespace kinonav {

class DeadlinePlanner : public ompl::base::Planner {
public:
  /// \p inner planned for \p timeLimit seconds of wall time from the start of each solve() (> 0).
  DeadlinePlanner(ompl::base::PlannerPtr inner, double timeLimit);

  const ompl::base::PlannerPtr& innerPlanner() const { return inner_; }
  double timeLimit() const { return timeLimit_; }
  /// Renames this planner and the inner one (its solutions carry the inner planner's name).
  void rename(const std::string& name);

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  void clear() override;
  void setup() override;
  void checkValidity() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

private:
  ompl::base::PlannerPtr inner_;
  double timeLimit_;
};

}  // namespace kinonav
