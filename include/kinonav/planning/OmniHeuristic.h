#pragma once
/// \file
/// Heuristic of Kinodynamic A*'s omni planning model: a lower bound of effort + rho T (eq. 5, 8
/// with the world-frame effort of OmniMotion::effort) from a state to the goal.
///
/// Why it is a lower bound. The omni cost of a trajectory of duration T is integral (|a_w|^2 +
/// alpha^2) dt + rho T, the cost of the double integrator over the three world axes (x, y, yaw)
/// for the same motion. The OBVP (eq. 9-11) over those three axes gives the least such cost of ANY
/// trajectory of duration T between the two states, limits or not; so J*(T_min) = min over T >=
/// T_min of it bounds every omni trajectory that needs at least T_min. Every feasible trajectory
/// needs
///   T >= |dp| / v_planar  (v_planar = the largest planar speed the body limit box allows,
///                          OmniLimits::maxPlanarSpeed),
///   T >= |dyaw_k| / max_vel_theta  (dyaw_k the turn to the goal yaw equivalent it ends on),
///   T >= the caller's obstacle-aware bound (geodesic distance / v_planar),
///   T >= the heading bound below.
/// Heading bound. At a heading beta off the direction of the goal the robot's velocity along that
/// direction is at most h(beta), the support function of the body velocity box (forward,
/// backward, lateral; capped at max_vel_trans). Take hbar(b) = max of h over |beta| >= b (non-
/// increasing) and G(b) its integral from 0 to b (tabulated on 256 bins, each bin holding the
/// envelope's value at its lower edge, so the table is above the true G). The heading is
/// at least b0 - w t off the goal direction at time t (b0 the start's offset, w = max_vel_theta)
/// and at least bg - w (T - t) (bg the goal yaw's offset; 0 when the yaw is free), so the distance
/// covered while either turn lasts is at most G(b0) / w + G(bg) / w, and at most hbar(0) per second
/// after; the least T that covers |dp| under that is a lower bound (when the two turns would
/// overlap, the bound of each turn alone).
/// Yaw wrap-around: a trajectory ends on one equivalent goal yaw, yaw_goal + 2 pi k, i.e. a turn
/// d + 2 pi k with d = the wrapped difference in (-pi, pi]. The two nearest (d, and d - 2 pi sign d)
/// are bounded by the 3-axis OBVP with their own T_min; every other one turns at least 2 pi + |d|,
/// and is bounded by the 2-axis (x, y) OBVP with T >= (2 pi + |d|) / max_vel_theta (yaw effort >= 0).
/// The heuristic is the least of the three. With a free goal yaw it is the 2-axis bound.

#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/OmniMotion.h"

#include <array>

namespace kinonav {

/// The goal as the heuristic and the shot see it (the goal velocity usually rest).
struct OmniTarget {
  double x = 0.0, y = 0.0, yaw = 0.0;
  bool yaw_free = false;
  double vx = 0.0, vy = 0.0, wz = 0.0;
  bool velocity_free = false;
};

class OmniHeuristic {
public:
  /// \p rho > 0; the limits' speeds > 0.
  OmniHeuristic(double rho, const OmniLimits& limits);

  /// The heading bound on the duration (see the file comment) for a straight-line distance \p
  /// distance and heading offsets \p startOffset, \p goalOffset in [0, pi] from its direction.
  double headingMinDuration(double distance, double startOffset, double goalOffset) const;

  /// Lower bound from state \p x (x, y, yaw, vx, vy, wz) to \p goal; \p minPlanarDuration is a
  /// further bound on the duration from elsewhere (obstacles), 0 if none.
  double lowerBound(const double* x, const OmniTarget& goal, double minPlanarDuration = 0.0) const;

  /// The 3-axis OBVP to the nearest equivalent goal yaw (T >= its T_min): the shot aims there.
  /// \p goalYawUnwrapped receives that yaw as x's yaw + the turn d.
  ObvpResult nearestObvp(const double* x, const OmniTarget& goal, double minPlanarDuration,
                         double& goalYawUnwrapped) const;

private:
  double planarMinDuration(const double* x, const OmniTarget& goal, double minPlanarDuration) const;
  ObvpResult axes3(const double* x, const OmniTarget& goal, double turn, double minDuration) const;
  ObvpResult axes2(const double* x, const OmniTarget& goal, double minDuration) const;

  /// Integral of the envelope hbar from 0 to \p b, and its inverse.
  double envelopeIntegral(double b) const;
  double envelopeIntegralInverse(double y) const;
  double turnDuration(double distance, double offset) const;

  static constexpr int kBins = 256;
  double rho_, vPlanar_, wMax_;
  std::array<double, kBins> envelope_{};      ///< hbar at each bin's lower edge
  std::array<double, kBins + 1> integral_{};  ///< G at each bin edge
};

}  // namespace kinonav
