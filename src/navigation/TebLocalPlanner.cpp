#include "kinonav/navigation/TebLocalPlanner.h"

#include "kinonav/common/Angles.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>

namespace kinonav {

namespace {
/// The cells of \p costmap's grid inside [lo, hi] (cell-aligned, clipped to the grid).
CellBox windowCells(const Costmap& costmap, const Eigen::Vector2d& lo, const Eigen::Vector2d& hi) {
  const OccupancyGrid& g = costmap.grid();
  int x0, y0, x1, y1;
  g.worldToCell(lo.x(), lo.y(), x0, y0);
  g.worldToCell(hi.x(), hi.y(), x1, y1);
  return {std::clamp(x0, 0, g.width() - 1), std::clamp(y0, 0, g.height() - 1), std::clamp(x1, 0, g.width() - 1),
          std::clamp(y1, 0, g.height() - 1)};
}

OccupancyGrid cellsOf(const OccupancyGrid& g, const CellBox& box) {
  OccupancyGrid sub(box.x1 - box.x0 + 1, box.y1 - box.y0 + 1, g.resolution(), g.originX() + box.x0 * g.resolution(),
                    g.originY() + box.y0 * g.resolution());
  for (int cy = box.y0; cy <= box.y1; ++cy)
    for (int cx = box.x0; cx <= box.x1; ++cx) sub.set(cx - box.x0, cy - box.y0, g.at(cx, cy));
  sub.source = g.source;
  return sub;
}

/// The part \p box of \p costmap's grid, as a costmap of its own.
std::shared_ptr<const Costmap> crop(const Costmap& costmap, const RobotModel& robot, const CellBox& box) {
  return std::make_shared<const Costmap>(cellsOf(costmap.grid(), box), robot, costmap.params());
}

/// The same window \p box of \p costmap, computed from \p window (cut from costmap's base) around
/// what changed since the base.
std::shared_ptr<const Costmap> followChanges(const Costmap& window, const Costmap& costmap, const CellBox& box) {
  std::vector<CellBox> changed;
  for (const CellBox& c : costmap.changedSinceBase()) {
    const CellBox inWindow{std::max(c.x0, box.x0) - box.x0, std::max(c.y0, box.y0) - box.y0,
                           std::min(c.x1, box.x1) - box.x0, std::min(c.y1, box.y1) - box.y0};
    if (!inWindow.empty()) changed.push_back(inWindow);
  }
  return std::make_shared<const Costmap>(window, cellsOf(costmap.grid(), box), std::move(changed));
}
}  // namespace

bool TebLocalPlanner::hesitates(const Trajectory& band, const TrajectorySample& start) const {
  const double T = kHesitationWindow;
  if (band.empty() || band.endTime() < start.t + 2.0 * T) return false;  // arriving: slow is right
  if (std::hypot(start.vx, start.vy) > kAtRestSpeed || std::fabs(start.wz) > kAtRestSpeed) return false;
  // A quarter of what the acceleration limits allow from rest within T.
  const double move = 0.25 * 0.5 * std::min(robot_.acc_lim_x, robot_.max_vel_x / T) * T * T;
  const double turn = 0.25 * 0.5 * robot_.acc_lim_theta * T * T;
  const TrajectorySample a = band.sampleAt(start.t + T);
  return std::hypot(a.x - start.x, a.y - start.y) < move && std::fabs(angleDifference(a.yaw, start.yaw)) < turn;
}

TebLocalPlanner::TebLocalPlanner(RobotModel robot, TebConfig config, double samplePeriod, double safetyHorizon,
                                 double windowMargin, bool retime)
    : robot_(std::move(robot)),
      config_(config),
      samplePeriod_(samplePeriod),
      safetyHorizon_(safetyHorizon),
      windowMargin_(windowMargin),
      retime_(retime),
      teb_(std::make_unique<TebOptimizer>(robot_, config_)) {}

Trajectory TebLocalPlanner::retimedBand(const TrajectorySample& start, bool endsAtRest) const {
  const TimedElasticBand& band = teb_->band();
  if (band.segmentCount() == 0) return {};
  std::vector<TimedElasticBand::Pose> poses;
  for (std::size_t i = 0; i < band.poseCount(); ++i) poses.push_back(band.pose(i));
  std::vector<double> dwells(band.segmentCount(), 0.0);
  for (std::size_t i = 0; i < band.segmentCount(); ++i)
    if (band.isDwell(i)) dwells[i] = band.dt(i);  // a dwell's time is the task's, not the limits'
  // The band's start velocity in the first pose's frame (the robot's own heading): the measured
  // one with the small mismatch the tracker absorbs taken out (absorbStartMismatch, TebOptimizer::startVelocity).
  const BodyVelocity startVelocity = teb_->startVelocity();
  const std::optional<BodyVelocity> goal = endsAtRest ? std::optional<BodyVelocity>(BodyVelocity{}) : std::nullopt;
  // The band's own poses (not a finer subdivision): its accelerations are measured between
  // consecutive segments (eq. 23, velocities at mid-times), as the profile handed on moves.
  const std::vector<double> dt = fastestIntervals(poses, teb_->limits(), startVelocity, goal, config_.dt_min, dwells);
  TimedElasticBand timed = band;
  for (std::size_t i = 0; i < timed.segmentCount(); ++i) timed.dt(i) = dt[i];
  // The same measure the optimizer's result is held to (the TOPP's continuous model differs from it
  // at the corners between segments).
  slowDownToLimits(timed, teb_->limits(), startVelocity, BodyVelocity{}, !endsAtRest);
  if (!(timed.duration() < band.duration() - 1e-6)) return {};
  return BandProfile(timed, startVelocity, BodyVelocity{}, start.t, !endsAtRest).resampled(samplePeriod_);
}

Trajectory TebLocalPlanner::drivenBand(const TrajectorySample& start, bool endsAtRest) const {
  Trajectory band;
  if (retime_) band = retimedBand(start, endsAtRest);
  if (band.empty()) band = teb_->resampled(samplePeriod_);
  return band;
}

std::string TebLocalPlanner::name() const { return std::string("teb_") + toString(teb_->model()); }

void TebLocalPlanner::freshOptimizer() {
  teb_ = std::make_unique<TebOptimizer>(robot_, config_);
  if (window_) teb_->setCostmap(*window_);  // a small window: cheap to set again
}

void TebLocalPlanner::reset() {
  window_.reset();
  freshOptimizer();
  sourceId_ = 0;
  window_.reset();
  haveEnd_ = false;
}

LocalPlanResult TebLocalPlanner::optimize(const LocalPlanRequest& r) {
  LocalPlanResult out;
  if (r.reference.empty()) {
    out.message = "empty reference";
    return out;
  }
  // The window the band needs: the start and the reference, with the margin.
  Eigen::Vector2d lo(r.start.x, r.start.y), hi = lo;
  for (const auto& s : r.reference.samples()) {
    lo = lo.cwiseMin(Eigen::Vector2d(s.x, s.y));
    hi = hi.cwiseMax(Eigen::Vector2d(s.x, s.y));
  }
  const Eigen::Vector2d need(windowMargin_, windowMargin_);
  const bool inside = window_ && (lo - need).cwiseMax(windowLo_) == lo - need && (hi + need).cwiseMin(windowHi_) == hi + need;
  if (r.costmap->id() != sourceId_ || !inside) {
    if (inside && r.costmap->baseId() == sourceId_ && std::isfinite(r.costmap->params().distance_horizon)) {
      // The same window of a costmap computed from the last one: follow what changed in it.
      window_ = followChanges(*window_, *r.costmap, windowCells_);
    } else {
      // A new window, half as large again as needed, so that it lasts several cycles.
      windowLo_ = lo - 1.5 * need;
      windowHi_ = hi + 1.5 * need;
      windowCells_ = windowCells(*r.costmap, windowLo_, windowHi_);
      window_ = crop(*r.costmap, robot_, windowCells_);
    }
    teb_->setCostmap(*window_);
    sourceId_ = r.costmap->id();
  }
  // Warm start only while the band's end stays where it was (the navigator keeps the local goal
  // for several cycles); a moved end starts a fresh band from the reference.
  const Eigen::Vector2d end(r.ends_at_goal ? r.goal.x : r.reference.back().x, r.ends_at_goal ? r.goal.y : r.reference.back().y);
  if (haveEnd_ && (end - lastEnd_).norm() > 1e-6) freshOptimizer();
  lastEnd_ = end;
  haveEnd_ = true;
  TebTask task;
  Trajectory reference = r.reference;
  if (r.ends_at_goal) {
    // The band ends exactly at the goal pose, at rest (the front end stops within its tolerance).
    TrajectorySample end = reference.back();
    end.x = r.goal.x;
    end.y = r.goal.y;
    end.yaw = r.goal.yaw;
    end.vx = end.vy = end.wz = end.ax = end.ay = 0.0;
    if (reference.size() == 1) {
      end.t = reference.back().t + config_.dt_ref;
      reference.append(end);
    } else {
      reference.samples().back() = end;
    }
    task.goal_yaw = r.goal.yaw;
  }
  teb_->replan(reference, r.start, task);
  out.band = drivenBand(r.start, r.ends_at_goal);
  // A warm band that has grown far slower than the plan it follows is dropped for a fresh one: a
  // slow band makes a slow robot (measured: bands of 200 s for a 25 s horizon, the robot crawling
  // until the progress checker replanned). Slow is judged on the band handed on (retimed), not on
  // the optimizer's own intervals: those are a compromise of a few iterations and grow on warm bands
  // that fall back to their start (measured on the demo: 208 of 756 cycles restarted on them, each
  // fresh band braking the walking robot at its start; 41 of 697 on the band handed on).
  // A warm band that hesitates while the robot stands still (it first backs off the kept band's
  // next poses, measured) would hold the robot at rest cycle after cycle: start fresh as well.
  const double planned = reference.back().t - reference.front().t;
  if (teb_->lastReplanWasWarm() &&
      (out.band.duration() > kSlowBandFactor * planned + kSlowBandSlack || hesitates(out.band, r.start))) {
    freshOptimizer();
    teb_->replan(reference, r.start, task);
    out.band = drivenBand(r.start, r.ends_at_goal);
    ++coldRestarts_;
  }
  if (out.band.empty()) {
    out.message = "the optimizer returned no band";
    return out;
  }
  // Safety: the footprint along the first seconds of the band against the costmap's obstacles.
  const FootprintChecker& checker = *teb_->footprintChecker();  // exact, on the window
  if (!checker.inCollision(r.start.x, r.start.y, r.start.yaw)) {
    for (const auto& s : out.band.samples()) {
      if (s.t - r.start.t > safetyHorizon_) break;
      if (checker.inCollision(s.x, s.y, s.yaw)) {
        std::ostringstream os;
        os << "band collides with the costmap " << s.t - r.start.t << " s ahead at (" << s.x << ", " << s.y << ")";
        out.message = os.str();
        return out;
      }
    }
  }
  out.ok = true;
  return out;
}

}  // namespace kinonav
