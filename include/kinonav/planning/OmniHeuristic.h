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
///   T >= the caller's obstacle-aware bound (geodesic distance / v_planar).
/// Yaw wrap-around: a trajectory ends on one equivalent goal yaw, yaw_goal + 2 pi k, i.e. a turn
/// d + 2 pi k with d = the wrapped difference in (-pi, pi]. The two nearest (d, and d - 2 pi sign d)
/// are bounded by the 3-axis OBVP with their own T_min; every other one turns at least 2 pi + |d|,
/// and is bounded by the 2-axis (x, y) OBVP with T >= (2 pi + |d|) / max_vel_theta (yaw effort >= 0).
/// The heuristic is the least of the three. With a free goal yaw it is the 2-axis bound.

#include "kinonav/planning/Obvp.h"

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
  /// \p rho > 0, speeds > 0.
  OmniHeuristic(double rho, double maxPlanarSpeed, double maxYawRate);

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

  double rho_, vPlanar_, wMax_;
};

}  // namespace kinonav
