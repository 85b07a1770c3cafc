#pragma once
// Brute-force references for the collision tests, independent of FCL and of the checker's own
// polygon decomposition and fast path: exact polygon-vs-square intersection (separating axes on
// each polygon edge, point containment), exact polygon-to-square distances, a rasterisation.

#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/robot/RobotModel.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace kinonav::reference {

using V2 = Eigen::Vector2d;

struct Square {  // closed axis-aligned square [x0, x1] x [y0, y1]
  double x0, y0, x1, y1;
};

inline double cross(const V2& a, const V2& b) { return a.x() * b.y() - a.y() * b.x(); }

inline bool pointInSquare(const V2& p, const Square& s) {
  return p.x() >= s.x0 && p.x() <= s.x1 && p.y() >= s.y0 && p.y() <= s.y1;
}

// Even-odd rule; boundary points may go either way (measure zero for random poses).
inline bool pointInPolygon(const V2& p, const std::vector<V2>& poly) {
  bool inside = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const V2& a = poly[i];
    const V2& b = poly[j];
    if ((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x())
      inside = !inside;
  }
  return inside;
}

// Separating-axis test of the segment [a, b] against the square: axes x, y and the segment normal.
inline bool segmentIntersectsSquare(const V2& a, const V2& b, const Square& s) {
  if (std::max(a.x(), b.x()) < s.x0 || std::min(a.x(), b.x()) > s.x1) return false;
  if (std::max(a.y(), b.y()) < s.y0 || std::min(a.y(), b.y()) > s.y1) return false;
  const V2 n(-(b.y() - a.y()), b.x() - a.x());
  const double sa = n.dot(a);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const V2& c : {V2(s.x0, s.y0), V2(s.x1, s.y0), V2(s.x1, s.y1), V2(s.x0, s.y1)}) {
    lo = std::min(lo, n.dot(c));
    hi = std::max(hi, n.dot(c));
  }
  return sa >= lo && sa <= hi;
}

// Exact: two closed simple regions meet iff their boundaries cross or one contains the other.
inline bool polygonIntersectsSquare(const std::vector<V2>& poly, const Square& s) {
  for (const V2& v : poly)
    if (pointInSquare(v, s)) return true;
  if (pointInPolygon(V2(0.5 * (s.x0 + s.x1), 0.5 * (s.y0 + s.y1)), poly)) return true;
  for (std::size_t i = 0; i < poly.size(); ++i)
    if (segmentIntersectsSquare(poly[i], poly[(i + 1) % poly.size()], s)) return true;
  return false;
}

inline double pointSegmentDistance(const V2& p, const V2& a, const V2& b) {
  const V2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

inline double pointSquareDistance(const V2& p, const Square& s) {
  const double dx = std::max({s.x0 - p.x(), 0.0, p.x() - s.x1});
  const double dy = std::max({s.y0 - p.y(), 0.0, p.y() - s.y1});
  return std::hypot(dx, dy);
}

// Distance between a polygon and a square (0 when they meet): the closest pair of two
// disjoint polygons involves a vertex of one of them.
inline double polygonSquareDistance(const std::vector<V2>& poly, const Square& s) {
  if (polygonIntersectsSquare(poly, s)) return 0.0;
  double d = std::numeric_limits<double>::infinity();
  for (const V2& v : poly) d = std::min(d, pointSquareDistance(v, s));
  const V2 corners[4] = {V2(s.x0, s.y0), V2(s.x1, s.y0), V2(s.x1, s.y1), V2(s.x0, s.y1)};
  for (const V2& c : corners)
    for (std::size_t i = 0; i < poly.size(); ++i) d = std::min(d, pointSegmentDistance(c, poly[i], poly[(i + 1) % poly.size()]));
  return d;
}

inline bool isObstacle(const OccupancyGrid& g, int cx, int cy, bool unknownIsObstacle) {
  const CellState s = g.at(cx, cy);
  return s == CellState::Occupied || (unknownIsObstacle && s == CellState::Unknown);
}

inline Square cellSquare(const OccupancyGrid& g, int cx, int cy) {
  const double r = g.resolution();
  return {g.originX() + cx * r, g.originY() + cy * r, g.originX() + (cx + 1) * r, g.originY() + (cy + 1) * r};
}

// A footprint in the world: a polygon, or a circle (centre, radius), or a point (radius 0).
struct WorldShape {
  std::vector<V2> polygon;
  V2 centre = V2::Zero();
  double radius = 0.0;
  bool isPolygon() const { return !polygon.empty(); }
};

inline WorldShape placed(const RobotModel& robot, double x, double y, double yaw, double scale = 1.0) {
  WorldShape w;
  w.centre = V2(x, y);
  if (!robot.footprint.empty()) {
    const double c = std::cos(yaw), s = std::sin(yaw);
    for (const V2& v : robot.footprint)
      w.polygon.emplace_back(x + scale * (c * v.x() - s * v.y()), y + scale * (s * v.x() + c * v.y()));
  } else {
    w.radius = scale * robot.footprint_radius;
  }
  return w;
}

inline double shapeSquareDistance(const WorldShape& w, const Square& s) {
  if (w.isPolygon()) return polygonSquareDistance(w.polygon, s);
  return std::max(0.0, pointSquareDistance(w.centre, s) - w.radius);
}

inline void bounds(const WorldShape& w, double& x0, double& y0, double& x1, double& y1) {
  if (w.isPolygon()) {
    x0 = y0 = std::numeric_limits<double>::infinity();
    x1 = y1 = -x0;
    for (const V2& v : w.polygon) {
      x0 = std::min(x0, v.x()), y0 = std::min(y0, v.y()), x1 = std::max(x1, v.x()), y1 = std::max(y1, v.y());
    }
  } else {
    x0 = w.centre.x() - w.radius, x1 = w.centre.x() + w.radius;
    y0 = w.centre.y() - w.radius, y1 = w.centre.y() + w.radius;
  }
}

inline bool leavesMap(const OccupancyGrid& g, const WorldShape& w) {
  double x0, y0, x1, y1;
  bounds(w, x0, y0, x1, y1);
  return x0 < g.originX() || y0 < g.originY() || x1 > g.originX() + g.widthMeters() || y1 > g.originY() + g.heightMeters();
}

// Exact reference: leaves the map or meets an obstacle square.
inline bool inCollision(const OccupancyGrid& g, const WorldShape& w, bool unknownIsObstacle) {
  if (leavesMap(g, w)) return true;
  double x0, y0, x1, y1;
  bounds(w, x0, y0, x1, y1);
  const double r = g.resolution();
  const int cx0 = std::max(0, int(std::floor((x0 - g.originX()) / r)) - 1);
  const int cy0 = std::max(0, int(std::floor((y0 - g.originY()) / r)) - 1);
  const int cx1 = std::min(g.width() - 1, int(std::floor((x1 - g.originX()) / r)) + 1);
  const int cy1 = std::min(g.height() - 1, int(std::floor((y1 - g.originY()) / r)) + 1);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      if (isObstacle(g, cx, cy, unknownIsObstacle) && shapeSquareDistance(w, cellSquare(g, cx, cy)) == 0.0) return true;
  return false;
}

// Exact reference distance to obstacle squares and the map border, capped at `cap`
// (only squares within the cap are examined); 0 when in collision.
inline double distance(const OccupancyGrid& g, const WorldShape& w, bool unknownIsObstacle, double cap) {
  if (leavesMap(g, w)) return 0.0;
  double x0, y0, x1, y1;
  bounds(w, x0, y0, x1, y1);
  double d = cap;
  // Map border: the closest point of a shape inside a rectangle to its outside is a vertex (or the circle).
  const double mx0 = g.originX(), my0 = g.originY(), mx1 = mx0 + g.widthMeters(), my1 = my0 + g.heightMeters();
  d = std::min({d, x0 - mx0, mx1 - x1, y0 - my0, my1 - y1});
  const double r = g.resolution();
  const int cx0 = std::max(0, int(std::floor((x0 - cap - g.originX()) / r)) - 1);
  const int cy0 = std::max(0, int(std::floor((y0 - cap - g.originY()) / r)) - 1);
  const int cx1 = std::min(g.width() - 1, int(std::floor((x1 + cap - g.originX()) / r)) + 1);
  const int cy1 = std::min(g.height() - 1, int(std::floor((y1 + cap - g.originY()) / r)) + 1);
  for (int cy = cy0; cy <= cy1; ++cy)
    for (int cx = cx0; cx <= cx1; ++cx)
      if (isObstacle(g, cx, cy, unknownIsObstacle)) d = std::min(d, shapeSquareDistance(w, cellSquare(g, cx, cy)));
  return std::max(0.0, d);
}

// Rasterisation: the cells hit by points sampled every `step` metres over the shape (its
// interior lattice and its boundary). A subset of the cells the shape meets.
inline std::set<std::pair<int, int>> rasterise(const OccupancyGrid& g, const WorldShape& w, double step) {
  std::set<std::pair<int, int>> cells;
  auto mark = [&](const V2& p) {
    int cx, cy;
    g.worldToCell(p.x(), p.y(), cx, cy);
    cells.emplace(cx, cy);
  };
  double x0, y0, x1, y1;
  bounds(w, x0, y0, x1, y1);
  for (double y = y0; y <= y1; y += step)
    for (double x = x0; x <= x1; x += step) {
      const V2 p(x, y);
      if (w.isPolygon() ? pointInPolygon(p, w.polygon) : (p - w.centre).norm() <= w.radius) mark(p);
    }
  if (w.isPolygon()) {
    for (std::size_t i = 0; i < w.polygon.size(); ++i) {
      const V2 a = w.polygon[i], b = w.polygon[(i + 1) % w.polygon.size()];
      const int n = std::max(1, int(std::ceil((b - a).norm() / step)));
      for (int k = 0; k <= n; ++k) mark(a + (b - a) * (double(k) / n));
    }
  } else {
    mark(w.centre);
  }
  return cells;
}

}  // namespace kinonav::reference
