#include "kinonav/navigation/Shape.h"

#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

using namespace kinonav;

namespace {
/// Points every \p step along the boundary of \p poly.
std::vector<Eigen::Vector2d> boundarySamples(const std::vector<Eigen::Vector2d>& poly, double step) {
  std::vector<Eigen::Vector2d> out;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d a = poly[i], b = poly[(i + 1) % poly.size()];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
    for (int k = 0; k < n; ++k) out.push_back(a + (b - a) * (static_cast<double>(k) / n));
  }
  return out;
}

Shape randomBox(std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(-2.0, 2.0), size(0.1, 1.5), ang(-M_PI, M_PI);
  return Shape::box({pos(rng), pos(rng)}, size(rng), size(rng), ang(rng));
}
}  // namespace

TEST(Shape, RejectsDegenerateInput) {
  EXPECT_THROW(Shape::disc({0, 0}, 0.0), InputError);
  EXPECT_THROW(Shape::polygon({{0, 0}, {1, 0}}), InputError);
  EXPECT_THROW(Shape::polygon({{0, 0}, {1, 0}, {2, 0}}), InputError);
  EXPECT_THROW(Shape::box({0, 0}, -1.0, 1.0), InputError);
}

TEST(Shape, BoxCornersAndContainment) {
  const Shape b = Shape::box({1.0, 2.0}, 2.0, 1.0, M_PI / 2);
  Eigen::Vector2d lo, hi;
  b.bounds(lo, hi);
  EXPECT_NEAR(lo.x(), 0.5, 1e-12);
  EXPECT_NEAR(hi.x(), 1.5, 1e-12);
  EXPECT_NEAR(lo.y(), 1.0, 1e-12);
  EXPECT_NEAR(hi.y(), 3.0, 1e-12);
  EXPECT_TRUE(b.contains({1.0, 2.9}));
  EXPECT_FALSE(b.contains({1.6, 2.0}));
  EXPECT_TRUE(b.contains({1.5, 2.0}));  // boundary counts
}

TEST(Shape, PolygonDistanceMatchesBoundarySampling) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape a = randomBox(rng), b = randomBox(rng);
    const double d = geometry::polygonDistance(a.vertices(), b.vertices());
    const auto pa = boundarySamples(a.vertices(), 0.002);
    const auto pb = boundarySamples(b.vertices(), 0.002);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& p : pa)
      for (const auto& q : pb) brute = std::min(brute, (p - q).norm());
    // Containment without boundary contact also gives distance 0.
    const bool nested = a.contains(b.vertices()[0]) || b.contains(a.vertices()[0]);
    if (nested) EXPECT_EQ(d, 0.0);
    else EXPECT_NEAR(d, brute, 0.003) << "trial " << trial;
    EXPECT_EQ(a.intersects(b.vertices()), d == 0.0);
  }
}

TEST(Shape, DiscDistanceMatchesBoundarySampling) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> pos(-2.0, 2.0), rad(0.05, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const Shape disc = Shape::disc({pos(rng), pos(rng)}, rad(rng));
    const Shape box = randomBox(rng);
    double brute = std::numeric_limits<double>::infinity();
    for (const auto& q : boundarySamples(box.vertices(), 0.001)) brute = std::min(brute, (q - disc.centre()).norm());
    const bool centreInside = box.contains(disc.centre());
    const double expected = centreInside ? 0.0 : std::max(0.0, brute - disc.radius());
    EXPECT_NEAR(disc.distanceTo(box.vertices()), expected, 0.002) << "trial " << trial;
  }
}

TEST(Shape, RaycastMatchesMarching) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ang(-M_PI, M_PI), pos(-4.0, 4.0), rad(0.1, 1.0);
  int hits = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Shape s = trial % 2 ? Shape::disc({pos(rng) * 0.3, pos(rng) * 0.3}, rad(rng)) : randomBox(rng);
    const Eigen::Vector2d o(pos(rng), pos(rng));
    // Most rays aim roughly at the shape so that hits and misses both occur.
    const Eigen::Vector2d toShape = s.centre() - o;
    const double a = trial % 3 ? std::atan2(toShape.y(), toShape.x()) + 0.1 * ang(rng) / M_PI : ang(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    // Brute force: march in 1 mm steps, then bisect the first step that enters the shape.
    double brute = -1.0;
    for (double t = 0.0; t < 12.0; t += 1e-3)
      if (s.contains(o + t * d)) {
        double lo = std::max(0.0, t - 1e-3), hi = t;
        if (t == 0.0) lo = hi = 0.0;
        for (int k = 0; k < 40; ++k) {
          const double m = 0.5 * (lo + hi);
          (s.contains(o + m * d) ? hi : lo) = m;
        }
        brute = hi;
        break;
      }
    double t = -1.0;
    const bool hit = s.raycast(o, d, t);
    if (brute >= 0.0) {
      ++hits;
      ASSERT_TRUE(hit) << "trial " << trial;
      EXPECT_NEAR(t, brute, 1e-9) << "trial " << trial;
    } else if (hit) {
      // A ray may only graze a shape within one marching step.
      EXPECT_TRUE(t > 12.0 || s.contains(o + t * d)) << "trial " << trial;
    }
  }
  EXPECT_GT(hits, 150);
  EXPECT_LT(hits, 380);
}

TEST(Shape, ClipSegmentToBox) {
  double t0, t1;
  ASSERT_TRUE(geometry::clipSegmentToBox({-1, 0.5}, {3, 0.5}, {0, 0}, {1, 1}, t0, t1));
  EXPECT_NEAR(t0, 0.25, 1e-12);
  EXPECT_NEAR(t1, 0.5, 1e-12);
  EXPECT_FALSE(geometry::clipSegmentToBox({-1, 1.5}, {3, 1.5}, {0, 0}, {1, 1}, t0, t1));
  EXPECT_FALSE(geometry::clipSegmentToBox({-1, 0.5}, {-0.5, 0.5}, {0, 0}, {1, 1}, t0, t1));
}
