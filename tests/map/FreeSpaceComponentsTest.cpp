#include "kinonav/map/FreeSpaceComponents.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace kinonav;

namespace {
/// Grid from text rows (top row first): '.' free, '#' occupied, '?' unknown.
OccupancyGrid fromRows(const std::vector<std::string>& rows) {
  const int H = static_cast<int>(rows.size()), W = static_cast<int>(rows[0].size());
  OccupancyGrid g(W, H, 1.0);
  for (int r = 0; r < H; ++r)
    for (int c = 0; c < W; ++c)
      g.set(c, H - 1 - r, rows[r][c] == '.' ? CellState::Free : rows[r][c] == '#' ? CellState::Occupied : CellState::Unknown);
  return g;
}
}  // namespace

TEST(FreeSpaceComponents, FourConnectedRegions) {
  const OccupancyGrid g = fromRows({
      "..#..",
      "..#..",
      "###?#",
      ".#.#.",
  });
  const FreeSpaceComponents c(g);
  // Top-left block, top-right block, and three single cells in the bottom row (diagonal contact
  // does not connect; unknown does not connect).
  EXPECT_EQ(c.count(), 5);
  EXPECT_TRUE(c.connected(0, 3, 1, 2));
  EXPECT_FALSE(c.connected(0, 3, 3, 3));
  EXPECT_FALSE(c.connected(0, 0, 2, 0));
  EXPECT_EQ(c.label(2, 3), -1);  // occupied
  EXPECT_EQ(c.label(3, 1), -1);  // unknown
  EXPECT_EQ(c.label(-1, 0), -1);
  EXPECT_EQ(c.size(c.label(0, 3)), 4u);
  EXPECT_EQ(c.size(c.label(0, 0)), 1u);
  EXPECT_EQ(c.size(c.largest()), 4u);
}

TEST(FreeSpaceComponents, MatchesUnionFindOnRandomGrids) {
  // Independent reference: union-find over edge-adjacent free cells.
  for (unsigned seed = 1; seed <= 100; ++seed) {
    std::mt19937 rng(seed);
    const int W = 1 + static_cast<int>(rng() % 30), H = 1 + static_cast<int>(rng() % 30);
    OccupancyGrid g(W, H, 1.0);
    const unsigned density = 20 + seed % 50;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (rng() % 100 < density) g.set(x, y, rng() % 4 ? CellState::Occupied : CellState::Unknown);
    std::vector<int> parent(static_cast<std::size_t>(W) * H);
    for (std::size_t i = 0; i < parent.size(); ++i) parent[i] = static_cast<int>(i);
    std::function<int(int)> find = [&](int i) { return parent[i] == i ? i : parent[i] = find(parent[i]); };
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x) {
        if (g.at(x, y) != CellState::Free) continue;
        if (x + 1 < W && g.at(x + 1, y) == CellState::Free) parent[find(y * W + x)] = find(y * W + x + 1);
        if (y + 1 < H && g.at(x, y + 1) == CellState::Free) parent[find(y * W + x)] = find((y + 1) * W + x);
      }
    std::set<int> roots;
    for (int y = 0; y < H; ++y)
      for (int x = 0; x < W; ++x)
        if (g.at(x, y) == CellState::Free) roots.insert(find(y * W + x));
    const FreeSpaceComponents c(g);
    ASSERT_EQ(c.count(), static_cast<int>(roots.size())) << "seed " << seed;
    for (int k = 0; k < 200; ++k) {
      const int ax = rng() % W, ay = rng() % H, bx = rng() % W, by = rng() % H;
      const bool bothFree = g.at(ax, ay) == CellState::Free && g.at(bx, by) == CellState::Free;
      EXPECT_EQ(c.connected(ax, ay, bx, by), bothFree && find(ay * W + ax) == find(by * W + bx)) << "seed " << seed;
    }
  }
}
