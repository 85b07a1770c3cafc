#pragma once
/// \file
/// The least travel time per metre, by direction, of a motion whose velocity always lies in a finite
/// set V (the isotropic lattice search: a start velocity on the lattice plus whole acceleration
/// steps u tau, inside the velocity box and the speed bound). Any displacement d covered in time T
/// has mean velocity d / T in the convex hull of V, so T >= gamma(d), the gauge (Minkowski
/// functional) of that hull: gamma(d) = max over its edges of n.d / n.a (n the edge's outward
/// normal, a a point on it). For the lattice of step 0.25 m/s with |v| <= 0.75 m/s the hull is an
/// octagon with vertices on the axes (0.75 m/s) and diagonals (0.707 m/s), where an 8-connected grid
/// with those two rates measures gamma exactly; a straight line's bound 1 / v_max per metre is up to
/// 12 % lower between them (22.5 deg: 0.671 m/s reachable on average). GeodesicDistance takes the
/// axis and diagonal rates and the grid ratio (how much more the grid can charge than gamma).

#include <array>
#include <cstddef>
#include <vector>

namespace kinonav {

/// A gauge as the 8-connected grid sees it.
struct GridGauge {
  double axisTime = 0.0;      ///< least gamma per metre over the four axis directions [s/m]
  double diagonalTime = 0.0;  ///< least gamma per metre over the four diagonals [s/m]
  /// max over directions of (grid time at axisTime / diagonalTime) / gamma, at least 1: the grid's
  /// cost divided by it is below gamma in every direction.
  double gridRatio = 1.0;
  double maxTime = 0.0;  ///< largest gamma per metre over all directions (the slowest heading) [s/m]
};

class VelocityGauge {
public:
  /// Convex hull of \p velocities; throws std::invalid_argument unless the origin is strictly
  /// inside it (the set can move in every direction).
  explicit VelocityGauge(const std::vector<std::array<double, 2>>& velocities);

  /// gamma(dx, dy): the least time of any motion with velocities in the set that covers (dx, dy) [s].
  double time(double dx, double dy) const;
  /// The hull's vertices, counter-clockwise.
  const std::vector<std::array<double, 2>>& hull() const { return hull_; }
  GridGauge gridGauge() const;

private:
  std::vector<std::array<double, 2>> hull_;
  std::vector<std::array<double, 3>> edges_;  ///< outward normal (nx, ny) and offset c = n.a > 0
};

/// The velocities a search can hold: v0 + (i step[0], j step[1]) for whole i, j, inside
/// [low, high] per axis and |v| <= maxSpeed (when > 0), each with a tolerance of 1e-9. Empty when
/// there would be more than \p maxCount.
std::vector<std::array<double, 2>> latticeVelocities(const std::array<double, 2>& v0, const std::array<double, 2>& step,
                                                     const std::array<double, 2>& low,
                                                     const std::array<double, 2>& high, double maxSpeed,
                                                     std::size_t maxCount);

}  // namespace kinonav
