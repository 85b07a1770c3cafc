#pragma once
/// \file
/// Turn-while-walking analytic expansion of Kinodynamic A*'s omni model (the Dubins-like shot of
/// Nav2 Smac's analytic expansion, for a robot whose yaw rate ramps within acc_lim_theta): turn
/// towards a heading psi while walking, walk straight along psi, turn to the goal yaw while
/// walking, and walk the final straight along the goal yaw to rest on the goal.
///
/// The body's three axes are planned apart (a_b = 0 holds a body velocity on an arc, OmniMotion),
/// every piece an exact OmniMotion primitive of whole propagation steps:
///  - forward ux: from the start's forward speed to the turning speed v in the fewest whole steps
///    at |ux| <= acc_lim_x, v held until the final straight (a hold of psi long enough is walked at
///    the walking speed: up from v after the first turn, down to v before the second), then a
///    QuantizedRamp from v over the final straight's length L_f to rest (within max_vel_x,
///    max_vel_trans);
///  - lateral uy: the start's lateral velocity braked to 0 at acc_lim_y;
///  - yaw alpha: a QuantizedRamp from (yaw0, wz0) to (psi, 0), psi held for H (whole steps), a
///    QuantizedRamp from psi to the goal yaw (the nearer way round; none for a free goal yaw).
/// The final straight starts when all three are done (the robot then walks at v along the goal
/// yaw with no lateral velocity and no yaw rate), so L_f is the along-track distance from there to
/// the goal, and the cross-track miss c(psi, H) must vanish. The unknowns (psi, H) are solved by
/// Newton's method on (c, L_f - L_t) with H continuous, L_t = v^2 / (2 acc_lim_x) + 0.3 s v (the
/// shortest final straight that brakes from v, and a margin for rounding H and the turns), the derivative in H
/// being v (cos psi, sin psi) and the one in psi a finite difference; then H is rounded to whole
/// steps, the turns' phase durations are fixed (those of turns 0.01 rad longer, so that their
/// accelerations have room), and psi alone solves c = 0 (the turns' accelerations follow psi
/// continuously, QuantizedRamp's rounding no longer switching). With a free goal yaw there is no second turn and H = 0 (the
/// straight along psi is the final one). The turning radius is v / max_vel_theta at the peak yaw
/// rate: a lower v turns tighter.
///
/// Newton's method gives up early where its heading steps bounce: a step clamped to the largest
/// heading step (0.4 rad) against the direction of the step before, itself clamped, ends the shot
/// with a free goal yaw; with a goal yaw, the third such reversal in a row does. There the miss
/// jumps by metres between the two sides of the iterate (a turn the speed v cannot walk, the
/// quantized turns) and the iterations ran on to the limit of 16 without converging: on the
/// bench_micro omni anytime queries (4 pairs a map) the shots that failed so took half of all the
/// shot's evaluations, and of the 20 000 that bounced so, 2 (goal yaw given) would have ended in a
/// plan after the full 16 iterations (none with a free goal yaw). The pieces of every plan are
/// those of the shot without the early end, bit for bit.
///
/// Lateral miss at the goal below 1 mm (the caller's goal test decides); the caller checks each
/// piece (limits, collision). An object reuses its buffers across calls of plan(): one object per
/// thread.

#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/OmniMotion.h"
#include "kinonav/planning/OmniPieces.h"

#include <cstddef>
#include <vector>

namespace kinonav {

class OmniArcShot {
public:
  /// \p step > 0: the propagation step every piece's duration is a multiple of.
  OmniArcShot(const OmniMotion& motion, double step);

  /// The pieces from \p x (x, y, yaw, vx, vy, wz) to \p goal (at rest) with the turns walked at
  /// forward speed \p speed (> 0, at most the walking speed min(max_vel_x, max_vel_trans)).
  /// false when there is none: the goal closer than 1 cm, a backward start, Newton's method not
  /// converging, a final straight too short to brake on.
  bool plan(const double* x, const OmniTarget& goal, double speed, std::vector<OmniPiece>& pieces) const;

  /// The walking speed min(max_vel_x, max_vel_trans).
  double walkingSpeed() const;

  /// How many calls of plan() gave up because the heading steps bounced (see the file comment).
  std::size_t bounced() const { return bounced_; }
  /// Whether Newton's method gives up where its heading steps bounce (default true); false runs
  /// every shot to the iteration limit (the rule's reference in its tests).
  void setGiveUpOnBounce(bool giveUp) { giveUpOnBounce_ = giveUp; }

  /// The turning speeds the analytic expansion tries, in order, as fractions of the walking speed
  /// (at 0.75 m/s and 0.7 rad/s: turning radii 1.07, 0.75 and 0.48 m).
  static constexpr double kSpeedFractions[] = {1.0, 0.7, 0.45};

private:
  /// The two turns' phase durations, held fixed while the heading is refined.
  struct TurnShapes {
    std::vector<RampPhase> first, second;
  };
  /// The buffers of plan()'s evaluations, kept between them (no allocation per evaluation).
  struct Scratch {
    OmniAxisProfile ax, ay, yaw;
    std::vector<RampPhase> second, ramp;
    std::vector<double> cuts;
    std::vector<OmniPiece> pieces;
    TurnShapes shapes;
  };
  /// The pieces up to the final straight for heading \p psi (unwrapped) and hold \p hold, and
  /// their end \p end; the turns as QuantizedRamps, or with the durations of \p shapes when given
  /// (then continuous in psi); false when a ramp has none.
  bool approach(const double* x, const OmniTarget& goal, double psi, double hold, double speed,
                const TurnShapes* shapes, std::vector<OmniPiece>& pieces, double* end) const;
  /// Duration of the speed-up from \p speed to the walking speed (whole steps; 0 at it).
  double speedUpDuration(double speed) const;
  /// The shortest hold walked at the walking speed (infinity when \p speed is it).
  double holdToSpeedUp(double speed) const;
  /// Cross-track miss \p cross and along-track distance \p along of the goal from \p end along its yaw.
  static void miss(const double* end, const OmniTarget& goal, double& cross, double& along);

  const OmniMotion* motion_;
  double step_;
  mutable Scratch scratch_;
  mutable std::size_t bounced_ = 0;
  bool giveUpOnBounce_ = true;
};

}  // namespace kinonav
