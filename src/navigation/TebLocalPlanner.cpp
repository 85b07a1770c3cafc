#include "kinonav/navigation/TebLocalPlanner.h"

#include "kinonav/collision/FootprintChecker.h"

#include <sstream>

namespace kinonav {

TebLocalPlanner::TebLocalPlanner(RobotModel robot, TebConfig config, double samplePeriod, double safetyHorizon)
    : robot_(std::move(robot)),
      config_(config),
      samplePeriod_(samplePeriod),
      safetyHorizon_(safetyHorizon),
      teb_(std::make_unique<TebOptimizer>(robot_, config_)) {}

std::string TebLocalPlanner::name() const { return std::string("teb_") + toString(teb_->model()); }

void TebLocalPlanner::reset() {
  teb_ = std::make_unique<TebOptimizer>(robot_, config_);
  lastCostmap_ = nullptr;
}

LocalPlanResult TebLocalPlanner::optimize(const LocalPlanRequest& r) {
  LocalPlanResult out;
  if (r.reference.empty()) {
    out.message = "empty reference";
    return out;
  }
  if (r.costmap.get() != lastCostmap_) {
    teb_->setCostmap(*r.costmap);
    lastCostmap_ = r.costmap.get();
  }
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
  out.band = teb_->resampled(samplePeriod_);
  if (out.band.empty()) {
    out.message = "the optimizer returned no band";
    return out;
  }
  // Safety: the footprint along the first seconds of the band against the costmap's obstacles.
  const FootprintChecker checker(*r.costmap, robot_);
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
