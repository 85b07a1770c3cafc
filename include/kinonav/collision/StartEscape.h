#pragma once
/// \file
/// A start's escape from inside the hard constraint. A robot the constraint forbids where it stands
/// (an obstacle came close, an evasion ended near a wall) and that is still moving cannot keep to
/// "never closer than now" to the centimetre: it drifts on while it brakes, and a search's
/// primitives can only approximate the braking. As move_base and Nav2's NavFn clear the robot's own
/// cells before they plan, the hard constraint is relaxed near the start only: within `radius` of
/// (x, y) a centre is valid below `cost_threshold` (at most 253: the footprint's inscribed disc is
/// clear, never a collision), elsewhere the problem's own threshold holds.

#include "kinonav/map/Costmap.h"

#include <algorithm>
#include <cstdint>

namespace kinonav {

struct StartEscape {
  double x = 0.0, y = 0.0;
  double radius = 0.0;  ///< [m]; 0 = no escape
  std::uint8_t cost_threshold = costs::kInscribed;

  /// Whether a centre at (px, py) is in the escape disc.
  bool contains(double px, double py) const {
    const double dx = px - x, dy = py - y;
    return radius > 0.0 && dx * dx + dy * dy <= radius * radius;
  }
  /// The threshold a centre at (px, py) is held to, given the problem's own \p base.
  std::uint8_t thresholdAt(double px, double py, std::uint8_t base) const {
    return contains(px, py) ? std::max(base, cost_threshold) : base;
  }
};

}  // namespace kinonav
