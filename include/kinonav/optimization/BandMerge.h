#pragma once
/// \file
/// How a band that starts at the walking robot, a little beside the path it follows, merges into
/// that path. A straight segment from the robot to a path point makes a kink there, and a band
/// timed at the limits must almost stop at a kink (the lateral acceleration limit is small: the
/// change of lateral velocity at a kink takes no distance). Instead the path near its start is
/// shifted by the offset, faded out with a smoothstep over a merge length chosen so that the
/// lateral acceleration of the blend, walked at the robot's speed, stays within the limit.

#include <Eigen/Core>

#include <vector>

namespace kinonav {

/// Merge length [m] for a robot walking at \p speed [m/s] that starts \p offset [m] beside the
/// path: the smoothstep blend's peak lateral acceleration, speed^2 * offset * 6 / L^2, equals
/// \p lateralAcceleration [m/s^2]; clamped to [minLength, maxLength].
double mergeLength(double speed, double offset, double lateralAcceleration, double minLength, double maxLength);

/// Weight of the offset at each point of \p path: w(u) = 1 - 3u^2 + 2u^3 with u the distance
/// along the path from path[0] divided by \p length (1 at the start, 0 from \p length on).
std::vector<double> mergeWeights(const std::vector<Eigen::Vector2d>& path, double length);

}  // namespace kinonav
