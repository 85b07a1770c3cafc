#pragma once
/// \file
/// A 1-D move to rest within a speed and an acceleration limit whose phases last whole steps:
/// from velocity v0, cover the signed distance D and stop, in at most three constant-acceleration
/// phases (speed up or down to a peak v_p, hold it, brake to 0).
///
/// The time-optimal profile (bang-coast-bang) switches at arbitrary times; Kinodynamic A*'s
/// pieces must last whole propagation steps (so that PathControl's re-propagation visits the
/// checked states). So each phase's duration is rounded to whole steps near the optimum's (the
/// first up to three more, the hold three fewer to three more, the braking two fewer to two more), and the
/// peak speed and the accelerations that cover D exactly in those durations are solved for:
///   D = v0 T1 / 2 + v_p (T1 / 2 + T2 + T3 / 2),  a1 = (v_p - v0) / T1,  a3 = -v_p / T3,
/// the shortest kept whose |a1|, |a3| <= a_max and v_p <= v_max. The result is at most a few steps slower
/// than the time-optimal profile.

#include <vector>

namespace kinonav {

struct RampPhase {
  double duration = 0.0;      ///< [s], a whole number of steps
  double acceleration = 0.0;  ///< constant over the phase
};

/// The phases (1 to 3; empty when D = 0 and v0 = 0) from v0 over \p distance to rest within
/// |v| <= \p vMax and |a| <= \p aMax, each a whole number of \p step seconds. false when the
/// robot cannot stop within the distance (it moves towards the goal faster than a_max allows to
/// brake in D), |v0| > vMax, or the limits are not > 0.
bool quantizedRamp(double distance, double v0, double vMax, double aMax, double step, std::vector<RampPhase>& phases);

/// The move of quantizedRamp with the phase durations of \p shape (its result for some distance):
/// the peak speed and accelerations that cover \p distance from \p v0 to rest in those durations
/// (continuous in the distance). false when they exceed \p vMax or \p aMax, or \p shape is empty.
bool rampWithDurations(double distance, double v0, const std::vector<RampPhase>& shape, double vMax, double aMax,
                       std::vector<RampPhase>& phases);

/// Duration of the continuous time-optimal move (the bound quantizedRamp rounds up); infinity when
/// it cannot stop within the distance.
double timeOptimalRampDuration(double distance, double v0, double vMax, double aMax);

}  // namespace kinonav
