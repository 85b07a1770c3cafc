#pragma once
/// \file
/// How straight a trajectory walks: the turn it travels and how often its yaw rate reverses. A
/// plan that snakes (the yaw rate overshooting after every turn) travels much more turn than it
/// needs and reverses its yaw rate several times per turn; a straight one reverses only where
/// the route itself bends the other way.

#include "kinonav/trajectory/Trajectory.h"

#include <cstddef>

namespace kinonav {

struct HeadingMetrics {
  double turn_travelled = 0.0;  ///< sum of |yaw_{k+1} - yaw_k| (shorter arc) [rad]
  double net_turn = 0.0;        ///< |end yaw - start yaw| along the shorter arc [rad]
  double length = 0.0;          ///< planar path length [m]
  /// Sign changes of the yaw rate, counting only samples with |wz| above the dead band (a rate
  /// that passes through the band to the other side is one reversal).
  std::size_t yaw_rate_reversals = 0;
  /// turn_travelled per metre of path (0 for a path shorter than 1 mm).
  double turnPerMetre() const { return length > 1e-3 ? turn_travelled / length : 0.0; }
  /// yaw_rate_reversals per metre of path (0 for a path shorter than 1 mm).
  double reversalsPerMetre() const { return length > 1e-3 ? yaw_rate_reversals / length : 0.0; }
};

/// Measures \p trajectory over its own samples (sample it finely enough that no turn of more than
/// pi happens between two samples). \p deadBand >= 0 [rad/s]; throws std::invalid_argument otherwise.
HeadingMetrics measureHeading(const Trajectory& trajectory, double deadBand = 0.05);

}  // namespace kinonav
