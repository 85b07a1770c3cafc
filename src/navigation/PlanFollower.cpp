#include "kinonav/navigation/PlanFollower.h"

#include "kinonav/common/Angles.h"

#include <cmath>

namespace kinonav {

LocalPlanResult PlanFollower::optimize(const LocalPlanRequest& r) {
  LocalPlanResult out;
  if (r.reference.empty()) {
    out.message = "empty reference";
    return out;
  }
  // The band starts at the robot (as a TEB band does), then follows the reference.
  TrajectorySample first = r.start;
  first.t = r.reference.front().t;
  out.band.append(first);
  for (std::size_t i = 1; i < r.reference.size(); ++i) out.band.append(r.reference.samples()[i]);
  if (r.ends_at_goal) {
    // Stop at the goal, then turn on the spot at half the yaw-rate limit.
    TrajectorySample end = out.band.back();
    end.x = r.goal.x;
    end.y = r.goal.y;
    end.vx = end.vy = end.ax = end.ay = end.wz = 0.0;
    const double turn = std::fabs(angleDifference(r.goal.yaw, out.band.back().yaw));
    const double rate = robot_.max_vel_theta > 0.0 ? 0.5 * robot_.max_vel_theta : 0.3;
    end.t += 0.5 + turn / rate;
    end.yaw = r.goal.yaw;
    out.band.append(end);
  }
  // Yaw rates from the headings, so that the tracker feeds the turn forward.
  auto& s = out.band.samples();
  for (std::size_t i = 0; i + 1 < s.size(); ++i) s[i].wz = angleDifference(s[i + 1].yaw, s[i].yaw) / (s[i + 1].t - s[i].t);
  s.back().wz = 0.0;
  out.ok = true;
  return out;
}

}  // namespace kinonav
