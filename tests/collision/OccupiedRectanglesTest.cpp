// Merged rectangles cover exactly the obstacle cells, without overlaps.

#include "kinonav/collision/OccupiedRectangles.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <random>

namespace kinonav {
namespace {

void expectExactCover(const OccupancyGrid& g, bool unknownIsObstacle) {
  const auto rects = occupiedRectangles(g, unknownIsObstacle);
  std::vector<int> covered(static_cast<std::size_t>(g.width()) * g.height(), 0);
  for (const CellRect& r : rects) {
    ASSERT_TRUE(r.x0 >= 0 && r.y0 >= 0 && r.x1 <= g.width() && r.y1 <= g.height() && r.x0 < r.x1 && r.y0 < r.y1);
    for (int cy = r.y0; cy < r.y1; ++cy)
      for (int cx = r.x0; cx < r.x1; ++cx) ++covered[static_cast<std::size_t>(cy) * g.width() + cx];
  }
  std::size_t runs = 0;
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) {
      const CellState s = g.at(cx, cy);
      const bool obstacle = s == CellState::Occupied || (unknownIsObstacle && s == CellState::Unknown);
      ASSERT_EQ(covered[static_cast<std::size_t>(cy) * g.width() + cx], obstacle ? 1 : 0) << cx << "," << cy;
      const bool prevObstacle = cx > 0 && (g.at(cx - 1, cy) == CellState::Occupied ||
                                           (unknownIsObstacle && g.at(cx - 1, cy) == CellState::Unknown));
      runs += obstacle && !prevObstacle;
    }
  EXPECT_LE(rects.size(), runs);  // never worse than one box per row run
}

TEST(OccupiedRectanglesTest, ExactCoverOnRandomGrids) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    OccupancyGrid g(1 + trial % 37, 1 + (trial * 7) % 29, 0.1);
    const double density = 0.1 + 0.8 * u(rng);
    for (int cy = 0; cy < g.height(); ++cy)
      for (int cx = 0; cx < g.width(); ++cx) {
        const double p = u(rng);
        g.set(cx, cy, p < density ? CellState::Occupied : p < density + 0.05 ? CellState::Unknown : CellState::Free);
      }
    expectExactCover(g, true);
    expectExactCover(g, false);
  }
}

TEST(OccupiedRectanglesTest, BlocksBecomeOneRectangle) {
  OccupancyGrid g(20, 20, 0.1);
  EXPECT_TRUE(occupiedRectangles(g, true).empty());
  test::occupyCells(g, 2, 3, 15, 9);
  const auto rects = occupiedRectangles(g, true);
  ASSERT_EQ(rects.size(), 1u);
  EXPECT_EQ(rects[0].x0, 2);
  EXPECT_EQ(rects[0].y0, 3);
  EXPECT_EQ(rects[0].x1, 15);
  EXPECT_EQ(rects[0].y1, 9);
  OccupancyGrid full(7, 5, 0.1, 0, 0, CellState::Occupied);
  EXPECT_EQ(occupiedRectangles(full, true).size(), 1u);
}

}  // namespace
}  // namespace kinonav
