#pragma once
// Stand-in planners for navigation tests: a straight-line global planner (optionally throwing) and
// a local planner whose band is its reference, so that the loop is tested without the real planners.

#include "kinonav/common/Angles.h"
#include "kinonav/navigation/GlobalPlanner.h"
#include "kinonav/navigation/LocalPlanner.h"
#include "kinonav/robot/RobotModel.h"

#include "BoxRobot.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav::test {

inline RobotModel testRobot() {
  RobotModel r;
  r.name = "test";
  r.max_vel_x = 0.75;
  r.max_vel_x_backwards = 0.1;
  r.max_vel_y = 0.2;
  r.max_vel_theta = 0.7;
  r.max_vel_trans = 0.75;
  r.acc_lim_x = 1.0;
  r.acc_lim_y = 0.17;
  r.acc_lim_theta = 0.52;
  r.footprint = boxFootprint();
  return r;
}

/// Straight line to the goal, rest to rest, trapezoidal speed (0.5 m/s, 0.5 m/s^2), facing along it.
class StraightLinePlanner : public GlobalPlanner {
public:
  int calls = 0;
  std::string name() const override { return "straight_line"; }
  GlobalPlanResult plan(const GlobalPlanRequest& r) override {
    ++calls;
    GlobalPlanResult out;
    const double dx = r.goal.x - r.start.x, dy = r.goal.y - r.start.y;
    const double length = std::hypot(dx, dy);
    const double v = 0.5, a = 0.5;
    const double ta = std::min(v / a, std::sqrt(length / a));
    const double vPeak = a * ta;
    const double cruise = std::max(0.0, (length - a * ta * ta) / vPeak);
    const double total = 2 * ta + cruise;
    const double yaw = length > 1e-9 ? std::atan2(dy, dx) : r.goal.yaw;
    for (double t = 0.0;; t += 0.05) {
      const double tc = std::min(t, total);
      double s, sv;
      if (tc < ta) {
        s = 0.5 * a * tc * tc;
        sv = a * tc;
      } else if (tc < ta + cruise) {
        s = 0.5 * a * ta * ta + vPeak * (tc - ta);
        sv = vPeak;
      } else {
        const double td = tc - ta - cruise;
        s = 0.5 * a * ta * ta + vPeak * cruise + vPeak * td - 0.5 * a * td * td;
        sv = vPeak - a * td;
      }
      TrajectorySample p;
      p.t = tc;
      const double u = length > 1e-9 ? s / length : 1.0;
      p.x = r.start.x + u * dx;
      p.y = r.start.y + u * dy;
      p.yaw = tc >= total ? r.goal.yaw : yaw;
      p.vx = length > 1e-9 ? sv * dx / length : 0.0;
      p.vy = length > 1e-9 ? sv * dy / length : 0.0;
      out.trajectory.append(p);
      if (tc >= total) break;
    }
    out.solved = true;
    return out;
  }
};

/// Fails by throwing after \p succeed successful plans.
class ThrowingPlanner : public StraightLinePlanner {
public:
  explicit ThrowingPlanner(int succeed) : succeed_(succeed) {}
  GlobalPlanResult plan(const GlobalPlanRequest& r) override {
    if (calls >= succeed_) {
      ++calls;
      throw std::runtime_error("planner exploded on purpose");
    }
    return StraightLinePlanner::plan(r);
  }

private:
  int succeed_;
};

/// The band is the reference, re-timed from the cycle and rotated to the goal heading at the end.
class CopyBand : public LocalPlanner {
public:
  std::string name() const override { return "copy"; }
  LocalPlanResult optimize(const LocalPlanRequest& r) override {
    LocalPlanResult out;
    out.band = r.reference;
    if (r.ends_at_goal) {
      TrajectorySample end = out.band.back();
      end.yaw = r.goal.yaw;
      end.t += 1.0 + std::fabs(angleDifference(r.goal.yaw, out.band.back().yaw)) / 0.5;
      end.vx = end.vy = 0.0;
      out.band.append(end);
    }
    out.ok = true;
    return out;
  }
};

}  // namespace kinonav::test
