#pragma once
/// \file
/// What Kinodynamic A* uses of an OMPL goal: goal states for the heuristic and the analytic shot
/// where the goal can give them, and its distance and test otherwise.

#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/SpaceInformation.h>

#include <functional>
#include <vector>

namespace kinonav {

/// A goal state the heuristic and the shots aim at: [p; v] of a 2n-D double integrator.
struct GoalTarget {
  std::vector<double> state;
  bool freeVelocity = false;  ///< the goal accepts any end velocity there
};

/// One OMPL goal seen by a search over [p; v] states (n positions, n velocities).
///
/// - GoalState, GoalStates, kinonav's DoubleIntegratorGoal and OmniGoal ("explicit" goals): their
///   states, up to a few; an explicit goal whose states are all invalid is an invalid goal.
/// - Any other GoalSampleableRegion: up to a few samples drawn from it (more tries when samples are
///   invalid); a sample whose end velocity the region does not care about (the region's test holds
///   with the velocity set to 0 and to either corner of the velocity bounds) is aimed at with a
///   free end velocity.
/// - A GoalRegion without samples (or whose samples were all invalid): no targets; the search gets
///   the region's distance for its heuristic (regionLowerBound) and, near the region, a target from
///   project() (the region's nearest state at rest, found from distanceGoal alone).
/// - Any other Goal: only its isSatisfied().
class GoalAdapter {
public:
  /// Reads \p goal (owned by the problem definition, which outlives the search) for a problem of
  /// n positions; \p tolerance > 0 replaces a region's threshold in the goal test.
  void reset(const ompl::base::SpaceInformationPtr& si, const ompl::base::Goal* goal, unsigned int n,
             double tolerance);

  /// GoalState, GoalStates, DoubleIntegratorGoal or OmniGoal.
  bool explicitStates() const { return explicit_; }
  /// The goal is a GoalRegion (it has distanceGoal()).
  bool isRegion() const { return region_ != nullptr; }
  /// The distance the goal test compares with (the tolerance, else the region's threshold).
  double threshold() const { return threshold_; }

  /// Up to \p maxTargets goal states (see the class comment). \p scratch is a state of the space;
  /// samples of a non-explicit region that fail \p valid are drawn again (up to 8 times as many);
  /// \p velLow, \p velHigh are the velocity bounds of the free-velocity probe.
  std::vector<GoalTarget> sampleTargets(ompl::base::State* scratch, unsigned int maxTargets,
                                        const std::function<bool(const double*)>& valid,
                                        const std::vector<double>& velLow, const std::vector<double>& velHigh) const;

  /// The region's distanceGoal of [p; v] (regions only).
  double distance(const double* x) const;
  /// A lower bound of the travel time to the region for a speed bound \p speed: (distance -
  /// threshold) / speed, assuming distanceGoal measures position distance, as a position region's
  /// does (regions only).
  double regionLowerBoundTime(const double* x, double speed) const;
  /// A state at rest with distanceGoal <= threshold near the position of \p x, by Newton steps on
  /// the position coordinates with a finite-difference gradient of distanceGoal (regions only).
  /// False when the steps do not get inside (a region that depends on more than the position).
  bool project(const double* x, double* target) const;

private:
  ompl::base::SpaceInformationPtr si_;
  const ompl::base::Goal* goal_ = nullptr;
  const ompl::base::GoalRegion* region_ = nullptr;
  unsigned int n_ = 0;
  bool explicit_ = false;
  double threshold_ = 0.0;
  mutable ompl::base::State* scratch_ = nullptr;

  void write(const double* x) const;

public:
  GoalAdapter() = default;
  GoalAdapter(const GoalAdapter&) = delete;
  GoalAdapter& operator=(const GoalAdapter&) = delete;
  ~GoalAdapter();
};

}  // namespace kinonav
