#pragma once
/// \file
/// Turn-walk-turn analytic expansion of Kinodynamic A*'s omni model: face the goal, walk to it
/// forward along the straight line, turn to the goal yaw at rest. The motion a person would
/// draw for a legged robot that walks fast only forwards, and the one the cubic shot (OmniShot)
/// cannot express (its yaw and position axes are independent cubics, so long shots crab or snake).
///
/// Three stages, every piece a constant body-frame control (an exact OmniMotion primitive):
///  1. align: the yaw goes from (yaw0, wz0) to (psi, 0) by a QuantizedRamp within acc_lim_theta
///     and max_vel_theta; meanwhile the lateral body velocity is braked to 0 at acc_lim_y and a
///     backward one to 0 at acc_lim_x; a forward body velocity is held (the robot walks an arc
///     while it turns; a_b = 0 at constant body velocity) or braked to 0 (turn on the spot).
///     psi is the direction from the stage's end to the goal: found by fixed-point iteration
///     (exact in one step when the robot does not move while it turns).
///  2. walk: body velocity (v, 0), yaw rate 0, so the robot moves on the straight line along psi;
///     v from the held speed to rest by a QuantizedRamp within acc_lim_x and max_vel_x (and
///     max_vel_trans).
///  3. turn: from psi to the goal yaw (the nearer way round) at rest, a QuantizedRamp in yaw;
///     none when the goal yaw is free.
/// All durations are whole propagation steps. The caller checks each piece (limits, collision)
/// and the end against the goal's tolerances.

#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniPieces.h"

#include <vector>

namespace kinonav {

class OmniLineShot {
public:
  /// \p step > 0: the propagation step every piece's duration is a multiple of.
  OmniLineShot(const OmniMotion& motion, double step);

  /// The pieces from \p x (x, y, yaw, vx, vy, wz) to \p goal; \p keepSpeed holds a forward body
  /// velocity through the align stage instead of braking it. false when there is none: the goal
  /// closer than 1 cm, a start too fast to stop in the distance, or the align stage's heading not
  /// converging to within 1 mm of lateral miss at the goal.
  bool plan(const double* x, const OmniTarget& goal, bool keepSpeed, std::vector<OmniPiece>& pieces) const;

  /// The end state of \p pieces from \p x (OmniMotion::integrate piece by piece).
  static void endOf(const double* x, const std::vector<OmniPiece>& pieces, double* end);

private:
  /// Appends the align stage to face the unwrapped heading \p psi.
  bool align(const double* x, double psi, bool keepSpeed, std::vector<OmniPiece>& pieces) const;

  const OmniMotion* motion_;
  double step_;
};

}  // namespace kinonav
