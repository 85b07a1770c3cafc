#pragma once
/// \file
/// One measure for every planner's result: a timed trajectory judged against a costmap and the
/// kinodynamic limits of the front end's double integrator (paper §III): executed duration, effort
/// J (eq. 4), the kinodynamic cost J + rho T + rho_c J_c (eq. 5, 13), length, clearance, limit
/// violations and a collision-free flag. Used by the benchmark harness for control and geometric
/// planners alike (the latter after time parameterisation).

#include "kinonav/map/Costmap.h"
#include "kinonav/trajectory/Trajectory.h"

#include <ompl/control/PathControl.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstddef>
#include <cstdint>

namespace kinonav {

class FootprintChecker;
struct SpeedLimits;
struct TimeParameterizationOptions;

/// How a trajectory is measured.
struct TrajectoryMetricsOptions {
  double rho = 1.0;    ///< time weight of eq. 5 (>= 0)
  double rho_c = 1.0;  ///< soft collision weight of eq. 13 (>= 0)
  /// Limits of the double integrator: total speed |v| <= max_speed, per world axis |a_x|, |a_y| <=
  /// max_acceleration (makeControlSetup's bounds). 0 = not checked (violation reported as 0).
  double max_speed = 0.0;
  double max_acceleration = 0.0;
  /// Centre check (no footprint): a sample collides when its cell cost is >= cost_threshold
  /// (253 = inscribed, the planners' hard constraint).
  std::uint8_t cost_threshold = costs::kInscribed;
  /// When set, collisions and clearance are the footprint's at the sample's yaw instead.
  const FootprintChecker* footprint = nullptr;
  /// Footprint clearance is computed up to this distance [m] (FootprintChecker::clearance).
  double max_clearance = 5.0;
  /// Largest path distance [m] between two collision / clearance checks (unless two consecutive
  /// samples are farther apart); 0 = a quarter of the costmap resolution.
  double check_spacing = 0.0;
};

/// Measures of one trajectory. Integrals use the trapezoid rule over the trajectory's own samples,
/// so sample finely (the builders below default to 1 ms).
struct TrajectoryMetrics {
  double duration = 0.0;          ///< T [s]
  double effort = 0.0;            ///< J = integral |a|^2 dt (eq. 4)
  double soft_cost = 0.0;         ///< J_c = integral F(p) |v| dt (eq. 13, 18), without rho_c
  double kinodynamic_cost = 0.0;  ///< J + rho T + rho_c J_c
  double length = 0.0;            ///< path length [m]
  double min_clearance = 0.0;     ///< least distance to an obstacle (centre: costmap distance; footprint: capped)
  double max_speed = 0.0;         ///< largest |v| [m/s]
  double max_acceleration = 0.0;  ///< largest per-axis |a| [m/s^2]
  double speed_violation = 0.0;         ///< max(0, max_speed - limit)
  double acceleration_violation = 0.0;  ///< max(0, max_acceleration - limit)
  bool collision_free = true;
  std::size_t collision_checks = 0;  ///< poses checked
  std::size_t collisions = 0;        ///< poses in collision
};

/// Measures \p trajectory (at least one sample). Throws std::invalid_argument for an empty
/// trajectory or negative weights / limits.
TrajectoryMetrics measureTrajectory(const Trajectory& trajectory, const Costmap& costmap,
                                    const TrajectoryMetricsOptions& options);

/// The executed trajectory of a double-integrator control path (toTrajectory every \p dt seconds).
Trajectory controlPathTrajectory(const ompl::control::PathControl& path, double dt = 1e-3, double initialYaw = 0.0);
/// The executed trajectory of a geometric path: TimeParameterization under \p limits, sampled every
/// options.sample_period seconds. Its yaw follows the path's tangent, except on SE(2) paths, whose
/// own yaw is kept: interpolated (along the shorter arc) between the path's states at the same
/// fraction of the path's length.
Trajectory geometricPathTrajectory(const ompl::geometric::PathGeometric& path, const SpeedLimits& limits,
                                   const TimeParameterizationOptions& options);

}  // namespace kinonav
