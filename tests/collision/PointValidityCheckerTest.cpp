#include "kinonav/collision/PointValidityChecker.h"
#include "SmallGrids.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <gtest/gtest.h>

#include <random>

namespace ob = ompl::base;

namespace kinonav {
namespace {

std::shared_ptr<const Costmap> blockCostmap() {
  OccupancyGrid g(100, 80, 0.05);  // 5 m x 4 m, a block in the middle
  test::occupyCells(g, 40, 30, 60, 50);
  RobotModel r;
  r.footprint_radius = 0.2;
  return std::make_shared<Costmap>(g, r, CostmapParams{});
}

ob::SpaceInformationPtr plane() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  space->setBounds(0.0, 4.0);  // x beyond 4 m is outside the bounds
  auto si = std::make_shared<ob::SpaceInformation>(space);
  return si;
}

TEST(PointValidityChecker, AgreesWithTheCostmapThresholdAndBounds) {
  const auto costmap = blockCostmap();
  const auto si = plane();
  for (const std::uint8_t threshold : {std::uint8_t{253}, std::uint8_t{254}, std::uint8_t{100}}) {
    PointValidityChecker checker(si, costmap, threshold);
    std::mt19937 rng(threshold);
    std::uniform_real_distribution<double> ux(-0.5, 5.5), uy(-0.5, 4.5);
    ob::ScopedState<> s(si);
    for (int k = 0; k < 5000; ++k) {
      s[0] = ux(rng);
      s[1] = uy(rng);
      const bool inBounds = s[0] >= 0.0 && s[0] <= 4.0 && s[1] >= 0.0 && s[1] <= 4.0;
      const bool expected = inBounds && costmap->cost(s[0], s[1]) < threshold;
      ASSERT_EQ(checker.isValid(s.get()), expected) << s[0] << ", " << s[1];
      double d = -1.0;
      ASSERT_EQ(checker.isValid(s.get(), d), expected);
      ASSERT_DOUBLE_EQ(d, costmap->distance(s[0], s[1]));
    }
  }
}

TEST(PointValidityChecker, RejectsWrongSpacesAndArguments) {
  const auto costmap = blockCostmap();
  EXPECT_THROW(PointValidityChecker(plane(), nullptr), std::invalid_argument);
  EXPECT_THROW(PointValidityChecker(plane(), costmap, 0), std::invalid_argument);
  auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
  EXPECT_THROW(PointValidityChecker(se2, costmap), std::invalid_argument);
  auto r3 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
  EXPECT_THROW(PointValidityChecker(r3, costmap), std::invalid_argument);
}

}  // namespace
}  // namespace kinonav
