// The closed-loop tests' physical bound rests on tests/support/ShortestRoute.h: its route against
// the exact shortest route of a disc around a square.

#include "ShortestRoute.h"
#include "SmallGrids.h"
#include "BoxRobot.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace kinonav;

TEST(ShortestRoute, AroundASquareItIsTheTangentArcRouteOfTheInflatedSquare) {
  // A 2 m square [4, 6]^2 between (2, 5) and (8, 5); the robot centre keeps more than the inscribed
  // radius r = 0.2 m from it. The shortest route: tangent from the start to the disc of radius r at
  // the corner (4, 6), an arc, the top edge y = 6 + r, and the mirror image.
  OccupancyGrid grid = test::freeGrid(10.0, 10.0);
  test::occupyRect(grid, 4.0, 4.0, 6.0, 6.0);
  const Costmap costmap(grid, test::boxRobot());
  const double r = 0.2, d = std::hypot(2.0, 1.0);
  const double tangent = std::sqrt(d * d - r * r);
  const double arc = r * (std::atan2(1.0, 2.0) + std::asin(r / d));
  const double exact = 2.0 * (tangent + arc) + 2.0;

  const auto route = test::shortestRoute(costmap, costs::kInscribed, 2.0, 5.0, 8.0, 5.0);
  ASSERT_FALSE(route.empty());
  // Cell centres 0.05 m apart decide what is usable: within a cell of the exact length.
  EXPECT_NEAR(test::routeLength(route), exact, 0.05);
  for (const auto& p : route) EXPECT_LT(costmap.cost(p.x, p.y), costs::kInscribed) << p.x << ", " << p.y;
}

TEST(ShortestRoute, DisconnectedEndsHaveNoRoute) {
  OccupancyGrid grid = test::freeGrid(6.0, 6.0);
  test::occupyRect(grid, 2.9, 0.0, 3.1, 6.0);
  const Costmap costmap(grid, test::boxRobot());
  EXPECT_TRUE(test::shortestRoute(costmap, costs::kInscribed, 1.0, 3.0, 5.0, 3.0).empty());
}
