#pragma once
/// \file
/// The cubic shot of the analytic expansion (AnalyticExpansion) of Kinodynamic A*'s omni model: the
/// OBVP cubic (eq. 9) over (x, y, yaw) to the goal, executed as constant body-frame controls so
/// that every piece is an exact OmniMotion primitive (limits exact, no sampling).
///
/// Before each piece the fixed-time cubic is solved again from the state reached, for the time
/// left (receding horizon), and the piece holds the body acceleration that cubic has at the
/// piece's middle, u = R(yaw)^T a_w - wz S v_b (OmniMotion), clamped into the acceleration box.
/// The pieces therefore track the cubic and correct their own error; whether the last one ends
/// within the goal's tolerances is the caller's goal test.

#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/OmniMotion.h"

#include <functional>

namespace kinonav {

class OmniShot {
public:
  /// Checks and takes one piece: control \p u (3 values) for \p duration from the current state;
  /// writes the piece's end into \p next (6 values). false = refused (limits, collision).
  using Step = std::function<bool(const double* u, double duration, double* next)>;

  explicit OmniShot(const OmniMotion& motion) : motion_(&motion) {}

  /// Cheap test of the cubic from \p x to the goal over \p T: its body-frame velocity and
  /// acceleration at a few times inside the limits (with \p slack, e.g. 1.05 = 5 %).
  bool plausible(const double* x, const OmniTarget& goal, double goalYawUnwrapped, double T, double slack) const;

  /// Runs round(T / piece) pieces of \p piece seconds from \p x; false when a step refuses one.
  bool run(const double* x, const OmniTarget& goal, double goalYawUnwrapped, double T, double piece,
           const Step& step) const;

private:
  /// Body control of the cubic from state \p x (yaw unwrapped as \p yaw) to the goal over \p T, at time \p t.
  void controlAt(const double* x, double yaw, const OmniTarget& goal, double goalYaw, double T, double t,
                 double* u, double* bodyVelocity) const;

  const OmniMotion* motion_;
};

}  // namespace kinonav
