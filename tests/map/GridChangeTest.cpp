// changedCellBoxes against the cell-by-cell difference of random grid pairs.

#include "kinonav/map/GridChange.h"

#include <gtest/gtest.h>

#include <random>

using namespace kinonav;

TEST(CellBox, GapUnionAndClip) {
  const CellBox a{0, 0, 2, 2}, b{5, 1, 6, 1};
  EXPECT_EQ(a.gap(b), 2);  // columns 3 and 4 between them
  EXPECT_EQ(b.gap(a), 2);
  EXPECT_EQ(a.gap(CellBox{3, 3, 4, 4}), 0);  // diagonal neighbours touch
  EXPECT_EQ(a.united(b), (CellBox{0, 0, 6, 2}));
  EXPECT_EQ(a.grown(2).clipped(4, 10), (CellBox{0, 0, 3, 4}));
  EXPECT_TRUE((CellBox{5, 5, 9, 9}.clipped(3, 3).empty()));
  EXPECT_EQ((CellBox{1, 2, 3, 5}.area()), 12);
}

TEST(GridChange, BoxesHoldEveryChangedCellAndAreFartherApartThanTheGap) {
  for (unsigned seed = 1; seed <= 200; ++seed) {
    std::mt19937 rng(seed);
    const int W = 1 + static_cast<int>(rng() % 60), H = 1 + static_cast<int>(rng() % 60);
    OccupancyGrid before(W, H, 0.1);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx)
        if (rng() % 5 == 0) before.set(cx, cy, static_cast<CellState>(rng() % 3));
    OccupancyGrid after = before;
    const int changes = static_cast<int>(rng() % 12);
    for (int k = 0; k < changes; ++k) {
      const int cx = static_cast<int>(rng() % W), cy = static_cast<int>(rng() % H);
      after.set(cx, cy, static_cast<CellState>((static_cast<int>(after.at(cx, cy)) + 1 + rng() % 2) % 3));
    }
    const int gap = static_cast<int>(rng() % 8);
    const auto boxes = changedCellBoxes(before, after, gap);
    SCOPED_TRACE("seed " + std::to_string(seed));
    bool anyChange = false;
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx) {
        if (before.at(cx, cy) == after.at(cx, cy)) continue;
        anyChange = true;
        bool held = false;
        for (const auto& b : boxes) held = held || b.contains(cx, cy);
        EXPECT_TRUE(held) << "cell " << cx << "," << cy;
      }
    EXPECT_EQ(anyChange, !boxes.empty());
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      EXPECT_FALSE(boxes[i].empty());
      EXPECT_EQ(boxes[i].clipped(W, H), boxes[i]);
      for (std::size_t j = i + 1; j < boxes.size(); ++j) EXPECT_GT(boxes[i].gap(boxes[j]), gap);
    }
  }
}

TEST(GridChange, RefusesGridsOfDifferentSize) {
  EXPECT_THROW(changedCellBoxes(OccupancyGrid(3, 4, 0.1), OccupancyGrid(4, 3, 0.1), 1), std::invalid_argument);
}

TEST(GridChange, MergingWhereCheaperKeepsEveryCellAndNeverCostsMore) {
  // Property test over random box sets: every cell of the input is in some output box, no output box
  // is empty, the total grown area does not grow, and no two output boxes would be cheaper as one.
  for (unsigned seed = 1; seed <= 300; ++seed) {
    std::mt19937 rng(seed);
    std::vector<CellBox> boxes;
    const int n = static_cast<int>(rng() % 9);
    for (int k = 0; k < n; ++k) {
      const int x = static_cast<int>(rng() % 80), y = static_cast<int>(rng() % 80);
      boxes.push_back(CellBox{x, y, x + static_cast<int>(rng() % 12) - 1, y + static_cast<int>(rng() % 12)});
    }
    const int margin = static_cast<int>(rng() % 20);
    std::vector<CellBox> merged = boxes;
    mergeWhereCheaper(merged, margin);
    SCOPED_TRACE("seed " + std::to_string(seed));
    long long before = 0, after = 0;
    for (const CellBox& b : boxes) {
      if (b.empty()) continue;
      before += b.grown(margin).area();
      for (int cy = b.y0; cy <= b.y1; ++cy)
        for (int cx = b.x0; cx <= b.x1; ++cx) {
          bool held = false;
          for (const CellBox& m : merged) held = held || m.contains(cx, cy);
          ASSERT_TRUE(held) << "cell " << cx << "," << cy;
        }
    }
    for (std::size_t i = 0; i < merged.size(); ++i) {
      EXPECT_FALSE(merged[i].empty());
      after += merged[i].grown(margin).area();
      for (std::size_t j = i + 1; j < merged.size(); ++j)
        EXPECT_GT(merged[i].united(merged[j]).grown(margin).area(),
                  merged[i].grown(margin).area() + merged[j].grown(margin).area());
    }
    EXPECT_LE(after, before);
  }
}
