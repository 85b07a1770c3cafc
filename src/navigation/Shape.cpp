#include "kinonav/navigation/Shape.h"

#include "kinonav/common/InputError.h"
#include "kinonav/common/PlaneRotation.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinonav {

namespace geometry {

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Sign of the turn a -> b -> c (+1 left, -1 right, 0 collinear).
int orientation(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  const double v = cross(b - a, c - a);
  return (v > 0.0) - (v < 0.0);
}

bool onSegment(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) && std::min(a.y(), b.y()) <= p.y() &&
         p.y() <= std::max(a.y(), b.y());
}

bool segmentsTouch(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                   const Eigen::Vector2d& d) {
  const int o1 = orientation(a, b, c), o2 = orientation(a, b, d);
  const int o3 = orientation(c, d, a), o4 = orientation(c, d, b);
  if (o1 != o2 && o3 != o4) return true;
  if (o1 == 0 && onSegment(a, b, c)) return true;
  if (o2 == 0 && onSegment(a, b, d)) return true;
  if (o3 == 0 && onSegment(c, d, a)) return true;
  if (o4 == 0 && onSegment(c, d, b)) return true;
  return false;
}

double distanceToBoundary(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, pointSegmentDistance(p, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}
}  // namespace

bool polygonContains(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& p) {
  const std::size_t n = poly.size();
  if (n == 0) return false;
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[j];
    if (orientation(a, b, p) == 0 && onSegment(a, b, p)) return true;  // on the boundary
    if ((a.y() > p.y()) != (b.y() > p.y())) {
      const double xCross = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (p.x() < xCross) inside = !inside;
    }
  }
  return inside;
}

double pointSegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double segmentSegmentDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
                              const Eigen::Vector2d& d) {
  if (segmentsTouch(a, b, c, d)) return 0.0;
  return std::min({pointSegmentDistance(a, c, d), pointSegmentDistance(b, c, d), pointSegmentDistance(c, a, b),
                   pointSegmentDistance(d, a, b)});
}

double polygonDistance(const std::vector<Eigen::Vector2d>& p, const std::vector<Eigen::Vector2d>& q) {
  if (p.empty() || q.empty()) return std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) {
      d = std::min(d, segmentSegmentDistance(p[i], p[(i + 1) % p.size()], q[j], q[(j + 1) % q.size()]));
      if (d == 0.0) return 0.0;
    }
  // No boundary contact: either disjoint or one lies entirely inside the other.
  if (polygonContains(q, p[0]) || polygonContains(p, q[0])) return 0.0;
  return d;
}

double polygonBoxDistance(const std::vector<Eigen::Vector2d>& poly, const Eigen::Vector2d& lo,
                          const Eigen::Vector2d& hi) {
  const std::vector<Eigen::Vector2d> box{lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
  return polygonDistance(poly, box);
}

bool clipSegmentToBox(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& lo,
                      const Eigen::Vector2d& hi, double& t0, double& t1) {
  t0 = 0.0;
  t1 = 1.0;
  const Eigen::Vector2d d = b - a;
  const double p[4] = {-d.x(), d.x(), -d.y(), d.y()};
  const double q[4] = {a.x() - lo.x(), hi.x() - a.x(), a.y() - lo.y(), hi.y() - a.y()};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;  // parallel and outside
      continue;
    }
    const double r = q[k] / p[k];
    if (p[k] < 0.0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

}  // namespace geometry

Shape Shape::disc(const Eigen::Vector2d& centre, double radius) {
  if (!std::isfinite(radius) || !(radius > 0.0) || !centre.allFinite())
    throw InputError("disc radius must be a finite number > 0, got " + std::to_string(radius));
  Shape s;
  s.kind_ = Kind::Disc;
  s.centre_ = centre;
  s.radius_ = radius;
  return s;
}

Shape Shape::polygon(std::vector<Eigen::Vector2d> vertices) {
  if (vertices.size() < 3) throw InputError("a polygon needs at least 3 vertices, got " + std::to_string(vertices.size()));
  double area2 = 0.0;
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!vertices[i].allFinite()) throw InputError("polygon vertices must be finite");
    area2 += geometry::cross(vertices[i], vertices[(i + 1) % vertices.size()]);
    mean += vertices[i];
  }
  if (std::fabs(area2) <= 1e-12) throw InputError("polygon has zero area");
  Shape s;
  s.kind_ = Kind::Polygon;
  s.vertices_ = std::move(vertices);
  s.centre_ = mean / static_cast<double>(s.vertices_.size());
  return s;
}

Shape Shape::box(const Eigen::Vector2d& centre, double length, double width, double yaw) {
  if (!std::isfinite(length) || !std::isfinite(width) || !(length > 0.0) || !(width > 0.0))
    throw InputError("box size must be finite and > 0, got " + std::to_string(length) + " x " + std::to_string(width));
  const PlaneRotation frame(yaw);
  std::vector<Eigen::Vector2d> v;
  for (const auto& [u, w] : {std::pair{0.5, 0.5}, {-0.5, 0.5}, {-0.5, -0.5}, {0.5, -0.5}}) {
    v.push_back(frame.placeAt(centre.x(), centre.y(), u * length, w * width));
  }
  return polygon(std::move(v));
}

Shape Shape::translated(const Eigen::Vector2d& offset) const {
  Shape s = *this;
  s.centre_ += offset;
  for (auto& v : s.vertices_) v += offset;
  return s;
}

void Shape::bounds(Eigen::Vector2d& lo, Eigen::Vector2d& hi) const {
  if (kind_ == Kind::Disc) {
    lo = centre_ - Eigen::Vector2d::Constant(radius_);
    hi = centre_ + Eigen::Vector2d::Constant(radius_);
    return;
  }
  lo = hi = vertices_.front();
  for (const auto& v : vertices_) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}

bool Shape::contains(const Eigen::Vector2d& p) const {
  if (kind_ == Kind::Disc) return (p - centre_).squaredNorm() <= radius_ * radius_;
  return geometry::polygonContains(vertices_, p);
}

bool Shape::raycast(const Eigen::Vector2d& origin, const Eigen::Vector2d& dir, double& t) const {
  if (contains(origin)) {
    t = 0.0;
    return true;
  }
  if (kind_ == Kind::Disc) {
    // |o + t d - c|^2 = r^2 with |d| = 1: t^2 + 2 b t + c0 = 0.
    const Eigen::Vector2d oc = origin - centre_;
    const double b = oc.dot(dir);
    const double c0 = oc.squaredNorm() - radius_ * radius_;
    const double disc = b * b - c0;
    if (disc < 0.0) return false;
    const double root = -b - std::sqrt(disc);  // origin is outside: the nearer root
    if (root < 0.0) return false;
    t = root;
    return true;
  }
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    const Eigen::Vector2d& a = vertices_[i];
    const Eigen::Vector2d e = vertices_[(i + 1) % vertices_.size()] - a;
    const double denom = geometry::cross(dir, e);
    if (denom == 0.0) continue;  // parallel: a grazing ray meets the neighbouring edges too
    const Eigen::Vector2d ao = a - origin;
    const double tr = geometry::cross(ao, e) / denom;
    const double u = geometry::cross(ao, dir) / denom;
    if (tr >= 0.0 && u >= 0.0 && u <= 1.0) best = std::min(best, tr);
  }
  if (!std::isfinite(best)) return false;
  t = best;
  return true;
}

double Shape::distanceTo(const std::vector<Eigen::Vector2d>& poly) const {
  if (kind_ == Kind::Polygon) return geometry::polygonDistance(vertices_, poly);
  if (poly.empty()) return std::numeric_limits<double>::infinity();
  if (geometry::polygonContains(poly, centre_)) return 0.0;
  return std::max(0.0, geometry::distanceToBoundary(poly, centre_) - radius_);
}

bool Shape::intersects(const std::vector<Eigen::Vector2d>& poly) const { return distanceTo(poly) <= 0.0; }

}  // namespace kinonav
