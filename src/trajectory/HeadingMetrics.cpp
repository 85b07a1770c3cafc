#include "kinonav/trajectory/HeadingMetrics.h"

#include "kinonav/common/Angles.h"

#include <cmath>
#include <stdexcept>

namespace kinonav {

HeadingMetrics measureHeading(const Trajectory& trajectory, double deadBand) {
  if (!(deadBand >= 0.0)) throw std::invalid_argument("measureHeading: deadBand must be >= 0");
  HeadingMetrics m;
  const auto& s = trajectory.samples();
  if (s.empty()) return m;
  m.net_turn = std::fabs(angleDifference(s.back().yaw, s.front().yaw));
  int lastSign = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (k > 0) {
      m.turn_travelled += std::fabs(angleDifference(s[k].yaw, s[k - 1].yaw));
      m.length += std::hypot(s[k].x - s[k - 1].x, s[k].y - s[k - 1].y);
    }
    if (std::fabs(s[k].wz) <= deadBand) continue;
    const int sign = s[k].wz > 0.0 ? 1 : -1;
    if (lastSign != 0 && sign != lastSign) ++m.yaw_rate_reversals;
    lastSign = sign;
  }
  return m;
}

}  // namespace kinonav
