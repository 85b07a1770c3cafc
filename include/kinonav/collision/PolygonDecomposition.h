#pragma once
/// \file
/// Planar polygon helpers for footprints: orientation, convexity and a decomposition of a simple
/// (possibly non-convex) polygon into triangles, so that convex-only collision code (FCL's GJK)
/// can check any footprint exactly: the union of the triangles is the polygon.

#include <Eigen/Core>

#include <array>
#include <vector>

namespace kinonav {

using Polygon2 = std::vector<Eigen::Vector2d>;

/// Twice the signed area (> 0 for counter-clockwise vertex order).
double signedArea2(const Polygon2& polygon);
/// The polygon with counter-clockwise vertex order.
Polygon2 counterClockwise(Polygon2 polygon);
/// True when every interior angle is <= 180 degrees (collinear vertices allowed).
bool isConvex(const Polygon2& polygon);
/// Ear-clipping triangulation of a simple polygon (either orientation) with n >= 3 vertices into
/// n - 2 counter-clockwise triangles. Throws std::invalid_argument when no ear can be found
/// (the polygon is not simple).
std::vector<std::array<Eigen::Vector2d, 3>> triangulate(const Polygon2& polygon);

}  // namespace kinonav
