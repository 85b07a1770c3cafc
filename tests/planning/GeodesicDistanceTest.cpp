#include "kinonav/planning/GeodesicDistance.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

namespace kinonav {
namespace {

/// Independent reference: full Dijkstra over coarse cells with the same free / corner rules, each
/// step costing its length times \p axis (axis steps) or \p diagonal (diagonal steps).
std::vector<double> dijkstra(const Costmap& map, int factor, int goal, std::uint8_t threshold, double axis = 1.0,
                             double diagonal = 1.0) {
  const int W = (map.grid().width() + factor - 1) / factor, H = (map.grid().height() + factor - 1) / factor;
  std::vector<char> free(static_cast<std::size_t>(W) * H, 0);
  for (int cy = 0; cy < map.grid().height(); ++cy)
    for (int cx = 0; cx < map.grid().width(); ++cx)
      if (map.cellCost(cx, cy) < threshold) free[static_cast<std::size_t>(cy / factor) * W + cx / factor] = 1;
  std::vector<double> d(free.size(), GeodesicDistance::kUnreachable);
  if (!free[goal]) return d;
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  d[goal] = 0.0;
  q.push({0.0, goal});
  const double s = factor * map.resolution();
  while (!q.empty()) {
    const auto [g, c] = q.top();
    q.pop();
    if (g > d[c]) continue;
    const int x = c % W, y = c / W;
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        if (!dx && !dy) continue;
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= W || ny >= H || !free[ny * W + nx]) continue;
        if (dx && dy && !free[y * W + nx] && !free[ny * W + x]) continue;
        const double ng = g + ((dx && dy) ? std::sqrt(2.0) * diagonal : axis) * s;
        if (ng < d[ny * W + nx]) {
          d[ny * W + nx] = ng;
          q.push({ng, ny * W + nx});
        }
      }
  }
  return d;
}

TEST(GeodesicDistance, LazyQueriesMatchAFullDijkstra) {
  std::mt19937 rng(4);
  for (int trial = 0; trial < 20; ++trial) {
    OccupancyGrid g(120, 90, 0.05);
    std::bernoulli_distribution blocked(0.08);
    for (int y = 0; y < 90; ++y)
      for (int x = 0; x < 120; ++x)
        if (blocked(rng)) g.set(x, y, CellState::Occupied);
    for (int y = 0; y < 80; ++y) g.set(60, y, CellState::Occupied);  // a long wall
    RobotModel robot;
    robot.footprint_radius = 0.1;
    CostmapParams params;
    params.inflation_radius = 0.3;
    const Costmap map(g, robot, params);
    GeodesicDistance geo(map, costs::kInscribed, 0.25);  // 5 cells per coarse cell
    ASSERT_DOUBLE_EQ(geo.cellSize(), 0.25);
    std::uniform_real_distribution<double> X(0.0, 6.0), Y(0.0, 4.5);
    const double gx = X(rng), gy = Y(rng);
    const bool goalFree = geo.setGoal(gx, gy, X(rng), Y(rng));
    const int W = 24;
    const int goal = static_cast<int>(gy / 0.25) * W + static_cast<int>(gx / 0.25);
    const auto reference = dijkstra(map, 5, goal, costs::kInscribed);
    EXPECT_EQ(goalFree, reference[goal] == 0.0);
    for (int q = 0; q < 200; ++q) {
      const double x = X(rng), y = Y(rng);
      const int cell = static_cast<int>(y / 0.25) * W + static_cast<int>(x / 0.25);
      const double d = geo.distance(x, y);
      if (reference[cell] == GeodesicDistance::kUnreachable)
        EXPECT_EQ(d, GeodesicDistance::kUnreachable);
      else
        EXPECT_NEAR(d, reference[cell], 1e-9) << "trial " << trial;
    }
    EXPECT_EQ(geo.distance(-1.0, 1.0), GeodesicDistance::kUnreachable);
  }
}

TEST(GeodesicDistance, IsOptimisticAboutPartlyFreeCells) {
  // A wall exactly one coarse cell thick (x 2.5..2.75 m) with a 0.1 m gap (2 fine cells): the
  // coarse cell holding the gap counts as free, so the only way through stays open.
  OccupancyGrid g(100, 100, 0.05);
  for (int y = 0; y < 100; ++y)
    for (int x = 50; x < 55; ++x)
      if (y < 48 || y > 49) g.set(x, y, CellState::Occupied);
  RobotModel robot;
  const Costmap map(g, robot, CostmapParams{0.0, 3.0, 1.0, 0.0, true});
  GeodesicDistance geo(map, costs::kLethal, 0.25);
  ASSERT_TRUE(geo.setGoal(4.0, 2.4, 1.0, 2.4));
  EXPECT_NEAR(geo.distance(1.0, 2.4), 3.0, 1e-9);  // straight through the gap's coarse row
  EXPECT_GT(geo.expansions(), 0u);
}


/// 12 m x 9 m: random boxes and a wall with a door; the front end's l1 = 0.2 m, l2 = 0.8 m.
Costmap boxMap(std::mt19937& rng) {
  OccupancyGrid g(240, 180, 0.05);
  std::uniform_int_distribution<int> X(0, 230), Y(0, 170), S(2, 16);
  for (int b = 0; b < 14; ++b) {
    const int x0 = X(rng), y0 = Y(rng), w = S(rng), h = S(rng);
    test::occupyCells(g, x0, y0, std::min(240, x0 + w), std::min(180, y0 + h));
  }
  for (int y = 0; y < 180; ++y)
    if (y < 80 || y > 99) g.set(120, y, CellState::Occupied);
  RobotModel robot;
  robot.footprint_radius = 0.2;
  return Costmap(g, robot, CostmapParams{});
}

TEST(GeodesicDistance, WeightedCostBoundsTimeAndSoftCostOfFreeSegments) {
  // What Kinodynamic A*'s heuristic relies on: with rate a + b F, the corrected grid cost
  // c / 1.0824 - sqrt(2) s maxRate never exceeds integral (a + b F(p)) ds along a motion the
  // centre can make (brute force: 1 mm steps of straight segments whose every step is free).
  std::mt19937 rng(11);
  int checked = 0, longOnes = 0, tight = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Costmap map = boxMap(rng);
    const GeodesicCostRate rate{1.0 / 0.75, 5.0};
    GeodesicDistance geo(map, costs::kInscribed, 0.25, rate);
    std::uniform_real_distribution<double> X(0.0, 12.0), Y(0.0, 9.0);
    for (int q = 0; q < 200; ++q) {
      const double x0 = X(rng), y0 = Y(rng), x1 = X(rng), y1 = Y(rng);
      const double len = std::hypot(x1 - x0, y1 - y0);
      const int steps = std::max(1, static_cast<int>(std::ceil(len / 0.001)));
      double integral = 0.0;
      bool free = true;
      for (int i = 0; i <= steps && free; ++i) {
        const double t = static_cast<double>(i) / steps;
        const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
        free = map.cost(x, y) < costs::kInscribed;
        const double w = (i == 0 || i == steps) ? 0.5 : 1.0;  // trapezoid rule
        integral += w * (rate.per_metre + rate.soft_per_metre * map.softCost(x, y)) * len / steps;
      }
      if (!free) continue;
      ASSERT_TRUE(geo.setGoal(x1, y1, x0, y0));
      const double c = geo.distance(x0, y0);
      ASSERT_NE(c, GeodesicDistance::kUnreachable);
      const double bound = geo.lowerBound(x0, y0);
      ASSERT_DOUBLE_EQ(bound, std::max(0.0, c / 1.0824 - std::sqrt(2.0) * geo.cellSize() * geo.maxRate()));
      EXPECT_LE(bound, integral + 1e-9) << "trial " << trial << " (" << x0 << ", " << y0 << ") -> (" << x1 << ", "
                                        << y1 << ")";
      ++checked;
      if (len > 4.0) {
        ++longOnes;
        if (c > 0.5 * integral) ++tight;
      }
    }
  }
  EXPECT_GT(checked, 300);
  // A bound, and a useful one: the grid cost before its fixed end correction (about 2.2 here,
  // which matters less on the planner's 30 m paths) is more than half of the true integral.
  EXPECT_GT(longOnes, 50);
  EXPECT_GT(tight, longOnes * 3 / 4);
}

TEST(GeodesicDistance, DiagonalStepsAtTheirOwnRateMatchAFullDijkstra) {
  // The octagonal gauge of VelocityGauge (1 / 0.75 s/m on axis steps, 1 / 0.707 s/m on diagonals),
  // and a velocity box without a speed bound (diagonals faster: 1 / 1.06 s/m).
  std::mt19937 rng(8);
  for (int trial = 0; trial < 6; ++trial) {
    const double axis = 1.0 / 0.75, diagonal = trial % 2 == 0 ? 1.0 / std::sqrt(0.5) : 1.0 / std::hypot(0.75, 0.75);
    const Costmap map = boxMap(rng);
    GeodesicCostRate rate;
    rate.per_metre = axis;
    rate.diagonal_per_metre = diagonal;
    rate.grid_ratio = 1.0;
    GeodesicDistance geo(map, costs::kInscribed, 0.25, rate);
    std::uniform_real_distribution<double> X(0.0, 12.0), Y(0.0, 9.0);
    const double gx = X(rng), gy = Y(rng);
    const bool goalFree = geo.setGoal(gx, gy, X(rng), Y(rng));
    const int W = 48;
    const int goal = static_cast<int>(gy / 0.25) * W + static_cast<int>(gx / 0.25);
    const auto reference = dijkstra(map, 5, goal, costs::kInscribed, axis, diagonal);
    EXPECT_EQ(goalFree, reference[goal] == 0.0);
    int reached = 0;
    for (int q = 0; q < 200; ++q) {
      const double x = X(rng), y = Y(rng);
      const int cell = static_cast<int>(y / 0.25) * W + static_cast<int>(x / 0.25);
      const double d = geo.distance(x, y);
      if (reference[cell] == GeodesicDistance::kUnreachable) {
        EXPECT_EQ(d, GeodesicDistance::kUnreachable);
        continue;
      }
      EXPECT_NEAR(d, reference[cell], 1e-9) << "trial " << trial;
      // grid_ratio 1: lowerBound is the grid cost less the fixed end correction only.
      EXPECT_NEAR(geo.lowerBound(x, y), std::max(0.0, d - std::sqrt(2.0) * 0.25 * std::max(axis, diagonal)), 1e-9);
      ++reached;
    }
    EXPECT_GT(reached, 50);
  }
  GeodesicCostRate ratio;
  ratio.grid_ratio = 0.9;
  EXPECT_THROW(GeodesicDistance(boxMap(rng), costs::kInscribed, 0.25, ratio), std::invalid_argument);
}

TEST(GeodesicDistance, ConstantRateScalesTheDistance) {
  std::mt19937 rng(5);
  const Costmap map = boxMap(rng);
  GeodesicDistance metres(map, costs::kInscribed, 0.25);
  GeodesicDistance scaled(map, costs::kInscribed, 0.25, GeodesicCostRate{1.5, 0.0});
  ASSERT_TRUE(metres.setGoal(11.5, 8.5, 0.5, 0.5) == scaled.setGoal(11.5, 8.5, 0.5, 0.5));
  std::uniform_real_distribution<double> X(0.0, 12.0), Y(0.0, 9.0);
  for (int q = 0; q < 200; ++q) {
    const double x = X(rng), y = Y(rng);
    const double d = metres.distance(x, y);
    if (d == GeodesicDistance::kUnreachable)
      EXPECT_EQ(scaled.distance(x, y), GeodesicDistance::kUnreachable);
    else
      EXPECT_NEAR(scaled.distance(x, y), 1.5 * d, 1e-9);
  }
  EXPECT_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{1.0, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
