#include "kinonav/planning/GeodesicDistance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

namespace kinonav {
namespace {

/// Independent reference: full Dijkstra over coarse cells with the same free / corner rules.
std::vector<double> dijkstra(const Costmap& map, int factor, int goal, std::uint8_t threshold) {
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
        const double ng = g + ((dx && dy) ? std::sqrt(2.0) : 1.0) * s;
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

}  // namespace
}  // namespace kinonav
