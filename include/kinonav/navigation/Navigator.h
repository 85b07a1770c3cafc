#pragma once
/// \file
/// The closed-loop navigator of paper Fig. 1: a global planner plans from the current state
/// (including its velocity) to the current goal; at every local cycle a local planner re-optimises
/// a band over a horizon of the global trajectory from the estimated state, and a tracker turns
/// the band into body-frame velocity commands.
///
/// Replanning policy (checked every local cycle, first reason wins): no plan yet or a new goal;
/// the remaining plan is blocked in the current costmap; the robot deviates from the plan by more
/// than the tolerance; the replan period elapsed. Otherwise the previous plan is reused. "Blocked"
/// uses the front end's own hard constraint (paper sec. III-C; GlobalPlanner::hardCostThreshold):
/// a plan sample whose centre lies on a cell of at least that cost, so a plan the planner just
/// found is never blocked on the costmap it was planned on.
///
/// Moving obstacles (giving way, evasion.give_way): a band that meets a moving obstacle's predicted
/// disc over the evasion horizon (constant velocity, and where it may walk back along its trail) is
/// walked later along its own path, slowed just enough to keep clear (YieldTiming), when such a
/// timing exists.
///
/// Moving obstacles (Evading): when the robot would be stopped (the plan is blocked and the replan
/// failed, or the local planner failed), or dwells at a via point (the dwell starts again when it
/// is back), while a moving obstacle's predicted path sweeps its
/// footprint within the evasion horizon, it does not stop in that path: the EvasionPlanner picks a
/// nearby pose clear of every predicted sweep, the tracker drives the manoeuvre there, and the robot
/// waits at rest. Every cycle the manoeuvre is re-checked against the latest predictions (a new one
/// is planned when it is no longer clear); once arrived, the navigator replans every retry period
/// and resumes with a plan that keeps clear of the predicted discs over the horizon. Without a
/// threat, or without a safe pose, the robot is stopped as before.
///
/// Safety: every planner call is wrapped; a failure or exception is recorded as an event and the
/// robot is commanded zero velocity until a later cycle succeeds (a failed periodic or deviation
/// replan keeps the previous plan while it is not blocked). The navigator never throws from cycle()
/// or command().
///
/// Progress: when the robot has not moved progress_distance within progress_timeout while
/// navigating (a stalled band, a deadlock), the local planner is reset and the plan replanned.
///
/// Goals: a sequence of poses reached at rest (position, yaw and speed within tolerances), each
/// held for its dwell time before the next one becomes active.

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/BandTracker.h"
#include "kinonav/navigation/EvasionPlanner.h"
#include "kinonav/navigation/GlobalPlanner.h"
#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace kinonav {

/// Something that happened during navigation, for reports.
struct NavigatorEvent {
  enum class Kind { Replan, GlobalFailure, LocalFailure, Blocked, Stopped, NoProgress, GoalReached, Arrived, Evasion };
  double t = 0.0;
  Kind kind = Kind::Replan;
  std::string detail;  ///< replan reason, error message, goal index, evasion manoeuvre
};
const char* toString(NavigatorEvent::Kind kind);

/// Compute spent in one local cycle.
struct CycleRecord {
  double t = 0.0;
  bool replanned = false;   ///< a global plan was attempted in this cycle
  double global_s = 0.0;    ///< wall time of the global plan attempt [s] (0 when none)
  double local_s = 0.0;     ///< wall time of the local optimisation [s]
  double check_s = 0.0;     ///< wall time of the plan checks (blockage, deviation) [s]
  double global_cpu_s = 0.0;  ///< this thread's CPU time of the global plan attempt [s]
  double local_cpu_s = 0.0;   ///< this thread's CPU time of the local optimisation [s]
  bool commanding = false;  ///< the cycle ended with a band to follow (false: zero command)
  double band_duration = 0.0;  ///< of the band handed to the tracker [s]
  double band_speed = 0.0;     ///< the band's mean speed over its first second [m/s]
};

/// Evading: driving to, or waiting at, a pose out of a moving obstacle's way.
enum class NavigatorStatus { Navigating, Dwelling, Stopped, Arrived, Evading };
const char* toString(NavigatorStatus status);

/// Why the navigator replans: this cycle's check (the policy above; None: keep the plan), or the
/// retry after an evasive manoeuvre.
enum class ReplanReason { None, Initial, NewGoal, NoProgress, Blocked, ConstraintRestored, Deviation, Period, AfterEvasion };
/// "initial", "new goal", "no progress", "blocked", "constraint restored", "deviation", "period",
/// "after evasion"; "" for None (the replan events' detail and the planner-failure messages).
const char* toString(ReplanReason reason);

class Navigator {
public:
  /// \p goals: at least one. Throws InputError for an empty goal list or bad rates.
  Navigator(RobotModel robot, NavigatorParams params, LocalPlannerSettings local, GlobalPlannerSettings global,
            std::unique_ptr<GlobalPlanner> globalPlanner, std::unique_ptr<LocalPlanner> localPlanner,
            std::vector<NavigationGoal> goals);
  ~Navigator();

  /// One local cycle at time state.t on \p costmap (the latest belief). Never throws.
  void cycle(const TrajectorySample& state, std::shared_ptr<const Costmap> costmap);
  /// The same with the moving obstacles perceived now (constant-velocity predictions), which the
  /// robot gets out of the way of when it would otherwise stop.
  void cycle(const TrajectorySample& state, std::shared_ptr<const Costmap> costmap,
             std::vector<PredictedObstacle> obstacles);
  /// Body-frame velocity command for the estimated \p state (zero unless navigating with a band).
  /// Cheap: call it at the command rate between cycles. Never throws.
  BodyVelocity command(const TrajectorySample& state) const;

  NavigatorStatus status() const { return status_; }
  bool arrived() const { return status_ == NavigatorStatus::Arrived; }
  std::size_t goalIndex() const { return goalIndex_; }
  const std::vector<NavigationGoal>& goals() const { return goals_; }
  /// Times at which each goal was reached (NaN until reached).
  const std::vector<double>& goalTimes() const { return goalTimes_; }

  const Trajectory& globalPlan() const { return plan_; }  ///< absolute times
  const Trajectory& band() const { return tracker_.band(); }
  /// Every global plan adopted, in order (absolute times), for pictures.
  const std::vector<Trajectory>& planHistory() const { return planHistory_; }
  const std::vector<NavigatorEvent>& events() const { return events_; }
  const std::vector<CycleRecord>& cycles() const { return cycles_; }
  std::size_t replans() const { return replans_; }         ///< global plans adopted (the first one included)
  std::size_t failures() const { return failures_; }       ///< failed or throwing planner calls
  std::size_t evasions() const { return evasions_; }       ///< evasive manoeuvres started
  const std::string& lastError() const { return lastError_; }
  const RobotModel& robot() const { return robot_; }
  std::string globalPlannerName() const;
  std::string localPlannerName() const;

  /// The reason to replan now, or ReplanReason::None to keep the plan (exposed for tests).
  ReplanReason replanReason(const TrajectorySample& state, const Costmap& costmap);

private:
  bool goalReached(const TrajectorySample& state, const NavigationGoal& goal) const;
  /// Index of the plan sample nearest to the robot, searched forward from the last progress.
  void updateProgress(const TrajectorySample& state);
  bool planBlocked(const Costmap& costmap) const;
  bool replan(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap, ReplanReason reason,
              CycleRecord& record);
  /// The global planner's attempt alone (events and failure counts included); false on failure.
  bool planGlobal(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                  ReplanReason reason, CycleRecord& record, GlobalPlanResult& result);
  void adoptPlan(const TrajectorySample& state, const Costmap& costmap, GlobalPlanResult result, ReplanReason reason);
  /// Starts an evasive manoeuvre (when \p onlyWhenThreatened: only if a moving obstacle threatens
  /// the robot; \p why: what would have stopped it); false, with \p note saying why when an
  /// evasion was sought and none exists.
  bool tryEvade(const TrajectorySample& state, const Costmap& costmap, const std::string& why, bool onlyWhenThreatened,
                std::string& note);
  /// What the robot does instead of following a plan: evade when threatened, else stop.
  void stopOrEvade(const TrajectorySample& state, const Costmap& costmap, CycleRecord& record);
  /// Starts an evasion before any plan fails: when a moving obstacle threatens the robot and the
  /// remaining plan is blocked or the band meets its predicted disc. True when one was started.
  bool evadeEarly(const TrajectorySample& state, const Costmap& costmap, ReplanReason reason, CycleRecord& record);
  /// A cycle while evading: keep the manoeuvre safe, wait, replan and resume when the way is clear.
  void evasionCycle(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap, CycleRecord& record);
  bool optimizeLocal(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                     CycleRecord& record);
  /// Zero command from now on until a cycle succeeds; records a Stopped event with \p message.
  void stop(double t, const std::string& message);
  void event(double t, NavigatorEvent::Kind kind, const std::string& detail);
  void cycleImpl(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap, CycleRecord& record);

  RobotModel robot_;
  NavigatorParams params_;
  LocalPlannerSettings local_;
  GlobalPlannerSettings global_;
  std::unique_ptr<GlobalPlanner> globalPlanner_;
  std::unique_ptr<LocalPlanner> localPlanner_;
  BandTracker tracker_;
  std::vector<NavigationGoal> goals_;
  std::vector<double> goalTimes_;

  NavigatorStatus status_ = NavigatorStatus::Navigating;
  std::size_t goalIndex_ = 0;
  double dwellUntil_ = 0.0;
  bool needPlan_ = true;  ///< no valid plan for the current goal
  Trajectory plan_;
  double planTime_ = 0.0;
  int planThreshold_ = costs::kInscribed;  ///< the hard constraint the current plan was made with
  StartEscape planEscape_;  ///< where the current plan was not held to the footprint (GlobalPlanResult::escape)
  std::size_t progress_ = 0;
  std::size_t localGoal_ = 0;
  double progressX_ = 0.0, progressY_ = 0.0, progressT_ = -1.0;  ///< where and when progress was last seen  ///< plan sample the band ends at (kept while far enough ahead)
  double deviation_ = 0.0;
  std::vector<Trajectory> planHistory_;
  std::vector<NavigatorEvent> events_;
  std::vector<CycleRecord> cycles_;
  std::size_t replans_ = 0;
  std::size_t failures_ = 0;
  std::optional<EvasionPlanner> evasionPlanner_;  ///< unset when evasion is disabled
  std::vector<PredictedObstacle> obstacles_;      ///< as perceived in the current cycle
  EvasionResult evasion_;                         ///< the manoeuvre being driven (status Evading)
  double nextEvasionRetry_ = 0.0;
  std::size_t evasions_ = 0;
  std::string lastError_;
};

}  // namespace kinonav
