// SearchCorridor against brute force: a cell is marked exactly when its centre is within the
// radius of the polyline, so every point it contains is within radius + half a cell diagonal and
// every point within radius - half a diagonal is contained.

#include "kinonav/planning/SearchCorridor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

namespace {

/// Distance from (x, y) to the polyline through xy (a point alone when it has one).
double distanceToPolyline(const std::vector<double>& xy, double x, double y) {
  double best = std::hypot(x - xy[0], y - xy[1]);
  for (std::size_t k = 2; k + 1 < xy.size(); k += 2) {
    const double ax = xy[k - 2], ay = xy[k - 1], bx = xy[k], by = xy[k + 1];
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const double t = len2 > 0.0 ? std::clamp(((x - ax) * dx + (y - ay) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(ax + t * dx - x, ay + t * dy - y));
  }
  return best;
}

TEST(SearchCorridor, MarksTheCellsWhoseCentresAreWithinTheRadiusOfThePolyline) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> coord(0.5, 9.5), unit(0.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    std::vector<double> xy;
    const int points = 1 + trial % 7;
    for (int k = 0; k < 2 * points; ++k) xy.push_back(coord(rng));
    const double radius = 0.05 + 1.5 * unit(rng), cell = 0.05 + 0.25 * unit(rng);
    const double x0 = -0.3, y0 = 0.2, x1 = 10.0, y1 = 9.0;
    kinonav::SearchCorridor corridor;
    corridor.build(xy, radius, cell, x0, y0, x1, y1);
    // Every cell of the region: marked exactly when its centre is within the radius.
    std::size_t marked = 0;
    for (double cy = y0 + 0.5 * cell; cy - 0.5 * cell <= y1; cy += cell)
      for (double cx = x0 + 0.5 * cell; cx - 0.5 * cell <= x1; cx += cell) {
        const bool inside = distanceToPolyline(xy, cx, cy) <= radius;
        marked += inside ? 1 : 0;
        ASSERT_EQ(corridor.contains(cx, cy), inside) << "trial " << trial << " at " << cx << ", " << cy;
      }
    EXPECT_EQ(corridor.cells(), marked) << "trial " << trial;
    EXPECT_EQ(corridor.empty(), marked == 0);
    // Random points: the bounds of half a cell diagonal either way; nothing outside the region.
    const double halfDiagonal = 0.5 * std::sqrt(2.0) * cell;
    std::uniform_real_distribution<double> px(x0 - 1.0, x1 + 1.0), py(y0 - 1.0, y1 + 1.0);
    for (int q = 0; q < 2000; ++q) {
      const double x = px(rng), y = py(rng);
      const double d = distanceToPolyline(xy, x, y);
      const bool inRegion = x >= x0 && y >= y0 && x <= x1 && y <= y1;
      if (corridor.contains(x, y)) {
        // The last cells reach at most a cell beyond the region's upper edges.
        EXPECT_TRUE(x >= x0 && y >= y0 && x < x1 + cell && y < y1 + cell) << x << ", " << y;
        EXPECT_LE(d, radius + halfDiagonal + 1e-9) << x << ", " << y;
      } else if (inRegion) {
        EXPECT_GT(d, radius - halfDiagonal - 1e-9) << x << ", " << y;
      }
    }
    // The region's upper corner is inside it (a disc of at least a cell reaches its cell's centre).
    corridor.build({x1, y1}, std::max(radius, cell), cell, x0, y0, x1, y1);
    EXPECT_TRUE(corridor.contains(x1, y1));
  }
}

TEST(SearchCorridor, ClearEmptiesItAndBadInputThrows) {
  kinonav::SearchCorridor corridor;
  EXPECT_FALSE(corridor.contains(0.0, 0.0));
  corridor.build({0.0, 0.0, 4.0, 0.0}, 1.0, 0.1, -2.0, -2.0, 6.0, 2.0);
  EXPECT_TRUE(corridor.contains(2.0, 0.9));
  EXPECT_FALSE(corridor.contains(2.0, 1.2));
  corridor.clear();
  EXPECT_TRUE(corridor.empty());
  EXPECT_FALSE(corridor.contains(2.0, 0.0));
  EXPECT_THROW(corridor.build({0.0, 0.0}, 1.0, 0.0, 0.0, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(corridor.build({0.0, 0.0}, -1.0, 0.1, 0.0, 0.0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(corridor.build({0.0}, 1.0, 0.1, 0.0, 0.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
