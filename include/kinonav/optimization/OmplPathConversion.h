#pragma once
/// \file
/// Any OMPL plan as TEB input: control paths (timed by their control durations) and geometric paths
/// over (x, y, vx, vy) real-vector states, R^2 states or SE(2) states (Dubins, Reeds-Shepp included).

#include "kinonav/trajectory/Trajectory.h"

#include <optional>

namespace ompl {
namespace control {
class PathControl;
}
namespace geometric {
class PathGeometric;
}
}  // namespace ompl

namespace kinonav {

/// A path's samples and what they mean.
struct OmplPathSamples {
  Trajectory trajectory;
  bool timed = false;        ///< sample times are a real timing (else only the geometry counts)
  bool has_heading = false;  ///< yaw comes from SE(2) states (else it is the direction of travel)
};

/// Control path: times from the control durations. 4-D states (x, y, vx, vy) are subdivided every
/// \p maxStep seconds by cubic Hermite interpolation (exact for the double integrator's constant
/// accelerations) with the controls as accelerations when they are 2-D. \p startYaw sets the heading
/// before the first motion (default: the direction of the first motion). Unsupported state spaces are
/// an InputError naming the space.
OmplPathSamples samplesFromPath(const ompl::control::PathControl& path, std::optional<double> startYaw = std::nullopt,
                                double maxStep = 0.1);

/// Geometric path: untimed, except 4-D (x, y, vx, vy) states whose speeds time every segment
/// (dT = 2 |dp| / (|v0| + |v1|)).
OmplPathSamples samplesFromPath(const ompl::geometric::PathGeometric& path, std::optional<double> startYaw = std::nullopt);

}  // namespace kinonav
