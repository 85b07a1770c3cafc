// The exact Euclidean distance transform against brute-force nearest-obstacle search, on real
// maps and on many seeded random grids; bilinear interpolation against an independent reference.

#include "kinonav/map/DistanceField.h"
#include "kinonav/map/MapIO.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <random>

using namespace kinonav;

namespace {

bool isObstacle(const OccupancyGrid& g, int cx, int cy, const DistanceFieldOptions& o) {
  const CellState s = g.at(cx, cy);
  return s == CellState::Occupied || (s == CellState::Unknown && o.unknown_is_obstacle);
}

/// Obstacle cell centres in cell units, with the ring just outside the grid when asked.
std::vector<std::pair<int, int>> obstacleCells(const OccupancyGrid& g, const DistanceFieldOptions& o) {
  std::vector<std::pair<int, int>> cells;
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx)
      if (isObstacle(g, cx, cy, o)) cells.emplace_back(cx, cy);
  if (o.border_is_obstacle) {
    for (int x = -1; x <= g.width(); ++x) {
      cells.emplace_back(x, -1);
      cells.emplace_back(x, g.height());
    }
    for (int y = 0; y < g.height(); ++y) {
      cells.emplace_back(-1, y);
      cells.emplace_back(g.width(), y);
    }
  }
  return cells;
}

/// Brute force: metres from the centre of (cx, cy) to the nearest obstacle centre; -1 if none.
double bruteForceDistance(const std::vector<std::pair<int, int>>& obstacles, int cx, int cy, double res) {
  long long best = -1;
  for (const auto& [ox, oy] : obstacles) {
    const long long dx = ox - cx, dy = oy - cy, d2 = dx * dx + dy * dy;
    if (best < 0 || d2 < best) best = d2;
  }
  return best < 0 ? -1.0 : std::sqrt(static_cast<double>(best)) * res;
}

/// Float storage: agree to float precision (2^-23 relative) plus a hair.
void expectFieldValue(double field, double expected, const std::string& where) {
  if (expected < 0.0) {
    EXPECT_EQ(field, static_cast<double>(FLT_MAX)) << where << ": no obstacle at all";
    return;
  }
  EXPECT_NEAR(field, expected, expected * 1.2e-7 + 1e-12) << where;
}

void compareOnSample(const OccupancyGrid& g, const DistanceFieldOptions& o, int samples, std::mt19937& rng) {
  const DistanceField f(g, o);
  ASSERT_EQ(f.width(), g.width());
  ASSERT_EQ(f.height(), g.height());
  const auto obstacles = obstacleCells(g, o);
  const std::size_t cells = static_cast<std::size_t>(g.width()) * g.height();
  const bool all = samples <= 0 || static_cast<std::size_t>(samples) >= cells;
  const std::size_t n = all ? cells : static_cast<std::size_t>(samples);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t idx = all ? i : rng() % cells;
    const int cx = static_cast<int>(idx % g.width()), cy = static_cast<int>(idx / g.width());
    const double expected = bruteForceDistance(obstacles, cx, cy, g.resolution());
    expectFieldValue(f.cellDistance(cx, cy), expected, g.source + " cell " + std::to_string(cx) + "," + std::to_string(cy));
    if (isObstacle(g, cx, cy, o)) {
      EXPECT_EQ(f.cellDistance(cx, cy), 0.0);
    }
  }
}

// Independent bilinear reference: the value at (x, y) from the four surrounding cell centres,
// the point first clamped into the rectangle spanned by the outermost centres.
double bilinearReference(const DistanceField& f, double originX, double originY, double x, double y) {
  const double r = f.resolution();
  const double cxLo = originX + 0.5 * r, cxHi = originX + (f.width() - 0.5) * r;
  const double cyLo = originY + 0.5 * r, cyHi = originY + (f.height() - 0.5) * r;
  const double px = std::min(std::max(x, cxLo), cxHi), py = std::min(std::max(y, cyLo), cyHi);
  const int i = std::min(static_cast<int>(std::floor((px - cxLo) / r)), f.width() - 2 < 0 ? 0 : f.width() - 2);
  const int j = std::min(static_cast<int>(std::floor((py - cyLo) / r)), f.height() - 2 < 0 ? 0 : f.height() - 2);
  const double xi = cxLo + i * r, yj = cyLo + j * r;
  const double a = f.width() > 1 ? (px - xi) / r : 0.0, b = f.height() > 1 ? (py - yj) / r : 0.0;
  auto v = [&](int di, int dj) {
    return f.cellDistance(std::min(i + di, f.width() - 1), std::min(j + dj, f.height() - 1));
  };
  return (1 - a) * (1 - b) * v(0, 0) + a * (1 - b) * v(1, 0) + (1 - a) * b * v(0, 1) + a * b * v(1, 1);
}

}  // namespace

TEST(DistanceField, MatchesBruteForceOnRealMaps) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string root = kinonav::test::sharedMapsDir();
  std::mt19937 rng(2024);
  // Small maps: every cell; large maps: a seeded sample of cells.
  const std::vector<std::pair<std::string, int>> maps = {
      {"ros/lse_arena.yaml", 0},           {"movingai/den312d.map", 0},      {"movingai/random-64-64-10.map", 0},
      {"ros/tb3_sandbox.yaml", 400},       {"ros/depot.yaml", 400},          {"ros/smoothers_world.yaml", 400},
      {"ros/warehouse.yaml", 150},         {"movingai/maze-128-128-2.map", 400}};
  for (const auto& [rel, samples] : maps) {
    SCOPED_TRACE(rel);
    const OccupancyGrid g = loadMap(root + "/" + rel);
    compareOnSample(g, DistanceFieldOptions{true, true}, samples, rng);
    compareOnSample(g, DistanceFieldOptions{false, false}, samples / 4, rng);
  }
}

TEST(DistanceField, MatchesBruteForceOnRandomGrids) {
  // Property test over many seeds: every cell of grids of varied shape, density and options.
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    const int W = 1 + static_cast<int>(rng() % 45), H = 1 + static_cast<int>(rng() % 45);
    const double density = std::vector<double>{0.0, 0.002, 0.02, 0.1, 0.4, 0.9}[seed % 6];
    const double res = std::vector<double>{0.05, 0.03, 1.0, 0.1}[seed % 4];
    OccupancyGrid g(W, H, res, -1.0 * (seed % 5), 0.5 * (seed % 3));
    g.source = "random seed " + std::to_string(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) {
        const double r = u(rng);
        if (r < density) {
          g.set(cx, cy, CellState::Occupied);
        } else if (r < density * 1.3) {
          g.set(cx, cy, CellState::Unknown);
        }
      }
    const DistanceFieldOptions options{(seed / 2) % 2 == 0, (seed / 3) % 2 == 0};
    SCOPED_TRACE(g.source + " " + std::to_string(W) + "x" + std::to_string(H));
    compareOnSample(g, options, 0, rng);
  }
}

TEST(DistanceField, WorldQueriesUseTheContainingCell) {
  OccupancyGrid g(10, 8, 0.5, -2.0, 3.0);
  g.set(2, 3, CellState::Occupied);
  const DistanceField f(g, {true, false});
  const Eigen::Vector2d c = g.cellCenter(6, 6);
  EXPECT_DOUBLE_EQ(f.distance(c.x(), c.y()), f.cellDistance(6, 6));
  EXPECT_DOUBLE_EQ(f.distance(c.x() + 0.24, c.y() - 0.24), f.cellDistance(6, 6));
  EXPECT_NEAR(f.cellDistance(6, 6), 0.5 * std::hypot(4, 3), 1e-6);
  EXPECT_EQ(f.distance(-2.01, 3.5), 0.0);
  EXPECT_EQ(f.distance(3.0, 7.0), 0.0);  // x = 3.0 is the right edge: outside
  EXPECT_EQ(f.distance(std::nan(""), 4.0), 0.0);
  EXPECT_EQ(f.interpolate(std::nan(""), 4.0), 0.0);
}

TEST(DistanceField, BilinearInterpolationMatchesReference) {
  std::mt19937 rng(99);
  for (int trial = 0; trial < 20; ++trial) {
    const int W = 1 + static_cast<int>(rng() % 30), H = 1 + static_cast<int>(rng() % 30);
    const double res = 0.05 + 0.01 * (trial % 7), ox = -1.3 + 0.1 * trial, oy = 2.2 - 0.2 * trial;
    OccupancyGrid g(W, H, res, ox, oy);
    for (int k = 0; k < 1 + W * H / 15; ++k) g.set(rng() % W, rng() % H, CellState::Occupied);
    const DistanceField f(g);
    std::uniform_real_distribution<double> ux(ox, ox + W * res), uy(oy, oy + H * res);
    for (int q = 0; q < 400; ++q) {
      const double x = ux(rng), y = uy(rng);
      if (!g.containsPoint(x, y)) continue;
      EXPECT_NEAR(f.interpolate(x, y), bilinearReference(f, ox, oy, x, y), 1e-9) << x << "," << y;
    }
    // At cell centres the interpolation is the cell value.
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) {
        const Eigen::Vector2d c = g.cellCenter(cx, cy);
        EXPECT_NEAR(f.interpolate(c.x(), c.y()), f.cellDistance(cx, cy), 1e-9);
      }
  }
}

TEST(DistanceField, GradientMatchesFiniteDifferences) {
  std::mt19937 rng(5);
  OccupancyGrid g(40, 30, 0.1, 0.0, 0.0);
  for (int k = 0; k < 25; ++k) g.set(rng() % 40, rng() % 30, CellState::Occupied);
  const DistanceField f(g);
  std::uniform_real_distribution<double> ux(0.0, 4.0), uy(0.0, 3.0);
  int checked = 0;
  for (int q = 0; q < 2000; ++q) {
    const double x = ux(rng), y = uy(rng);
    // Within one bilinear patch the function is smooth: stay clear of the centre lines.
    const double fx = x / 0.1 - 0.5 - std::floor(x / 0.1 - 0.5), fy = y / 0.1 - 0.5 - std::floor(y / 0.1 - 0.5);
    if (fx < 0.01 || fx > 0.99 || fy < 0.01 || fy > 0.99) continue;
    Eigen::Vector2d grad;
    f.interpolate(x, y, &grad);
    const double h = 1e-5;
    const double gx = (f.interpolate(x + h, y) - f.interpolate(x - h, y)) / (2 * h);
    const double gy = (f.interpolate(x, y + h) - f.interpolate(x, y - h)) / (2 * h);
    EXPECT_NEAR(grad.x(), gx, 1e-5) << x << "," << y;
    EXPECT_NEAR(grad.y(), gy, 1e-5) << x << "," << y;
    ++checked;
  }
  EXPECT_GT(checked, 1000);
  // In the outer half cell the value is clamped, so is the gradient.
  Eigen::Vector2d grad;
  f.interpolate(0.02, 1.53, &grad);
  EXPECT_EQ(grad.x(), 0.0);
  f.interpolate(2.03, 2.98, &grad);
  EXPECT_EQ(grad.y(), 0.0);
}

namespace {
OccupancyGrid randomGrid(std::mt19937& rng, int W, int H, double density) {
  OccupancyGrid g(W, H, std::vector<double>{0.05, 0.1, 0.25}[rng() % 3], -1.5, 2.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int cy = 0; cy < H; ++cy)
    for (int cx = 0; cx < W; ++cx) {
      const double r = u(rng);
      if (r < density) g.set(cx, cy, CellState::Occupied);
      else if (r < 1.3 * density) g.set(cx, cy, CellState::Unknown);
    }
  return g;
}

/// A few clusters of changed cells (a moved disc, a cleared patch, an edge cell).
void changeSomeCells(OccupancyGrid& g, std::mt19937& rng) {
  const int clusters = 1 + static_cast<int>(rng() % 3);
  for (int k = 0; k < clusters; ++k) {
    const int x = static_cast<int>(rng() % g.width()), y = static_cast<int>(rng() % g.height());
    const int r = static_cast<int>(rng() % 4);
    const auto state = static_cast<CellState>(rng() % 3);
    for (int cy = std::max(0, y - r); cy <= std::min(g.height() - 1, y + r); ++cy)
      for (int cx = std::max(0, x - r); cx <= std::min(g.width() - 1, x + r); ++cx) g.set(cx, cy, state);
  }
  if (rng() % 2 == 0) g.set(0, static_cast<int>(rng() % g.height()), CellState::Occupied);  // at the edge
}

void expectSameField(const DistanceField& a, const DistanceField& b) {
  ASSERT_EQ(a.width(), b.width());
  ASSERT_EQ(a.height(), b.height());
  for (int cy = 0; cy < a.height(); ++cy)
    for (int cx = 0; cx < a.width(); ++cx)
      ASSERT_EQ(a.cellDistance(cx, cy), b.cellDistance(cx, cy)) << "cell " << cx << "," << cy;  // bit for bit
}
}  // namespace

TEST(DistanceField, BoundedFieldIsTheExactFieldCappedAtTheHorizon) {
  for (unsigned seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    const OccupancyGrid g = randomGrid(rng, 1 + static_cast<int>(rng() % 50), 1 + static_cast<int>(rng() % 50),
                                       std::vector<double>{0.0, 0.003, 0.02, 0.2}[seed % 4]);
    DistanceFieldOptions exact{seed % 2 == 0, (seed / 2) % 2 == 0};
    DistanceFieldOptions bounded = exact;
    bounded.max_distance = std::vector<double>{0.3, 1.0, 2.5}[seed % 3];
    const DistanceField e(g, exact), b(g, bounded);
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int cy = 0; cy < g.height(); ++cy)
      for (int cx = 0; cx < g.width(); ++cx)
        ASSERT_EQ(b.cellDistance(cx, cy), std::min(e.cellDistance(cx, cy), static_cast<double>(static_cast<float>(bounded.max_distance))));
  }
}

TEST(DistanceField, LocalUpdateEqualsAFreshTransform) {
  // Property test: a bounded field updated around the changed cells is bit for bit the field a
  // fresh transform of the changed grid gives, over random grids, changes (edges included),
  // horizons and options; several updates in a row.
  for (unsigned seed = 1; seed <= 150; ++seed) {
    std::mt19937 rng(seed);
    OccupancyGrid g = randomGrid(rng, 1 + static_cast<int>(rng() % 70), 1 + static_cast<int>(rng() % 70),
                                 std::vector<double>{0.0, 0.005, 0.03, 0.3}[seed % 4]);
    DistanceFieldOptions options{seed % 2 == 0, (seed / 2) % 2 == 0, std::vector<double>{0.2, 0.8, 3.0}[seed % 3]};
    DistanceField field(g, options);
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int step = 0; step < 3; ++step) {
      const OccupancyGrid before = g;
      changeSomeCells(g, rng);
      field.update(g, changedCellBoxes(before, g, static_cast<int>(rng() % 10)));
      expectSameField(field, DistanceField(g, options));
    }
  }
}

namespace {
/// Lidar-like noise at obstacle edges: a few cells next to an obstacle / free boundary flip, some
/// gaining and some losing their obstacle (both in one update), some Unknown.
void flipSomeEdgeCells(OccupancyGrid& g, std::mt19937& rng) {
  const int flips = 1 + static_cast<int>(rng() % 12);
  for (int k = 0, tries = 0; k < flips && tries < 1000; ++tries) {
    const int cx = static_cast<int>(rng() % g.width()), cy = static_cast<int>(rng() % g.height());
    const CellState s = g.at(cx, cy);
    bool edge = false;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (g.inside(cx + dx, cy + dy) && (g.at(cx + dx, cy + dy) == CellState::Free) != (s == CellState::Free)) edge = true;
    if (!edge) continue;
    g.set(cx, cy, s == CellState::Free ? (rng() % 5 == 0 ? CellState::Unknown : CellState::Occupied) : CellState::Free);
    ++k;
  }
}
}  // namespace

TEST(DistanceField, EdgeNoiseUpdatesEqualAFreshTransformAndReportEveryChangedCell) {
  // Property test: the loop's case, a known world whose obstacle edges flip a few cells per scan,
  // twenty updates in a row. Every value equals a fresh transform's (bit for bit), and every cell
  // whose value changed lies in one of the boxes update() returns.
  for (unsigned seed = 1; seed <= 80; ++seed) {
    std::mt19937 rng(seed);
    const int W = 20 + static_cast<int>(rng() % 70), H = 20 + static_cast<int>(rng() % 70);
    OccupancyGrid g = randomGrid(rng, W, H, 0.0);
    for (int k = 0; k < 6; ++k) {  // walls and blocks
      const int x = static_cast<int>(rng() % W), y = static_cast<int>(rng() % H);
      const int w = 1 + static_cast<int>(rng() % 15), h = 1 + static_cast<int>(rng() % 4);
      for (int cy = y; cy < std::min(H, y + (k % 2 ? w : h)); ++cy)
        for (int cx = x; cx < std::min(W, x + (k % 2 ? h : w)); ++cx) g.set(cx, cy, CellState::Occupied);
    }
    DistanceFieldOptions options{seed % 2 == 0, (seed / 2) % 2 == 0, std::vector<double>{0.3, 0.8, 1.5}[seed % 3]};
    DistanceField field(g, options);
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int step = 0; step < 20; ++step) {
      const OccupancyGrid before = g;
      const DistanceField old = field;
      flipSomeEdgeCells(g, rng);
      const std::vector<CellBox> dirty = field.update(g, changedCellBoxes(before, g, static_cast<int>(rng() % 10)));
      expectSameField(field, DistanceField(g, options));
      for (int cy = 0; cy < H; ++cy)
        for (int cx = 0; cx < W; ++cx) {
          if (field.cellDistance(cx, cy) == old.cellDistance(cx, cy)) continue;
          bool held = false;
          for (const CellBox& b : dirty) held = held || b.contains(cx, cy);
          ASSERT_TRUE(held) << "step " << step << ": cell " << cx << "," << cy << " changed outside the returned boxes";
        }
    }
  }
}

TEST(DistanceField, LocalUpdateNeedsABoundAndTheSameGeometry) {
  OccupancyGrid g(10, 10, 0.1);
  DistanceField unbounded(g);
  EXPECT_THROW(unbounded.update(g, {CellBox{1, 1, 1, 1}}), std::invalid_argument);
  DistanceField bounded(g, DistanceFieldOptions{true, true, 0.5});
  EXPECT_THROW(bounded.update(OccupancyGrid(10, 11, 0.1), {}), std::invalid_argument);
  EXPECT_THROW(DistanceField(g, DistanceFieldOptions{true, true, 0.0}), std::invalid_argument);
}
