// GridGeometryLimits: the checks every loader and OccupancyGrid apply, at and beyond each bound.

#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/OccupancyGrid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>

using namespace kinonav;
using L = GridGeometryLimits;

TEST(GridGeometry, AcceptsTheBoundsThemselves) {
  EXPECT_FALSE(checkResolution(L::kMinResolution));
  EXPECT_FALSE(checkResolution(L::kMaxResolution));
  EXPECT_FALSE(checkOrigin(-L::kMaxAbsOrigin, L::kMaxAbsOrigin));
  EXPECT_FALSE(checkGridGeometry(1000, 1000, L::kMaxResolution, 0.0, 0.0));  // 1e5 m exactly
  EXPECT_FALSE(checkGridGeometry(2000, 9, 0.05, -1.5, 2.0));
}

TEST(GridGeometry, RefusesResolutionOutsideTheRange) {
  const double inf = std::numeric_limits<double>::infinity();
  for (const double r : {0.0, -0.05, 1e-9, 0.999e-3, 100.001, 5.1e307, inf, -inf, std::nan("")}) {
    const auto p = checkResolution(r);
    ASSERT_TRUE(p) << r;
    EXPECT_EQ(p->field, "resolution");
    EXPECT_NE(p->message.find("[0.001, 100]"), std::string::npos) << p->message;
  }
}

TEST(GridGeometry, RefusesOriginBeyondTheLimit) {
  for (const double o : {1e300, -1.000001e6, std::numeric_limits<double>::infinity(), std::nan("")}) {
    EXPECT_TRUE(checkOrigin(o, 0.0)) << o;
    EXPECT_TRUE(checkOrigin(0.0, o)) << o;
  }
}

TEST(GridGeometry, RefusesAnExtentBeyondTheLimit) {
  const auto p = checkGridGeometry(1001, 1, L::kMaxResolution, 0.0, 0.0);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->field, "width");
  EXPECT_NE(p->message.find("1001 cells at 100 m/cell is 100100 m"), std::string::npos) << p->message;
  const auto q = checkGridGeometry(1, 2'000'001, 0.05, 0.0, 0.0);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->field, "height");
  EXPECT_TRUE(checkGridGeometry(0, 4, 0.05, 0.0, 0.0));
  EXPECT_TRUE(checkGridGeometry(4, -1, 0.05, 0.0, 0.0));
}

// Safe by construction: no grid outside the limits exists, however it is made.
TEST(GridGeometry, OccupancyGridRefusesToBeBuiltOutsideTheLimits) {
  EXPECT_THROW(OccupancyGrid(12, 9, 5.1e307), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(12, 9, 1e-9), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(12, 9, 0.05, 1e300, 0.0), std::invalid_argument);
  EXPECT_THROW(OccupancyGrid(2001, 9, 100.0), std::invalid_argument);
  const OccupancyGrid ok(12, 9, 0.05, -1.5, 2.0);
  EXPECT_TRUE(std::isfinite(ok.widthMeters()));
}

TEST(GridGeometry, CellCoordinatesIndexAndInsideAgreeWithTheGrid) {
  const OccupancyGrid grid(12, 9, 0.25, -1.5, 2.0);
  const GridGeometry& g = grid.geometry();
  EXPECT_EQ(g.width, 12);
  EXPECT_EQ(g.height, 9);
  EXPECT_DOUBLE_EQ(g.gridX(-1.5), 0.0);
  EXPECT_DOUBLE_EQ(g.gridY(2.0 + 0.25 * 3.5), 3.5);
  EXPECT_EQ(g.index(3, 2), 2u * 12u + 3u);
  for (int cy = -1; cy <= 9; ++cy)
    for (int cx = -1; cx <= 12; ++cx) {
      EXPECT_EQ(g.inside(cx, cy), cx >= 0 && cy >= 0 && cx < 12 && cy < 9);
      if (!g.inside(cx, cy)) continue;
      const Eigen::Vector2d centre = grid.cellCenter(cx, cy);
      EXPECT_EQ(static_cast<int>(std::floor(g.gridX(centre.x()))), cx);
      EXPECT_EQ(static_cast<int>(std::floor(g.gridY(centre.y()))), cy);
    }
}
