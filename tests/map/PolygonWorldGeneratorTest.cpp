// The polygon world generator: determinism, connectivity, gaps, shapes, rasterisation, the
// bundled maps under maps/ being exactly what the generator makes.

#include "kinonav/common/InputError.h"
#include "kinonav/map/FreeSpaceComponents.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/map/PolygonWorldGenerator.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kinonav;
using Poly = std::vector<Eigen::Vector2d>;

namespace {

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// Winding number (a different algorithm from the generator's even-odd crossing test).
int windingNumber(const Poly& poly, const Eigen::Vector2d& p) {
  int wn = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const double side = cross2(b - a, p - a);
    if (a.y() <= p.y()) {
      if (b.y() > p.y() && side > 0) ++wn;
    } else if (b.y() <= p.y() && side < 0) {
      --wn;
    }
  }
  return wn;
}

double segmentPointDistance(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& p) {
  const Eigen::Vector2d d = b - a;
  const double t = std::max(0.0, std::min(1.0, (p - a).dot(d) / d.squaredNorm()));
  return (a + t * d - p).norm();
}

bool properlyCross(const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c, const Eigen::Vector2d& d) {
  const double o1 = cross2(b - a, c - a), o2 = cross2(b - a, d - a), o3 = cross2(d - c, a - c), o4 = cross2(d - c, b - c);
  return o1 * o2 <= 0 && o3 * o4 <= 0;
}

/// Distance between polygons by walking each boundary (vertices included, where the minimum of
/// two disjoint polygons lies); 0 if they cross or a vertex of one lies inside the other.
double sampledPolygonDistance(const Poly& a, const Poly& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    for (std::size_t j = 0; j < b.size(); ++j)
      if (properlyCross(a[i], a[(i + 1) % a.size()], b[j], b[(j + 1) % b.size()])) return 0.0;
  for (const auto& v : a)
    if (windingNumber(b, v) != 0) return 0.0;
  for (const auto& v : b)
    if (windingNumber(a, v) != 0) return 0.0;
  double best = INFINITY;
  auto walk = [&](const Poly& p, const Poly& q) {
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector2d& s = p[i];
      const Eigen::Vector2d& e = p[(i + 1) % p.size()];
      for (int k = 0; k <= 40; ++k) {
        const Eigen::Vector2d x = s + (e - s) * (k / 40.0);
        for (std::size_t j = 0; j < q.size(); ++j) best = std::min(best, segmentPointDistance(q[j], q[(j + 1) % q.size()], x));
      }
    }
  };
  walk(a, b);
  walk(b, a);
  return best;
}

bool hasReflexVertex(const Poly& poly) {
  for (std::size_t i = 0; i < poly.size(); ++i) {
    const Eigen::Vector2d& a = poly[i];
    const Eigen::Vector2d& b = poly[(i + 1) % poly.size()];
    const Eigen::Vector2d& c = poly[(i + 2) % poly.size()];
    if (cross2(b - a, c - b) < 0) return true;
  }
  return false;
}

double signedArea(const Poly& poly) {
  double a = 0;
  for (std::size_t i = 0; i < poly.size(); ++i) a += cross2(poly[i], poly[(i + 1) % poly.size()]);
  return 0.5 * a;
}

PolygonWorldParams smallWorld(std::uint64_t seed) {
  PolygonWorldParams p;
  p.width = 14.0;
  p.height = 11.0;
  p.resolution = 0.1;
  p.obstacle_count = 14;
  p.min_gap = 0.8;
  p.min_obstacle_radius = 0.4;
  p.max_obstacle_radius = 1.6;
  p.seed = seed;
  return p;
}

}  // namespace

TEST(PolygonWorldGenerator, SameSeedSameMapOtherSeedOtherMap) {
  const PolygonWorld a = PolygonWorldGenerator(smallWorld(7)).generate();
  const PolygonWorld b = PolygonWorldGenerator(smallWorld(7)).generate();
  const PolygonWorld c = PolygonWorldGenerator(smallWorld(8)).generate();
  EXPECT_EQ(a.grid.cells(), b.grid.cells());
  ASSERT_EQ(a.obstacles.size(), b.obstacles.size());
  for (std::size_t i = 0; i < a.obstacles.size(); ++i) EXPECT_EQ(a.obstacles[i].vertices, b.obstacles[i].vertices);
  EXPECT_NE(a.grid.cells(), c.grid.cells());
}

TEST(PolygonWorldGenerator, ManySeedsStayConnectedWithGapsAndWalls) {
  int convex = 0, nonconvex = 0;
  double smallest = INFINITY, largest = 0;
  for (std::uint64_t seed = 1; seed <= 25; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const PolygonWorldParams p = smallWorld(seed);
    const PolygonWorld w = PolygonWorldGenerator(p).generate();
    const OccupancyGrid& g = w.grid;
    ASSERT_EQ(g.width(), 140);
    ASSERT_EQ(g.height(), 110);
    EXPECT_EQ(FreeSpaceComponents(g).count(), 1);
    EXPECT_EQ(w.cells_filled_by_repair, 0u);
    EXPECT_EQ(w.placed, static_cast<int>(w.obstacles.size()));
    EXPECT_GE(w.placed, p.obstacle_count * 3 / 4);
    // Gaps: between obstacles and to the walls' inner faces.
    const double t = p.wall_thickness;
    for (std::size_t i = 0; i < w.obstacles.size(); ++i) {
      const Poly& a = w.obstacles[i].vertices;
      EXPECT_GT(signedArea(a), 0.0) << "counter-clockwise";
      for (const auto& v : a) {
        EXPECT_GE(std::min({v.x() - t, v.y() - t, p.width - t - v.x(), p.height - t - v.y()}), p.min_gap - 1e-9);
      }
      for (std::size_t j = i + 1; j < w.obstacles.size(); ++j)
        EXPECT_GE(sampledPolygonDistance(a, w.obstacles[j].vertices), p.min_gap - 1e-9) << i << " vs " << j;
      // Shape flags are honest.
      EXPECT_EQ(w.obstacles[i].convex, !hasReflexVertex(a));
      (w.obstacles[i].convex ? convex : nonconvex)++;
      double extent = 0;
      for (const auto& u : a)
        for (const auto& v : a) extent = std::max(extent, (u - v).norm());
      EXPECT_LE(extent, 2 * p.max_obstacle_radius + 1e-9);
      smallest = std::min(smallest, extent);
      largest = std::max(largest, extent);
    }
    // Rasterisation: a cell is occupied exactly when it is wall or its centre is in an obstacle.
    for (int cy = 0; cy < g.height(); ++cy)
      for (int cx = 0; cx < g.width(); ++cx) {
        const Eigen::Vector2d c = g.cellCenter(cx, cy);
        bool expected = c.x() < t || c.y() < t || c.x() > p.width - t || c.y() > p.height - t;
        for (const auto& o : w.obstacles) expected = expected || windingNumber(o.vertices, c) != 0;
        ASSERT_EQ(g.at(cx, cy), expected ? CellState::Occupied : CellState::Free) << cx << "," << cy;
      }
    // The corner discs are free.
    ASSERT_EQ(w.clear_zone_centres.size(), 2u);
    for (const auto& z : w.clear_zone_centres)
      for (int cy = 0; cy < g.height(); ++cy)
        for (int cx = 0; cx < g.width(); ++cx)
          if ((g.cellCenter(cx, cy) - z).norm() <= p.corner_clear_radius) {
            ASSERT_EQ(g.at(cx, cy), CellState::Free);
          }
  }
  EXPECT_GT(convex, 50);
  EXPECT_GT(nonconvex, 50);
  EXPECT_GT(largest / smallest, 2.5) << "sizes should vary";
}

TEST(PolygonWorldGenerator, ConvexFractionIsHonoured) {
  PolygonWorldParams p = smallWorld(3);
  p.nonconvex_fraction = 0.0;
  for (const auto& o : PolygonWorldGenerator(p).generate().obstacles) EXPECT_FALSE(hasReflexVertex(o.vertices));
  p.nonconvex_fraction = 1.0;
  for (const auto& o : PolygonWorldGenerator(p).generate().obstacles) EXPECT_TRUE(hasReflexVertex(o.vertices));
}

TEST(PolygonWorldGenerator, PaperSizedDefaultWorld) {
  const PolygonWorldParams p;  // 30 m x 30 m, 0.05 m
  const PolygonWorld w = PolygonWorldGenerator(p).generate();
  EXPECT_EQ(w.grid.width(), 600);
  EXPECT_EQ(w.grid.height(), 600);
  EXPECT_EQ(w.placed, p.obstacle_count);
  EXPECT_EQ(FreeSpaceComponents(w.grid).count(), 1);
  const double occupied = static_cast<double>(w.grid.count(CellState::Occupied)) / (600.0 * 600.0);
  EXPECT_GT(occupied, 0.05);
  EXPECT_LT(occupied, 0.4);
}

TEST(PolygonWorldGenerator, RejectsBadParameters) {
  auto fieldOf = [](PolygonWorldParams p) -> std::string {
    try {
      PolygonWorldGenerator g(p);
    } catch (const InputError& e) {
      return e.field();
    }
    return "";
  };
  PolygonWorldParams p;
  p.resolution = 0;
  EXPECT_EQ(fieldOf(p), "resolution");
  p = {};
  p.width = 30.01;  // not a whole number of 0.05 m cells
  EXPECT_EQ(fieldOf(p), "width");
  p = {};
  p.min_gap = 0.05;
  EXPECT_EQ(fieldOf(p), "min_gap");
  p = {};
  p.max_obstacle_radius = 0.3;
  EXPECT_EQ(fieldOf(p), "max_obstacle_radius");
  p = {};
  p.nonconvex_fraction = 1.5;
  EXPECT_EQ(fieldOf(p), "nonconvex_fraction");
  p = {};
  p.obstacle_count = -1;
  EXPECT_EQ(fieldOf(p), "obstacle_count");
  p = {};
  p.width = p.height = 4.0;
  EXPECT_EQ(fieldOf(p), "corner_clear_radius");
  p = {};
  p.wall_thickness = 0.01;
  EXPECT_EQ(fieldOf(p), "wall_thickness");
}

TEST(BundledMaps, AreWhatTheGeneratorMakes) {
  // The commands in scripts/make-maps.sh, as parameters.
  struct Bundled {
    std::string file;
    PolygonWorldParams params;
  };
  PolygonWorldParams p30;
  p30.seed = 1;
  PolygonWorldParams p20;
  p20.width = p20.height = 20.0;
  p20.obstacle_count = 18;  // make-map's default: 40 per 900 m^2
  p20.seed = 2;
  PolygonWorldParams dense;
  dense.obstacle_count = 65;
  dense.max_obstacle_radius = 2.4;
  dense.min_gap = 0.9;
  dense.seed = 3;
  for (const Bundled& b : {Bundled{"maps/polygon_world_30m.yaml", p30}, Bundled{"maps/polygon_world_20m.yaml", p20},
                           Bundled{"maps/polygon_world_30m_dense.yaml", dense}}) {
    SCOPED_TRACE(b.file);
    const OccupancyGrid loaded = loadMap(kinonav::test::sourcePath(b.file));
    const PolygonWorld w = PolygonWorldGenerator(b.params).generate();
    EXPECT_EQ(loaded.width(), w.grid.width());
    EXPECT_EQ(loaded.height(), w.grid.height());
    EXPECT_DOUBLE_EQ(loaded.resolution(), 0.05);
    EXPECT_EQ(loaded.originX(), 0.0);
    EXPECT_EQ(loaded.cells(), w.grid.cells()) << "regenerate with scripts/make-maps.sh";
    EXPECT_EQ(FreeSpaceComponents(loaded).count(), 1);
  }
}
