// The sampled soft cost (eq. 17-18) converges to the integral computed independently with a much
// finer midpoint rule, and the uniform and timed forms agree on uniform samples.

#include "kinonav/planning/SoftCostIntegral.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace kinonav {
namespace {

Costmap pillarMap() {
  OccupancyGrid g(100, 100, 0.05);
  test::occupyCells(g, 45, 45, 55, 55);
  RobotModel robot;
  robot.footprint_radius = 0.2;
  CostmapParams params;
  params.inflation_radius = 1.5;
  return Costmap(g, robot, params);
}

TEST(SoftCostIntegral, SampleCountFollowsEquation17) {
  const Costmap map = pillarMap();
  EXPECT_EQ(softCostSampleCount(map, 0.0, 1.0), 2);              // at least both ends
  EXPECT_EQ(softCostSampleCount(map, 1.0, 0.5), 11);             // 0.5 m / 0.05 m + 1
  EXPECT_EQ(softCostSampleCount(map, 1.0, 0.51), 12);            // rounded up
}

TEST(SoftCostIntegral, ConvergesToTheIntegralAlongRandomLines) {
  const Costmap map = pillarMap();
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> U(0.5, 4.5);
  for (int trial = 0; trial < 50; ++trial) {
    const double x0 = U(rng), y0 = U(rng), x1 = U(rng), y1 = U(rng);
    const double T = 2.0, speed = std::hypot(x1 - x0, y1 - y0) / T;
    const auto at = [&](int i, int count, double& px, double& py, double& v) {
      const double s = static_cast<double>(i) / (count - 1);
      px = x0 + s * (x1 - x0);
      py = y0 + s * (y1 - y0);
      v = speed;
    };
    double reference = 0.0;
    const int fine = 20000;
    for (int i = 0; i < fine; ++i) {
      const double s = (i + 0.5) / fine;
      reference += map.softCost(x0 + s * (x1 - x0), y0 + s * (y1 - y0)) * speed * T / fine;
    }
    const int count = 400;
    const double sum = softCostSampleSum(map, count, [&](int i, double& px, double& py, double& v) {
      at(i, count, px, py, v);
    });
    const double integral = sum * T / (count - 1);
    EXPECT_NEAR(integral, reference, 2e-3 * (1.0 + reference)) << "trial " << trial;
    const double timed = softCostTrapezoid(map, count, [&](int i, double& t, double& px, double& py, double& v) {
      t = T * i / (count - 1);
      at(i, count, px, py, v);
    });
    EXPECT_NEAR(timed, integral, 1e-12 * (1.0 + integral));
  }
}

TEST(SoftCostIntegral, EndsWeighHalf) {
  const Costmap map = pillarMap();
  // Two samples at the same point: the trapezoid of a constant rate r over one interval is r.
  const double r = map.softCost(2.0, 1.9) * 0.5;
  ASSERT_GT(r, 0.0);
  const double sum = softCostSampleSum(map, 2, [](int, double& px, double& py, double& v) {
    px = 2.0, py = 1.9, v = 0.5;
  });
  EXPECT_DOUBLE_EQ(sum, r);
  EXPECT_EQ(softCostTrapezoid(map, 1, [](int, double& t, double& px, double& py, double& v) {
              t = 0, px = 2.0, py = 1.9, v = 0.5;
            }),
            0.0);
}

}  // namespace
}  // namespace kinonav
