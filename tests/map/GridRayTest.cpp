// GridRay against brute force: the cells a ray enters, in order, with the ray parameter at which
// it enters each, checked by evaluating the ray just before and after every crossing and by
// sampling the ray densely.

#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/GridRay.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

using namespace kinonav;

namespace {
std::pair<int, int> cellOf(const GridGeometry& g, const Eigen::Vector2d& p) {
  return {static_cast<int>(std::floor(g.gridX(p.x()))), static_cast<int>(std::floor(g.gridY(p.y())))};
}
}  // namespace

TEST(GridRay, EntersEachCellWhereTheRayCrossesItsBoundary) {
  const GridGeometry g{40, 30, 0.1, -1.0, 0.5};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-0.9, 2.9), uy(0.6, 3.4), angle(-M_PI, M_PI);
  const double length = 2.0;
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d origin(ux(rng), uy(rng));
    const double a = angle(rng);
    const Eigen::Vector2d dir(std::cos(a), std::sin(a));
    GridRay ray(g, origin, dir);
    std::vector<std::pair<int, int>> cells{{ray.cx(), ray.cy()}};
    EXPECT_EQ(cells.front(), cellOf(g, origin)) << trial;
    double previous = 0.0;
    while (ray.nextBoundary() < length) {
      const double t = ray.step();
      EXPECT_TRUE(std::isfinite(t)) << trial;
      EXPECT_GE(t, previous) << trial;
      previous = t;
      const std::pair<int, int> cell{ray.cx(), ray.cy()};
      // A 4-neighbour of the previous cell, the one the ray is in just past t (and was not in before).
      EXPECT_EQ(std::abs(cell.first - cells.back().first) + std::abs(cell.second - cells.back().second), 1) << trial;
      EXPECT_EQ(cellOf(g, origin + (t + 1e-9) * dir), cell) << trial << " t " << t;
      EXPECT_NE(cellOf(g, origin + (t - 1e-9) * dir), cell) << trial << " t " << t;
      cells.push_back(cell);
    }
    // Sampling every 0.1 mm visits the same cells in the same order (save cells the ray only grazes).
    std::vector<std::pair<int, int>> sampled{cellOf(g, origin)};
    for (int k = 1; k <= 20000; ++k) {
      const auto c = cellOf(g, origin + (length * k / 20000) * dir);
      if (c != sampled.back()) sampled.push_back(c);
    }
    if (sampled.size() == cells.size()) EXPECT_EQ(sampled, cells) << trial;
    else EXPECT_LE(sampled.size(), cells.size()) << trial;  // sampling may skip a corner-grazing cell
  }
}

TEST(GridRay, AxisAlignedRaysAndTheZeroDirection) {
  const GridGeometry g{10, 10, 0.5, 0.0, 0.0};
  GridRay east(g, {0.2, 0.2}, {1.0, 0.0});
  EXPECT_DOUBLE_EQ(east.step(), 0.3);
  EXPECT_EQ(east.cx(), 1);
  EXPECT_EQ(east.cy(), 0);
  EXPECT_DOUBLE_EQ(east.step(), 0.8);
  EXPECT_EQ(east.cx(), 2);
  GridRay south(g, {0.2, 1.2}, {0.0, -1.0});
  EXPECT_DOUBLE_EQ(south.step(), 0.2);
  EXPECT_EQ(south.cx(), 0);
  EXPECT_EQ(south.cy(), 1);
  GridRay still(g, {1.2, 1.2}, Eigen::Vector2d::Zero());
  EXPECT_EQ(still.cx(), 2);
  EXPECT_EQ(still.cy(), 2);
  EXPECT_TRUE(std::isinf(still.nextBoundary()));
}
