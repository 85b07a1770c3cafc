// Triangulation of random simple polygons: the triangles tile the polygon exactly.

#include "kinonav/collision/PolygonDecomposition.h"

#include "CollisionReference.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinonav {
namespace {

double triangleArea2(const std::array<Eigen::Vector2d, 3>& t) {
  return (t[1] - t[0]).x() * (t[2] - t[0]).y() - (t[1] - t[0]).y() * (t[2] - t[0]).x();
}

// A random polygon star-shaped around the origin (hence simple), usually non-convex: vertices
// in angular order with no angular gap of pi or more.
Polygon2 randomStar(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> angle(0.0, 2.0 * M_PI), radius(0.2, 1.0);
  std::vector<double> a(n);
  for (bool ok = false; !ok;) {
    for (double& v : a) v = angle(rng);
    std::sort(a.begin(), a.end());
    ok = a.front() + 2.0 * M_PI - a.back() < 0.95 * M_PI;
    for (int i = 1; i < n; ++i) ok = ok && a[i] - a[i - 1] < 0.95 * M_PI;
  }
  Polygon2 p;
  for (double v : a) {
    const double r = radius(rng);
    p.emplace_back(r * std::cos(v), r * std::sin(v));
  }
  return p;
}

TEST(PolygonDecompositionTest, OrientationAndConvexity) {
  const Polygon2 ccw = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  Polygon2 cw(ccw.rbegin(), ccw.rend());
  EXPECT_DOUBLE_EQ(signedArea2(ccw), 2.0);
  EXPECT_DOUBLE_EQ(signedArea2(cw), -2.0);
  EXPECT_DOUBLE_EQ(signedArea2(counterClockwise(cw)), 2.0);
  EXPECT_TRUE(isConvex(ccw));
  EXPECT_TRUE(isConvex(cw));
  EXPECT_TRUE(isConvex({{0, 0}, {0.5, 0}, {1, 0}, {1, 1}, {0, 1}}));  // a collinear vertex
  EXPECT_FALSE(isConvex({{0, 0}, {2, 0}, {2, 2}, {1, 0.5}, {0, 2}}));
}

TEST(PolygonDecompositionTest, TrianglesTileRandomPolygons) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.1, 1.1);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 14;
    Polygon2 poly = randomStar(rng, n);
    if (trial % 2) std::reverse(poly.begin(), poly.end());  // clockwise input too
    const auto tris = triangulate(poly);
    EXPECT_EQ(tris.size(), static_cast<std::size_t>(n - 2));
    double area = 0.0;
    for (const auto& t : tris) {
      EXPECT_GT(triangleArea2(t), 0.0);  // counter-clockwise, non-degenerate
      area += triangleArea2(t);
    }
    EXPECT_NEAR(area, std::fabs(signedArea2(poly)), 1e-9);
    // Points inside the polygon are in exactly one triangle, points outside in none.
    for (int k = 0; k < 200; ++k) {
      const Eigen::Vector2d p(u(rng), u(rng));
      int inside = 0;
      for (const auto& t : tris) {
        const std::vector<Eigen::Vector2d> tv = {t[0], t[1], t[2]};
        inside += reference::pointInPolygon(p, tv);
      }
      EXPECT_EQ(inside, reference::pointInPolygon(p, poly) ? 1 : 0) << "trial " << trial;
    }
  }
}

TEST(PolygonDecompositionTest, CollinearVerticesAndBadInput) {
  const auto tris = triangulate({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}});
  double area = 0.0;
  for (const auto& t : tris) area += triangleArea2(t);
  EXPECT_NEAR(area, 4.0, 1e-12);
  EXPECT_THROW(triangulate({{0, 0}, {1, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
