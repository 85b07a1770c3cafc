#include "kinonav/collision/PolygonDecomposition.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

namespace {
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

// p inside or on the boundary of counter-clockwise triangle (a, b, c).
bool inTriangle(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return cross(a, b, p) >= 0.0 && cross(b, c, p) >= 0.0 && cross(c, a, p) >= 0.0;
}
}  // namespace

double signedArea2(const Polygon2& polygon) {
  double a = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const auto& p = polygon[i];
    const auto& q = polygon[(i + 1) % polygon.size()];
    a += p.x() * q.y() - q.x() * p.y();
  }
  return a;
}

Polygon2 counterClockwise(Polygon2 polygon) {
  if (signedArea2(polygon) < 0.0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

bool isConvex(const Polygon2& polygon) {
  const Polygon2 p = counterClockwise(polygon);
  const std::size_t n = p.size();
  if (n < 3) return false;
  const double scale = 1e-12 * std::max(1.0, std::fabs(signedArea2(p)));
  for (std::size_t i = 0; i < n; ++i)
    if (cross(p[i], p[(i + 1) % n], p[(i + 2) % n]) < -scale) return false;
  return true;
}

std::vector<std::array<Eigen::Vector2d, 3>> triangulate(const Polygon2& polygon) {
  if (polygon.size() < 3) throw std::invalid_argument("triangulate: a polygon needs at least 3 vertices");
  Polygon2 p = counterClockwise(polygon);
  // Drop repeated and collinear vertices: they only make degenerate ears.
  const double tol = 1e-12 * std::max(1.0, std::fabs(signedArea2(p)));
  for (bool changed = true; changed && p.size() > 3;) {
    changed = false;
    for (std::size_t i = 0; i < p.size() && p.size() > 3; ++i) {
      const std::size_t n = p.size();
      if (std::fabs(cross(p[(i + n - 1) % n], p[i], p[(i + 1) % n])) <= tol) {
        p.erase(p.begin() + static_cast<std::ptrdiff_t>(i));
        changed = true;
        break;
      }
    }
  }
  std::vector<std::size_t> idx(p.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  std::vector<std::array<Eigen::Vector2d, 3>> triangles;
  while (idx.size() > 3) {
    const std::size_t m = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < m && !clipped; ++i) {
      const auto& a = p[idx[(i + m - 1) % m]];
      const auto& b = p[idx[i]];
      const auto& c = p[idx[(i + 1) % m]];
      if (cross(a, b, c) <= 0.0) continue;  // reflex or degenerate corner: not an ear
      bool empty = true;
      for (std::size_t k = 0; k < m && empty; ++k) {
        if (k == i || k == (i + m - 1) % m || k == (i + 1) % m) continue;
        const auto& q = p[idx[k]];
        if (q == a || q == b || q == c) continue;
        if (inTriangle(q, a, b, c)) empty = false;
      }
      if (!empty) continue;
      triangles.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) throw std::invalid_argument("triangulate: no ear found; the polygon is not simple");
  }
  const auto& a = p[idx[0]];
  const auto& b = p[idx[1]];
  const auto& c = p[idx[2]];
  if (cross(a, b, c) > 0.0) triangles.push_back({a, b, c});
  return triangles;
}

}  // namespace kinonav
