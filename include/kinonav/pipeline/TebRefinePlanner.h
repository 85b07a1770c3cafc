#pragma once
/// \file
/// "Plan with X, then refine": an OMPL planner that solves with an inner planner from the
/// PlannerRegistry and refines its path with the Timed Elastic Band post-optimizer (paper sec. IV).
/// The refined path is returned only when it passes the SpaceInformation's own checks; otherwise
/// the inner planner's path stays the solution and the reason is reported.

#include "kinonav/map/Costmap.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/GeometricSetup.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <ompl/base/Planner.h>

#include <memory>
#include <optional>
#include <string>

namespace kinonav {

/// What the last solve() did with the inner planner's path.
struct TebRefineOutcome {
  bool attempted = false;  ///< the inner planner found an exact solution and TEB ran on it
  bool refined = false;    ///< the refined path passed every check and is the solution
  std::string reason;      ///< why the inner path was kept (empty when refined)
  TebReport report;        ///< the optimizer's report (when attempted)
  Trajectory trajectory;   ///< the refined trajectory (when attempted, also when rejected)
  /// Control problems: largest distance [m] between the returned path and the refined trajectory
  /// at the path's states.
  double tracking_deviation = 0.0;
};

/// The decorator's two registry names, one per kind of problem (the registry's convention:
/// unprefixed for control, `geometric_` for the geometric namesake): `teb_refine` (inner planner
/// `kinodynamic_astar`) and `geometric_teb_refine` (inner planner `grid_astar`).
struct TebRefineVariant {
  std::string name;
  std::string default_inner;
  PlannerKind kind = PlannerKind::Control;
  std::string description;
};
TebRefineVariant tebRefineVariant(PlannerKind kind);

/// Decorator planner: inner planner (by registry name) + TebOptimizer + validation.
///
/// Works on
/// - an `ompl::control::SpaceInformation` over kinonav's double integrator (RealVectorStateSpace
///   (x, y, vx, vy), RealVectorControlSpace (ax, ay)): the refined path is an
///   `ompl::control::PathControl` of one constant acceleration every `segment_duration` seconds
///   (rounded to whole propagation steps of the SI, so that PathControl::check() holds) that tracks the refined trajectory within the control bounds (its states are the double
///   integrator's closed form, so the path is consistent), at most `tracking_tolerance` metres
///   from it;
/// - a geometric SpaceInformation over SE(2) (x, y, yaw: the refined headings) or R^2 (x, y): an
///   `ompl::geometric::PathGeometric` of the refined trajectory's poses.
///
/// Checks before the refined path replaces the inner one: every state satisfies the
/// SpaceInformation's bounds and validity checker, densely along the path (at most the SI's
/// longest valid segment apart; geometric paths with checkMotion), the first state is the start, the last satisfies the goal, and the TEB report's robot
/// limits are met (relative excess <= `limit_tolerance`). Any failure: the inner path remains the
/// solution, lastOutcome().reason says why, OMPL_WARN logs it and the planner data carries
/// `teb_refined BOOLEAN` = 0 (benchmarks record it).
///
/// The robot (limits, footprint): setRobot() or parameter `robot` (a robot YAML file); else the
/// robot of the problem's context (ProblemContext: kinonav's setups and the SE(2) validity
/// checker's footprint know it); else, on the double integrator, a point robot with the SI's
/// limits (speed = the velocity bounds, accelerations = control bound / sqrt 2 per body axis so
/// that every world axis stays within its bound, yaw rate pi rad/s). Obstacles for the TEB's
/// clearance term: setCostmap(), else the problem context's costmap; without one the band
/// ignores obstacles and only the final check guards the map. The inner planner configures
/// itself from the same SpaceInformation in its setup().
///
/// Parameters (ParamSet): `inner` (registry name; the inner planner's own parameters follow as
/// `inner.NAME` once it is chosen), `robot`, `limit_tolerance`, `segment_duration` and
/// `tracking_tolerance` (control paths)
/// and every TebConfig parameter under its own name (`model` auto|omni|diff, `dt_ref`,
/// `weight_obstacle`, `time_budget`, ...).
class TebRefinePlanner : public ompl::base::Planner {
public:
  /// \p defaultInner: the inner planner until the parameter `inner` says otherwise; \p registryName
  /// the planner's name (as registered).
  TebRefinePlanner(const ompl::base::SpaceInformationPtr& si, const std::string& defaultInner,
                   const std::string& registryName = "teb_refine");
  ~TebRefinePlanner() override;

  /// Replaces the inner planner (allocated from PlannerRegistry::instance() for this SI); its
  /// parameters are exposed as `inner.NAME`. InputError for an unknown or unsuitable planner.
  void setInner(const std::string& name);
  const std::string& innerName() const { return innerName_; }
  const ompl::base::PlannerPtr& innerPlanner() const { return inner_; }

  void setRobot(const RobotModel& robot);
  /// Reads the robot from a YAML file (InputError naming the file and field).
  void setRobotFile(const std::string& path);
  void setCostmap(std::shared_ptr<const Costmap> costmap);
  TebConfig& tebConfig() { return config_; }
  const TebConfig& tebConfig() const { return config_; }
  void setLimitTolerance(double tolerance);
  double getLimitTolerance() const { return limitTolerance_; }
  void setSegmentDuration(double seconds);
  double getSegmentDuration() const { return segmentDuration_; }
  void setTrackingTolerance(double metres);
  double getTrackingTolerance() const { return trackingTolerance_; }

  const TebRefineOutcome& lastOutcome() const { return outcome_; }

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void clear() override;
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;

  /// "" when this planner can work on \p si, else the reason (for the registry).
  static std::string requirement(const ompl::base::SpaceInformationPtr& si);

private:
  /// The robot to refine for (see the class comment); InputError when none can be found.
  RobotModel resolveRobot() const;
  /// Refines the inner planner's exact solution; fills outcome_ and returns the path to report, or
  /// null to keep the inner one.
  ompl::base::PathPtr refine(const ompl::base::PathPtr& innerPath);

  std::string innerName_;
  std::string robotFile_;
  ompl::base::PlannerPtr inner_;
  std::optional<RobotModel> robot_;
  std::shared_ptr<const Costmap> costmap_;
  TebConfig config_;
  double limitTolerance_ = 1e-6;
  double segmentDuration_ = 0.05;
  double trackingTolerance_ = 0.05;
  bool control_ = false;
  TebRefineOutcome outcome_;
};

}  // namespace kinonav
