#pragma once
/// \file
/// Planar obstacle shapes of the simulated world (discs and simple polygons) with the exact
/// geometric queries the simulation needs: containment, ray intersection, overlap with a robot
/// footprint and distance to it.

#include <Eigen/Core>

#include <vector>

namespace kinonav {

/// A disc or a simple polygon (either winding) in the world frame.
class Shape {
public:
  enum class Kind { Disc, Polygon };

  static Shape disc(const Eigen::Vector2d& centre, double radius);
  static Shape polygon(std::vector<Eigen::Vector2d> vertices);
  /// Rectangle of \p length (along yaw) x \p width centred at \p centre.
  static Shape box(const Eigen::Vector2d& centre, double length, double width, double yaw = 0.0);

  Kind kind() const { return kind_; }
  const Eigen::Vector2d& centre() const { return centre_; }  ///< disc centre, or polygon vertex mean
  double radius() const { return radius_; }                  ///< disc radius (0 for polygons)
  const std::vector<Eigen::Vector2d>& vertices() const { return vertices_; }

  /// The same shape moved by \p offset.
  Shape translated(const Eigen::Vector2d& offset) const;
  /// Axis-aligned bounds (min corner, max corner).
  void bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const;

  /// True when \p p lies inside or on the boundary.
  bool contains(const Eigen::Vector2d& p) const;
  /// Smallest t >= 0 with origin + t * dir on the shape's boundary (or t = 0 when the origin is
  /// inside); \p dir must be a unit vector. Returns false when the ray misses.
  bool raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double& t) const;
  /// True when the shape and the simple polygon \p poly share at least one point.
  bool intersects(const std::vector<Eigen::Vector2d>& poly) const;
  /// Euclidean distance between the shape and the polygon \p poly (0 when they intersect).
  double distanceTo(const std::vector<Eigen::Vector2d>& poly) const;

private:
  Kind kind_ = Kind::Polygon;
  Eigen::Vector2d centre_ = Eigen::Vector2d::Zero();
  double radius_ = 0.0;
  std::vector<Eigen::Vector2d> vertices_;
};

namespace geometry {
/// Point-in-polygon (even-odd rule; boundary points count as inside).
bool polygonContains(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p);
/// Distance from \p p to segment [a, b].
double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b);
/// Distance between segments [a, b] and [c, d] (0 when they cross or touch).
double segmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d);
/// Distance between two simple polygons; 0 when they overlap or one contains the other.
double polygonDistance(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& q);
/// Distance between polygon \p poly and the axis-aligned square [lo, hi].
double polygonBoxDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi);
/// Parameter range [t0, t1] of the segment a + t (b - a), t in [0, 1], inside box [lo, hi]
/// (Liang-Barsky); false when the segment misses the box.
bool clipSegmentToBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double& t0, double& t1);
}  // namespace geometry

}  // namespace kinonav
