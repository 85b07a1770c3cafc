#include "kinonav/benchmarking/ReachablePairSampler.h"

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

namespace kinonav {
namespace {

RobotModel disc() {
  RobotModel r;
  r.max_vel_x = 0.5;
  r.acc_lim_x = 1.0;
  r.footprint_radius = 0.15;
  return r;
}

/// Random blocks on a 6 m x 4 m grid, plus a full wall at x = 3 m with one gap when \p gap.
Costmap randomWorld(unsigned seed, bool gap) {
  OccupancyGrid g(120, 80, 0.05);
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> x(0, 119), y(0, 79), size(1, 8);
  for (int k = 0; k < 30; ++k) {
    const int cx = x(rng), cy = y(rng), s = size(rng);
    for (int dy = 0; dy < s; ++dy)
      for (int dx = 0; dx < s; ++dx)
        if (g.inside(cx + dx, cy + dy)) g.set(cx + dx, cy + dy, CellState::Occupied);
  }
  for (int cy = 0; cy < 80; ++cy)
    if (!gap || cy < 30 || cy >= 50) g.set(60, cy, CellState::Occupied);
  CostmapParams p;
  p.inflation_radius = 0.4;
  return Costmap(g, disc(), p);
}

/// Independent reachability: breadth-first search over 4-neighbours below the threshold.
bool reachable(const Costmap& c, int ax, int ay, int bx, int by, std::uint8_t threshold) {
  const int w = c.grid().width(), h = c.grid().height();
  std::vector<char> seen(static_cast<std::size_t>(w) * h, 0);
  std::queue<std::pair<int, int>> q;
  q.push({ax, ay});
  seen[ay * w + ax] = 1;
  while (!q.empty()) {
    const auto [x, y] = q.front();
    q.pop();
    if (x == bx && y == by) return true;
    const int nx[4] = {x + 1, x - 1, x, x}, ny[4] = {y, y, y + 1, y - 1};
    for (int k = 0; k < 4; ++k) {
      if (nx[k] < 0 || ny[k] < 0 || nx[k] >= w || ny[k] >= h || seen[ny[k] * w + nx[k]]) continue;
      if (c.cellCost(nx[k], ny[k]) >= threshold) continue;
      seen[ny[k] * w + nx[k]] = 1;
      q.push({nx[k], ny[k]});
    }
  }
  return false;
}

TEST(TraversableComponents, AgreeWithBreadthFirstSearch) {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const Costmap c = randomWorld(seed, seed % 2 == 0);
    const TraversableComponents comp(c, costs::kInscribed);
    std::mt19937 rng(seed + 100);
    std::uniform_int_distribution<int> x(0, 119), y(0, 79);
    for (int k = 0; k < 200; ++k) {
      const int ax = x(rng), ay = y(rng), bx = x(rng), by = y(rng);
      const bool free = c.cellCost(ax, ay) < costs::kInscribed && c.cellCost(bx, by) < costs::kInscribed;
      ASSERT_EQ(comp.label(ax, ay) >= 0, c.cellCost(ax, ay) < costs::kInscribed);
      const bool same = free && comp.label(ax, ay) == comp.label(bx, by);
      ASSERT_EQ(same, free && reachable(c, ax, ay, bx, by, costs::kInscribed))
          << "seed " << seed << " (" << ax << "," << ay << ") (" << bx << "," << by << ")";
    }
  }
}

TEST(ReachablePairSampler, PairsMeetEveryConstraint) {
  const Costmap c = randomWorld(3, true);
  const TraversableComponents comp(c, costs::kInscribed);
  RandomQueries spec;
  spec.count = 40;
  spec.seed = 11;
  spec.min_distance = 1.5;
  spec.max_distance = 4.0;
  spec.min_clearance = 0.3;
  const auto pairs = sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b.yaml", "queries[0]");
  ASSERT_EQ(pairs.size(), 40u);
  for (const auto& [s, g] : pairs) {
    const double d = std::hypot(g.x - s.x, g.y - s.y);
    EXPECT_GE(d, 1.5);
    EXPECT_LE(d, 4.0);
    EXPECT_GE(c.distance(s.x, s.y), 0.3);
    EXPECT_GE(c.distance(g.x, g.y), 0.3);
    EXPECT_LT(c.cost(s.x, s.y), costs::kInscribed);
    EXPECT_GE(s.yaw, -M_PI);
    EXPECT_LT(s.yaw, M_PI);
    int ax, ay, bx, by;
    c.grid().worldToCell(s.x, s.y, ax, ay);
    c.grid().worldToCell(g.x, g.y, bx, by);
    EXPECT_TRUE(reachable(c, ax, ay, bx, by, costs::kInscribed));
  }
  // The same seed gives the same pairs; another seed others.
  const auto again = sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b.yaml", "queries[0]");
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    EXPECT_EQ(pairs[i].first.x, again[i].first.x);
    EXPECT_EQ(pairs[i].second.yaw, again[i].second.yaw);
  }
  spec.seed = 12;
  const auto other = sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b.yaml", "queries[0]");
  EXPECT_NE(pairs[0].first.x + pairs[0].first.y, other[0].first.x + other[0].first.y);
}

TEST(ReachablePairSampler, AWallWithoutGapKeepsPairsOnOneSide) {
  const Costmap c = randomWorld(5, false);
  const TraversableComponents comp(c, costs::kInscribed);
  RandomQueries spec;
  spec.count = 30;
  spec.seed = 2;
  for (const auto& [s, g] : sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b", "q"))
    EXPECT_EQ(s.x < 3.0, g.x < 3.0);
}

TEST(ReachablePairSampler, FootprintFreePoses) {
  const Costmap c = randomWorld(7, true);
  const TraversableComponents comp(c, costs::kLethal);  // the centre may be close: the footprint decides
  RobotModel rect;
  rect.max_vel_x = 0.5;
  rect.acc_lim_x = 1.0;
  rect.footprint = {{0.3, 0.1}, {-0.3, 0.1}, {-0.3, -0.1}, {0.3, -0.1}};
  const FootprintChecker fp(c, rect);
  RandomQueries spec;
  spec.count = 20;
  spec.seed = 4;
  for (const auto& [s, g] : sampleReachablePairs(c, comp, spec, costs::kLethal, &fp, "b", "q")) {
    EXPECT_FALSE(fp.inCollision(s.x, s.y, s.yaw));
    EXPECT_FALSE(fp.inCollision(g.x, g.y, g.yaw));
  }
}

TEST(ReachablePairSampler, ImpossibleBoundsAreAnInputError) {
  const Costmap c = randomWorld(3, true);
  const TraversableComponents comp(c, costs::kInscribed);
  RandomQueries spec;
  spec.count = 2;
  spec.min_distance = 50.0;  // the map is 6 m x 4 m
  try {
    sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b.yaml", "queries[2]");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("queries[2].random"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("found only 0 of 2"), std::string::npos) << e.what();
  }
  spec.min_distance = 0.0;
  spec.min_clearance = 10.0;
  EXPECT_THROW(sampleReachablePairs(c, comp, spec, costs::kInscribed, nullptr, "b.yaml", "q"), InputError);
}

}  // namespace
}  // namespace kinonav
