#include "kinonav/planning/GeodesicDistance.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>
#include <random>

namespace kinonav {
namespace {

/// Independent reference: full Dijkstra over coarse cells with the rules of GeodesicDistance.h
/// written from the fine cells' side: every pair of free fine cells that touch (by a side or a
/// corner) in two different coarse cells opens the crossing between those two (an edge when they
/// are axis neighbours, the corner when diagonal ones); a diagonal step also exists through a side
/// cell whose two edges are open. Each step costs its length times \p axis or \p diagonal.
std::vector<double> dijkstra(const Costmap& map, int factor, int goal, std::uint8_t threshold, double axis = 1.0,
                             double diagonal = 1.0) {
  const int fw = map.grid().width(), fh = map.grid().height();
  const int W = (fw + factor - 1) / factor, H = (fh + factor - 1) / factor;
  const auto fineFree = [&](int x, int y) { return x >= 0 && y >= 0 && x < fw && y < fh && map.cellCost(x, y) < threshold; };
  std::vector<char> free(static_cast<std::size_t>(W) * H, 0);
  // crossing[c][k]: from coarse cell c to its neighbour (dx, dy) = k-th of the 8 directions.
  const int ddx[8] = {1, 1, 0, -1, -1, -1, 0, 1}, ddy[8] = {0, 1, 1, 1, 0, -1, -1, -1};
  std::vector<std::array<char, 8>> crossing(free.size(), std::array<char, 8>{});
  for (int y = 0; y < fh; ++y)
    for (int x = 0; x < fw; ++x) {
      if (!fineFree(x, y)) continue;
      const int c = (y / factor) * W + x / factor;
      free[c] = 1;
      for (int k = 0; k < 8; ++k) {
        const int nx = x + ddx[k], ny = y + ddy[k];
        if (!fineFree(nx, ny)) continue;
        const int cdx = nx / factor - x / factor, cdy = ny / factor - y / factor;
        for (int j = 0; j < 8; ++j)
          if (ddx[j] == cdx && ddy[j] == cdy) crossing[c][j] = 1;
      }
    }
  const auto cellAt = [&](int x, int y) { return x >= 0 && y >= 0 && x < W && y < H ? y * W + x : -1; };
  const auto step8 = [&](int x, int y, int dx, int dy) {  // a step of the grid
    const int n = cellAt(x + dx, y + dy);
    if (n < 0 || !free[n]) return false;
    int k = 0;
    while (ddx[k] != dx || ddy[k] != dy) ++k;
    if (crossing[y * W + x][k]) return true;
    if (dx == 0 || dy == 0) return false;
    const auto edge = [&](int px, int py, int ex, int ey) {
      int j = 0;
      while (ddx[j] != ex || ddy[j] != ey) ++j;
      return cellAt(px, py) >= 0 && crossing[py * W + px][j] != 0;
    };
    return (edge(x, y, dx, 0) && edge(x + dx, y, 0, dy)) || (edge(x, y, 0, dy) && edge(x, y + dy, dx, 0));
  };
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
        const int n = cellAt(x + dx, y + dy);
        if (n < 0 || !free[n] || !step8(x, y, dx, dy)) continue;
        const double ng = g + ((dx && dy) ? std::sqrt(2.0) * diagonal : axis) * s;
        if (ng < d[n]) {
          d[n] = ng;
          q.push({ng, n});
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


TEST(GeodesicDistance, PassesOnlyWhereFreeFineCellsTouchAcrossACellEdge) {
  // A wall 11 fine cells thick (x 2.35..2.9 m) holding a free pocket that fills coarse cell
  // (10, 9): the pocket's coarse cell and its two neighbours in the row are free coarse cells, but
  // no free fine cell of the pocket touches one outside, so the centre cannot pass there.
  for (const bool door : {false, true}) {
    OccupancyGrid g(100, 100, 0.05);
    for (int y = 0; y < 100; ++y)
      for (int x = 47; x <= 57; ++x)
        if (!(x >= 50 && x <= 54 && y >= 45 && y <= 49) && !(door && y == 10)) g.set(x, y, CellState::Occupied);
    RobotModel robot;
    const Costmap map(g, robot, CostmapParams{0.0, 3.0, 1.0, 0.0, true});
    {
      GeodesicDistance geo(map, costs::kLethal, 0.25);
      ASSERT_TRUE(geo.setGoal(4.0, 2.4, 1.0, 2.4));
      // The pocket is a free coarse cell that no step leads into.
      EXPECT_EQ(geo.distance(2.6, 2.4), GeodesicDistance::kUnreachable);
      if (door) {
        // The way is through the door at y = 0.5 m, down and back up: about 5.1 m straight.
        EXPECT_GT(geo.distance(1.0, 2.4), 4.5);
        EXPECT_LT(geo.distance(1.0, 2.4), 5.5);
      } else {
        EXPECT_EQ(geo.distance(1.0, 2.4), GeodesicDistance::kUnreachable);
      }
    }
  }
}

/// Exact shortest paths of the centre through the free fine cells (their closed union, as the
/// point look-ups of the checker see it): a visibility graph over the obstacles' convex corners.
class VisibilityPaths {
public:
  VisibilityPaths(const Costmap& map, std::uint8_t threshold) : map_(map), threshold_(threshold) {
    const int w = map.grid().width(), h = map.grid().height();
    for (int j = 1; j < h; ++j)
      for (int i = 1; i < w; ++i) {
        const int blocked = !freeFine(i - 1, j - 1) + !freeFine(i, j - 1) + !freeFine(i - 1, j) + !freeFine(i, j);
        if (blocked == 1) vertices_.push_back({i * map.resolution(), j * map.resolution()});
      }
  }
  std::size_t vertices() const { return vertices_.size(); }

  /// Dijkstra over the corners from the goal (the last node).
  void setGoal(double gx, double gy) {
    nodes_ = vertices_;
    nodes_.push_back({gx, gy});
    const std::size_t n = nodes_.size();
    dist_.assign(n, GeodesicDistance::kUnreachable);
    std::vector<char> done(n, 0);
    dist_[n - 1] = 0.0;
    for (;;) {
      std::size_t u = n;
      for (std::size_t i = 0; i < n; ++i)
        if (!done[i] && dist_[i] < GeodesicDistance::kUnreachable && (u == n || dist_[i] < dist_[u])) u = i;
      if (u == n) break;
      done[u] = 1;
      for (std::size_t v = 0; v < n; ++v) {
        if (done[v]) continue;
        const double len = std::hypot(nodes_[v][0] - nodes_[u][0], nodes_[v][1] - nodes_[u][1]);
        if (dist_[u] + len < dist_[v] && visible(nodes_[u], nodes_[v])) dist_[v] = dist_[u] + len;
      }
    }
  }
  /// Length of the shortest free path from (x, y) to the goal.
  double length(double x, double y) const {
    const std::array<double, 2> p{x, y};
    double best = GeodesicDistance::kUnreachable;
    for (std::size_t v = 0; v < nodes_.size(); ++v) {
      const double len = std::hypot(nodes_[v][0] - x, nodes_[v][1] - y);
      if (dist_[v] + len < best && visible(p, nodes_[v])) best = dist_[v] + len;
    }
    return best;
  }
  /// A point is free when a free fine cell holds it (boundaries count for both sides).
  bool freePoint(double x, double y) const {
    const double fx = x / map_.resolution(), fy = y / map_.resolution();
    const auto cells = [](double f, int out[2]) {
      out[0] = static_cast<int>(std::floor(f));
      out[1] = std::fabs(f - std::round(f)) < 1e-9 ? static_cast<int>(std::round(f)) - 1 : out[0];
    };
    int cx[2], cy[2];
    cells(fx, cx);
    cells(fy, cy);
    for (int a : cx)
      for (int b : cy)
        if (freeFine(a, b)) return true;
    return false;
  }

private:
  bool freeFine(int x, int y) const {
    return x >= 0 && y >= 0 && x < map_.grid().width() && y < map_.grid().height() && map_.cellCost(x, y) < threshold_;
  }
  bool visible(const std::array<double, 2>& a, const std::array<double, 2>& b) const {
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int steps = std::max(2, static_cast<int>(std::ceil(len / (map_.resolution() / 20.0))));
    for (int i = 1; i < steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      if (!freePoint(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))) return false;
    }
    return true;
  }
  const Costmap& map_;
  std::uint8_t threshold_;
  std::vector<std::array<double, 2>> vertices_, nodes_;
  std::vector<double> dist_;
};

TEST(GeodesicDistance, LowerBoundIsBelowTheShortestCentrePathThroughClutter) {
  // Random 4 m x 3.2 m maps of scattered fine cells, boxes and one-cell walls with narrow doors
  // (1-3 fine cells), coarse cells of 5 x 5: the bound never exceeds the exact shortest free path;
  // it is not trivial (the grid cost before its end correction is most of the path), and from
  // cell centres the grid cost is above the path on some queries (so the grid ratio matters).
  std::mt19937 rng(21);
  int checked = 0, tight = 0, longer = 0;
  for (int trial = 0; trial < 12; ++trial) {
    OccupancyGrid g(80, 64, 0.05);
    std::bernoulli_distribution speck(0.012);
    for (int y = 0; y < 64; ++y)
      for (int x = 0; x < 80; ++x)
        if (speck(rng)) g.set(x, y, CellState::Occupied);
    std::uniform_int_distribution<int> X(0, 79), Y(0, 63), S(1, 8), Door(1, 3);
    for (int b = 0; b < 6; ++b) {
      const int x0 = X(rng), y0 = Y(rng);
      test::occupyCells(g, x0, y0, std::min(80, x0 + S(rng)), std::min(64, y0 + S(rng)));
    }
    for (int w = 0; w < 3; ++w) {
      const bool vertical = w != 1;
      const int at = vertical ? X(rng) : Y(rng), len = vertical ? 64 : 80;
      const int d0 = std::uniform_int_distribution<int>(0, len - 4)(rng), d1 = std::uniform_int_distribution<int>(0, len - 4)(rng);
      const int w0 = Door(rng), w1 = Door(rng);
      for (int k = 0; k < len; ++k) {
        if ((k >= d0 && k < d0 + w0) || (k >= d1 && k < d1 + w1)) continue;
        if (vertical) g.set(at, k, CellState::Occupied);
        else g.set(k, at, CellState::Occupied);
      }
    }
    RobotModel robot;
    const Costmap map(g, robot, CostmapParams{0.0, 3.0, 1.0, 0.0, true});
    VisibilityPaths paths(map, costs::kLethal);
    ASSERT_GT(paths.vertices(), 20u);
    std::uniform_real_distribution<double> PX(0.0, 4.0), PY(0.0, 3.2);
    const auto freeRandomPoint = [&](double& x, double& y) {
      do {
        x = PX(rng), y = PY(rng);
      } while (!paths.freePoint(x, y));
    };
    const auto freeRandomCentre = [&](double& x, double& y) {
      do {
        x = (std::floor(PX(rng) / 0.25) + 0.5) * 0.25, y = (std::floor(PY(rng) / 0.25) + 0.5) * 0.25;
      } while (y > 3.2 || !paths.freePoint(x, y));
    };
    double gx = 0.0, gy = 0.0;
    freeRandomCentre(gx, gy);  // the goal at a coarse cell's centre
    paths.setGoal(gx, gy);
    GeodesicDistance geo(map, costs::kLethal, 0.25);
    for (int q = 0; q < 50; ++q) {
      // Half the starts at coarse cell centres.
      const bool centre = q % 2 == 1;
      double x = 0.0, y = 0.0;
      if (centre) freeRandomCentre(x, y);
      else freeRandomPoint(x, y);
      ASSERT_TRUE(geo.setGoal(gx, gy, x, y));
      const double length = paths.length(x, y);
      const double bound = geo.lowerBound(x, y);
      if (length == GeodesicDistance::kUnreachable) continue;  // (the grid may still pass: optimistic)
      ASSERT_NE(bound, GeodesicDistance::kUnreachable) << "trial " << trial;
      EXPECT_LE(bound, length + 1e-9) << "trial " << trial << " (" << x << ", " << y << ") -> (" << gx << ", " << gy << ")";
      if (centre) longer += geo.distance(x, y) > length + 1e-9;
      ++checked;
      if (length > 1.5) tight += geo.distance(x, y) > 0.85 * length;
    }
  }
  EXPECT_GT(checked, 300);
  EXPECT_GT(tight, checked / 4);
  EXPECT_GT(longer, 10);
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
  // Odd trials: a = 0, the soft cost alone (the omni heuristic's third bound).
  std::mt19937 rng(11);
  int checked = 0, longOnes = 0, tight = 0, softAloneUseful = 0;
  for (int trial = 0; trial < 10; ++trial) {
    const Costmap map = boxMap(rng);
    const GeodesicCostRate rate{trial % 2 == 0 ? 1.0 / 0.75 : 0.0, 5.0};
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
      if (rate.per_metre == 0.0) {
        if (bound > 0.0) ++softAloneUseful;
      } else if (len > 4.0) {
        ++longOnes;
        if (c > 0.5 * integral) ++tight;
      }
    }
  }
  EXPECT_GT(checked, 300);
  // The soft cost alone is above 0 on some (straight free segments run mostly where F is small, and
  // the end correction is a cell diagonal at rho_c C_max).
  EXPECT_GT(softAloneUseful, 3);
  // A bound, and a useful one: the grid cost before its fixed end correction (about 2.2 here,
  // which matters less on the planner's 30 m paths) is more than half of the true integral.
  EXPECT_GT(longOnes, 25);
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
  EXPECT_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{0.0, 0.0}), std::invalid_argument);
  EXPECT_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{-1.0, 1.0}), std::invalid_argument);
  EXPECT_NO_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{0.0, 1.0}));
  EXPECT_THROW(GeodesicDistance(map, costs::kInscribed, 0.25, GeodesicCostRate{1.0, -1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
