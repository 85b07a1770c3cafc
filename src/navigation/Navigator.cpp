#include "kinonav/navigation/Navigator.h"

#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/common/ThreadCpuClock.h"
#include "kinonav/navigation/YieldTiming.h"

#include <chrono>
#include <cmath>
#include <exception>
#include <limits>

namespace kinonav {

namespace {
double seconds(std::chrono::steady_clock::time_point since) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
}

/// How far ahead of the last progress point the nearest-sample search looks [m]. Bounded so that
/// a path passing near itself later does not make the progress jump.
constexpr double kProgressWindow = 3.0;
}  // namespace

const char* toString(NavigatorEvent::Kind kind) {
  switch (kind) {
    case NavigatorEvent::Kind::Replan: return "replan";
    case NavigatorEvent::Kind::GlobalFailure: return "global_failure";
    case NavigatorEvent::Kind::LocalFailure: return "local_failure";
    case NavigatorEvent::Kind::Blocked: return "blocked";
    case NavigatorEvent::Kind::Stopped: return "stopped";
    case NavigatorEvent::Kind::NoProgress: return "no_progress";
    case NavigatorEvent::Kind::GoalReached: return "goal_reached";
    case NavigatorEvent::Kind::Arrived: return "arrived";
    case NavigatorEvent::Kind::Evasion: return "evasion";
  }
  return "?";
}

const char* toString(NavigatorStatus status) {
  switch (status) {
    case NavigatorStatus::Navigating: return "navigating";
    case NavigatorStatus::Dwelling: return "dwelling";
    case NavigatorStatus::Stopped: return "stopped";
    case NavigatorStatus::Arrived: return "arrived";
    case NavigatorStatus::Evading: return "evading";
  }
  return "?";
}

const char* toString(ReplanReason reason) {
  switch (reason) {
    case ReplanReason::None: return "";
    case ReplanReason::Initial: return "initial";
    case ReplanReason::NewGoal: return "new goal";
    case ReplanReason::NoProgress: return "no progress";
    case ReplanReason::Blocked: return "blocked";
    case ReplanReason::ConstraintRestored: return "constraint restored";
    case ReplanReason::Deviation: return "deviation";
    case ReplanReason::Period: return "period";
    case ReplanReason::AfterEvasion: return "after evasion";
  }
  return "?";
}

Navigator::Navigator(RobotModel robot, NavigatorParams params, LocalPlannerSettings local,
                     GlobalPlannerSettings global, std::unique_ptr<GlobalPlanner> globalPlanner,
                     std::unique_ptr<LocalPlanner> localPlanner, std::vector<NavigationGoal> goals)
    : robot_(std::move(robot)),
      params_(params),
      local_(std::move(local)),
      global_(std::move(global)),
      globalPlanner_(std::move(globalPlanner)),
      localPlanner_(std::move(localPlanner)),
      tracker_(robot_, local_.controller),
      goals_(std::move(goals)) {
  if (goals_.empty()) throw InputError("navigator", "goals", "needs at least one goal");
  if (!globalPlanner_ || !localPlanner_) throw InputError("navigator", "planners", "both planners are required");
  goalTimes_.assign(goals_.size(), std::numeric_limits<double>::quiet_NaN());
  if (params_.evasion.enabled) evasionPlanner_.emplace(robot_, params_.evasion);
}

Navigator::~Navigator() = default;

std::string Navigator::globalPlannerName() const { return globalPlanner_->name(); }
std::string Navigator::localPlannerName() const { return localPlanner_->name(); }

void Navigator::event(double t, NavigatorEvent::Kind kind, const std::string& detail) {
  events_.push_back({t, kind, detail});
}

void Navigator::stop(double t, const std::string& message) {
  tracker_.clear();
  status_ = NavigatorStatus::Stopped;
  lastError_ = message;
  event(t, NavigatorEvent::Kind::Stopped, message);
}

bool Navigator::goalReached(const TrajectorySample& s, const NavigationGoal& g) const {
  return std::hypot(s.x - g.x, s.y - g.y) <= params_.goal_tolerance_xy &&
         std::fabs(angleDifference(s.yaw, g.yaw)) <= params_.goal_tolerance_yaw &&
         std::hypot(s.vx, s.vy) <= params_.goal_tolerance_speed;
}

void Navigator::updateProgress(const TrajectorySample& state) {
  const auto& samples = plan_.samples();
  if (samples.empty()) return;
  double best = std::numeric_limits<double>::infinity();
  std::size_t bestIndex = progress_;
  double ahead = 0.0;
  for (std::size_t i = progress_; i < samples.size(); ++i) {
    if (i > progress_) ahead += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
    if (ahead > kProgressWindow) break;
    const double d = std::hypot(samples[i].x - state.x, samples[i].y - state.y);
    if (d < best) {
      best = d;
      bestIndex = i;
    }
  }
  progress_ = bestIndex;
  deviation_ = best;
}

bool Navigator::planBlocked(const Costmap& costmap) const {
  const auto& samples = plan_.samples();
  const int threshold = params_.blocked_cost > 0 ? params_.blocked_cost : planThreshold_;
  double along = 0.0;
  for (std::size_t i = progress_; i < samples.size(); ++i) {
    if (i > progress_) along += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
    if (params_.blocked_check_distance > 0.0 && along > params_.blocked_check_distance) break;
    if (params_.blocked_cost > 0 ? costmap.cost(samples[i].x, samples[i].y) >= threshold
                                 : globalPlanner_->sampleBlocked(costmap, samples[i], threshold, planEscape_))
      return true;
  }
  return false;
}

ReplanReason Navigator::replanReason(const TrajectorySample& state, const Costmap& costmap) {
  if (needPlan_ || plan_.empty()) return replans_ == 0 ? ReplanReason::Initial : ReplanReason::NewGoal;
  // Progress checker: moved far enough since the last mark, or stalled for too long?
  if (progressT_ < 0.0 || std::hypot(state.x - progressX_, state.y - progressY_) >= params_.progress_distance) {
    progressX_ = state.x;
    progressY_ = state.y;
    progressT_ = state.t;
  } else if (params_.progress_timeout > 0.0 && state.t - progressT_ >= params_.progress_timeout) {
    progressT_ = state.t;
    event(state.t, NavigatorEvent::Kind::NoProgress,
          "moved less than " + std::to_string(params_.progress_distance) + " m in " +
              std::to_string(params_.progress_timeout) + " s");
    return ReplanReason::NoProgress;
  }
  updateProgress(state);
  if (planBlocked(costmap)) return ReplanReason::Blocked;
  // A plan made with a relaxed constraint (the robot stood too close to something) is replaced by
  // a strict one as soon as the robot is clear.
  if (params_.blocked_cost == 0 && planThreshold_ > globalPlanner_->hardCostThreshold(costmap) &&
      costmap.cost(state.x, state.y) < globalPlanner_->hardCostThreshold(costmap))
    return ReplanReason::ConstraintRestored;
  if (deviation_ > params_.deviation_tolerance) return ReplanReason::Deviation;
  if (params_.replan_period > 0.0 && state.t - planTime_ >= params_.replan_period) return ReplanReason::Period;
  return ReplanReason::None;
}

bool Navigator::replan(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                       ReplanReason reason, CycleRecord& record) {
  GlobalPlanResult result;
  if (!planGlobal(state, costmap, reason, record, result)) return false;
  adoptPlan(state, *costmap, std::move(result), reason);
  return true;
}

bool Navigator::planGlobal(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                           ReplanReason reason, CycleRecord& record, GlobalPlanResult& result) {
  record.replanned = true;
  const std::string why = toString(reason);
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuSeconds();
  std::string error;
  try {
    GlobalPlanRequest request;
    request.costmap = costmap;
    request.start = state;
    request.goal = goals_[goalIndex_];
    request.time_limit = global_.time_limit;
    result = globalPlanner_->plan(request);
    if (!result.solved) error = "global planner failed (" + why + "): " + result.message;
    else if (result.trajectory.empty()) error = "global planner returned an empty trajectory (" + why + ")";
  } catch (const std::exception& e) {
    error = "global planner threw (" + why + "): " + e.what();
  } catch (...) {
    error = "global planner threw a non-standard exception (" + why + ")";
  }
  record.global_s += seconds(t0);
  record.global_cpu_s += threadCpuSeconds() - cpu0;
  if (!error.empty()) {
    ++failures_;
    lastError_ = error;
    event(state.t, NavigatorEvent::Kind::GlobalFailure, error);
    return false;
  }
  return true;
}

void Navigator::adoptPlan(const TrajectorySample& state, const Costmap& costmap, GlobalPlanResult result,
                          ReplanReason reason) {
  // Adopt the plan in absolute time.
  Trajectory plan = std::move(result.trajectory);
  const double shift = state.t - plan.front().t;
  for (auto& s : plan.samples()) s.t += shift;
  plan_ = std::move(plan);
  planThreshold_ = result.cost_threshold > 0 ? result.cost_threshold : globalPlanner_->hardCostThreshold(costmap);
  planEscape_ = result.escape;
  planTime_ = state.t;
  progressX_ = state.x;
  progressY_ = state.y;
  progressT_ = state.t;
  progress_ = 0;
  localGoal_ = 0;
  deviation_ = 0.0;
  needPlan_ = false;
  ++replans_;
  planHistory_.push_back(plan_);
  localPlanner_->reset();
  event(state.t, NavigatorEvent::Kind::Replan, toString(reason));
}

bool Navigator::optimizeLocal(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                              CycleRecord& record) {
  // The horizon: plan samples from the progress point on, up to horizon_distance / horizon_time.
  const auto& samples = plan_.samples();
  LocalPlanRequest request;
  request.costmap = costmap;
  request.start = state;
  request.goal = goals_[goalIndex_];
  request.time_budget = local_.time_budget;
  const double t0 = samples[progress_].t;
  // The band's end (the local goal) stays put until the robot has used up half of the horizon, then
  // moves a full horizon ahead: a goal that slides every cycle would keep re-seeding the band's end.
  const double keep = local_.horizon_step > 0.0 ? local_.horizon_distance - local_.horizon_step : 0.0;
  double along = 0.0, toLocalGoal = -1.0;
  std::size_t last = progress_;
  for (std::size_t i = progress_ + 1; i < samples.size(); ++i) {
    along += std::hypot(samples[i].x - samples[i - 1].x, samples[i].y - samples[i - 1].y);
    if (i == localGoal_) toLocalGoal = along;
    if (along > local_.horizon_distance) break;
    if (local_.horizon_time > 0.0 && samples[i].t - t0 > local_.horizon_time) break;
    last = i;
  }
  if (localGoal_ > progress_ && localGoal_ < samples.size() && toLocalGoal >= keep && localGoal_ <= last)
    last = localGoal_;  // keep the current local goal
  localGoal_ = last;
  request.ends_at_goal = last + 1 == samples.size();
  for (std::size_t i = progress_; i <= last; ++i) {
    TrajectorySample s = samples[i];
    s.t = state.t + (samples[i].t - t0);
    request.reference.append(s);
  }
  const auto start = std::chrono::steady_clock::now();
  const double cpuStart = threadCpuSeconds();
  std::string error;
  LocalPlanResult result;
  try {
    result = localPlanner_->optimize(request);
    if (!result.ok) error = "local planner failed: " + result.message;
    else if (result.band.empty()) error = "local planner returned an empty band";
  } catch (const std::exception& e) {
    error = std::string("local planner threw: ") + e.what();
  } catch (...) {
    error = "local planner threw a non-standard exception";
  }
  record.local_s = seconds(start);
  record.local_cpu_s = threadCpuSeconds() - cpuStart;
  if (!error.empty()) {
    ++failures_;
    lastError_ = error;
    event(state.t, NavigatorEvent::Kind::LocalFailure, error);
    return false;
  }
  // Giving way: a band that meets a moving obstacle's predicted disc (or where it may walk back
  // along its trail) is walked later along the same path when that keeps it clear (YieldTiming.h),
  // as evadeEarly judges the way: the robot slows down for a crossing walker and passes behind it
  // instead of stepping aside and standing there until a whole new plan is clear.
  if (evasionPlanner_ && params_.evasion.give_way && !obstacles_.empty()) {
    const auto clear = [&](const Trajectory& band) {
      return evasionPlanner_->clearOf(band, state.t, obstacles_, params_.evasion.path_margin, false, true);
    };
    if (!clear(result.band)) {
      YieldTimingParams yield;
      yield.horizon = params_.evasion.horizon;
      yield.time_step = params_.evasion.time_step;
      Trajectory later = yieldAlong(result.band, state.t, robot_, yield, clear);
      if (!later.empty()) result.band = std::move(later);
    }
  }
  record.band_duration = result.band.duration();
  const TrajectorySample ahead = result.band.sampleAt(state.t + 1.0);
  record.band_speed = std::hypot(ahead.x - state.x, ahead.y - state.y) / std::min(1.0, std::max(1e-9, result.band.endTime() - state.t));
  tracker_.setBand(std::move(result.band));
  return true;
}

void Navigator::cycleImpl(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                          CycleRecord& record) {
  if (status_ == NavigatorStatus::Arrived) return;
  if (status_ == NavigatorStatus::Dwelling) {
    if (state.t < dwellUntil_) {
      // Holding at a via point is waiting too: out of a moving obstacle's way, back, and the dwell
      // starts again on return.
      std::string note;
      if (costmap && tryEvade(state, *costmap, "dwelling at via point " + std::to_string(goalIndex_), true, note)) {
        needPlan_ = true;
        record.commanding = true;
      }
      return;
    }
    ++goalIndex_;
    needPlan_ = true;
    status_ = NavigatorStatus::Navigating;
  }
  if (goalReached(state, goals_[goalIndex_])) {
    goalTimes_[goalIndex_] = state.t;
    event(state.t, NavigatorEvent::Kind::GoalReached, std::to_string(goalIndex_));
    tracker_.clear();
    if (goalIndex_ + 1 == goals_.size()) {
      status_ = NavigatorStatus::Arrived;
      event(state.t, NavigatorEvent::Kind::Arrived, "");
      return;
    }
    status_ = NavigatorStatus::Dwelling;
    dwellUntil_ = state.t + goals_[goalIndex_].dwell;
    if (goals_[goalIndex_].dwell > 0.0) return;
    ++goalIndex_;
    needPlan_ = true;
    status_ = NavigatorStatus::Navigating;
  }
  if (!costmap) {
    stop(state.t, "no costmap");
    return;
  }
  if (status_ == NavigatorStatus::Evading) {
    evasionCycle(state, costmap, record);
    return;
  }
  const auto checkStart = std::chrono::steady_clock::now();
  const ReplanReason reason = replanReason(state, *costmap);
  record.check_s = seconds(checkStart);
  if (reason == ReplanReason::Blocked) event(state.t, NavigatorEvent::Kind::Blocked, "remaining plan collides in the costmap");
  if (evadeEarly(state, *costmap, reason, record)) return;
  if (reason != ReplanReason::None && !replan(state, costmap, reason, record)) {
    // Keep following the previous plan only when it is still usable.
    if (needPlan_ || reason == ReplanReason::Blocked) {
      stopOrEvade(state, *costmap, record);
      return;
    }
  }
  if (reason != ReplanReason::None) updateProgress(state);
  if (!optimizeLocal(state, costmap, record)) {
    stopOrEvade(state, *costmap, record);
    return;
  }
  status_ = NavigatorStatus::Navigating;
  record.commanding = true;
}

void Navigator::stopOrEvade(const TrajectorySample& state, const Costmap& costmap, CycleRecord& record) {
  const std::string why = lastError_;
  std::string note;
  if (tryEvade(state, costmap, why, true, note)) {
    record.commanding = true;
    return;
  }
  stop(state.t, note.empty() ? why : why + "; " + note);
}

bool Navigator::evadeEarly(const TrajectorySample& state, const Costmap& costmap, ReplanReason reason,
                           CycleRecord& record) {
  // Replans into a walker's lane keep succeeding and keep being blocked again; waiting for one to
  // fail leaves no room to step aside. Evade as soon as a predicted disc will sweep the robot
  // (where it is or where braking ends) and the way it is following meets that disc too; both
  // with the obstacles' trails, so that a walker which may come back along its track (it turns
  // at its end) is stepped away from before the robot stands in its lane.
  if (!evasionPlanner_ || obstacles_.empty()) return false;
  const bool wayBlocked =
      reason == ReplanReason::Blocked ||
      (tracker_.hasBand() &&
       !evasionPlanner_->clearOf(tracker_.band(), state.t, obstacles_, params_.evasion.path_margin, false, true));
  if (!wayBlocked) return false;
  std::string note;
  try {
    if (!evasionPlanner_->threatened(state, obstacles_)) return false;
  } catch (const std::exception&) {
    return false;
  }
  if (!tryEvade(state, costmap, "a moving obstacle will sweep the robot and its way", false, note)) return false;
  record.commanding = true;
  return true;
}

bool Navigator::tryEvade(const TrajectorySample& state, const Costmap& costmap, const std::string& why,
                         bool onlyWhenThreatened, std::string& note) {
  note.clear();
  if (!evasionPlanner_ || obstacles_.empty()) return false;
  try {
    if (onlyWhenThreatened && !evasionPlanner_->threatened(state, obstacles_)) return false;
    EvasionRequest request;
    request.start = state;
    request.obstacles = obstacles_;
    request.preferred = Eigen::Vector2d(goals_[goalIndex_].x, goals_[goalIndex_].y);
    EvasionResult result = evasionPlanner_->plan(costmap, request);
    if (!result.found) {
      note = result.message;
      return false;
    }
    evasion_ = std::move(result);
  } catch (const std::exception& e) {
    note = std::string("evasion planner threw: ") + e.what();
    return false;
  }
  ++evasions_;
  nextEvasionRetry_ = evasion_.arrival;
  tracker_.setBand(evasion_.trajectory);
  status_ = NavigatorStatus::Evading;
  event(state.t, NavigatorEvent::Kind::Evasion, evasion_.message + " (" + why + ")");
  return true;
}

void Navigator::evasionCycle(const TrajectorySample& state, const std::shared_ptr<const Costmap>& costmap,
                             CycleRecord& record) {
  const EvasionParams& p = params_.evasion;
  // The manoeuvre, and the wait at its end, must stay clear of the latest predictions.
  if (!evasionPlanner_->clearOf(evasion_.trajectory, state.t, obstacles_, p.path_margin, true, true)) {
    std::string note;
    if (tryEvade(state, *costmap, "the evasion is no longer clear", false, note)) {
      record.commanding = true;
      return;
    }
    // No better way out: carry on (standing still in the obstacle's path is no better).
    event(state.t, NavigatorEvent::Kind::Evasion, "the evasion is no longer clear, none better: carrying on; " + note);
  }
  record.commanding = true;
  // Arrived: wait, and try a plan every retry period; resume when it keeps clear of the predicted
  // discs over the horizon (the way is clear).
  if (state.t + 1e-9 < nextEvasionRetry_) return;
  nextEvasionRetry_ = state.t + p.retry_period;
  GlobalPlanResult result;
  if (!planGlobal(state, costmap, ReplanReason::AfterEvasion, record, result)) return;
  Trajectory shifted = result.trajectory;
  const double shift = state.t - shifted.front().t;
  for (auto& s : shifted.samples()) s.t += shift;
  // Held at its end too: the plan ends at rest at the goal (or a via point to dwell at).
  if (!evasionPlanner_->clearOf(shifted, state.t, obstacles_, p.margin, true)) return;
  adoptPlan(state, *costmap, std::move(result), ReplanReason::AfterEvasion);
  status_ = NavigatorStatus::Navigating;
  updateProgress(state);
  if (!optimizeLocal(state, costmap, record)) {
    record.commanding = false;
    stopOrEvade(state, *costmap, record);
  }
}

void Navigator::cycle(const TrajectorySample& state, std::shared_ptr<const Costmap> costmap) {
  cycle(state, std::move(costmap), {});
}

void Navigator::cycle(const TrajectorySample& state, std::shared_ptr<const Costmap> costmap,
                      std::vector<PredictedObstacle> obstacles) {
  obstacles_ = std::move(obstacles);
  CycleRecord record;
  record.t = state.t;
  try {
    cycleImpl(state, costmap, record);
  } catch (const std::exception& e) {
    ++failures_;
    stop(state.t, std::string("navigator cycle failed: ") + e.what());
  } catch (...) {
    ++failures_;
    stop(state.t, "navigator cycle failed with a non-standard exception");
  }
  cycles_.push_back(record);
}

BodyVelocity Navigator::command(const TrajectorySample& state) const {
  if ((status_ != NavigatorStatus::Navigating && status_ != NavigatorStatus::Evading) || !tracker_.hasBand()) return {};
  try {
    return tracker_.command(state);
  } catch (...) {
    return {};
  }
}

}  // namespace kinonav
