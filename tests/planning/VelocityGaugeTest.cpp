// The velocity gauge is the least time of any motion with velocities in the set (brute force over
// random piecewise-constant velocity sequences, and reached along the hull's vertices), and the
// grid's rates divided by the grid ratio stay below it in every direction.

#include "kinonav/planning/VelocityGauge.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace kinonav {
namespace {

double gridTime(const GridGauge& g, double dx, double dy) {
  const double a = std::fabs(dx), b = std::fabs(dy);
  return g.axisTime * (std::max(a, b) - std::min(a, b)) + g.diagonalTime * std::sqrt(2.0) * std::min(a, b);
}

TEST(VelocityGauge, TheDefaultLatticeIsAnOctagonThatTheGridMeasuresExactly) {
  // Acceleration steps of 0.5 m/s^2 held 0.5 s, |v_i| <= 0.75 and |v| <= 0.75 (jueying_mini, isotropic).
  const auto v = latticeVelocities({0, 0}, {0.25, 0.25}, {-0.75, -0.75}, {0.75, 0.75}, 0.75, 1000);
  ASSERT_EQ(v.size(), 29u);  // i^2 + j^2 <= 9 for v = 0.25 (i, j)
  const VelocityGauge gauge(v);
  EXPECT_EQ(gauge.hull().size(), 8u);
  const GridGauge g = gauge.gridGauge();
  EXPECT_NEAR(g.axisTime, 1.0 / 0.75, 1e-12);
  EXPECT_NEAR(g.diagonalTime, 1.0 / std::sqrt(0.5), 1e-12);  // (0.5, 0.5) m/s along the diagonal
  EXPECT_NEAR(g.gridRatio, 1.0, 1e-12);
  // Slowest between the vertices (0.75, 0) and (0.5, 0.5): 0.671 m/s on average.
  EXPECT_NEAR(g.maxTime, 1.0 / (0.75 * 0.5 / std::hypot(0.5, 0.25)), 1e-12);
  // Straight-line speed bound 1 / 0.75 s/m: the gauge is up to 12 % above it, never below.
  for (int k = 0; k < 360; ++k) {
    const double a = k * M_PI / 180;
    EXPECT_GE(gauge.time(std::cos(a), std::sin(a)), 1.0 / 0.75 - 1e-12);
    EXPECT_NEAR(gridTime(g, std::cos(a), std::sin(a)), gauge.time(std::cos(a), std::sin(a)), 1e-12) << k << " deg";
  }
}

TEST(VelocityGauge, IsTheLeastTimeOfRandomVelocitySequences) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  int checked = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::array<double, 2> step{0.05 + 0.3 * U(rng), 0.05 + 0.3 * U(rng)};
    const double cap = 0.4 + U(rng), speed = trial % 3 == 0 ? 0.0 : 0.4 + U(rng);
    const auto v = latticeVelocities({0, 0}, step, {-cap, -0.8 * cap}, {0.9 * cap, cap}, speed, 100000);
    std::unique_ptr<VelocityGauge> gauge;
    try {
      gauge = std::make_unique<VelocityGauge>(v);
    } catch (const std::invalid_argument&) {
      continue;  // too coarse to move in every direction
    }
    std::uniform_int_distribution<std::size_t> pick(0, v.size() - 1);
    for (int walk = 0; walk < 50; ++walk) {
      double dx = 0.0, dy = 0.0, T = 0.0;
      const int pieces = 1 + walk % 12;
      for (int k = 0; k < pieces; ++k) {
        const auto& w = v[pick(rng)];
        const double t = 0.1 + 2.0 * U(rng);
        dx += w[0] * t, dy += w[1] * t, T += t;
      }
      EXPECT_LE(gauge->time(dx, dy), T * (1 + 1e-12)) << "trial " << trial;
    }
    // Tight: a hull vertex held for 1 s covers its own velocity in 1 s.
    for (const auto& w : gauge->hull()) EXPECT_NEAR(gauge->time(w[0], w[1]), 1.0, 1e-9);
    // The grid's rates over the grid ratio are below the gauge in every direction.
    const GridGauge g = gauge->gridGauge();
    EXPECT_GE(g.gridRatio, 1.0);
    for (int k = 0; k < 720; ++k) {
      const double a = k * M_PI / 360, ux = std::cos(a), uy = std::sin(a);
      EXPECT_LE(gridTime(g, ux, uy) / g.gridRatio, gauge->time(ux, uy) * (1 + 1e-9)) << "trial " << trial;
      EXPECT_LE(gauge->time(ux, uy), g.maxTime * (1 + 1e-9));
    }
    ++checked;
  }
  EXPECT_GT(checked, 200);
}

TEST(VelocityGauge, NeedsTheOriginInsideTheHull) {
  EXPECT_THROW(VelocityGauge({{0, 0}, {1, 0}, {0, 1}}), std::invalid_argument);  // origin on the boundary
  EXPECT_THROW(VelocityGauge({{-1, 0}, {1, 0}}), std::invalid_argument);        // no area
  EXPECT_NO_THROW(VelocityGauge({{-1, -1}, {1, -1}, {0, 1}}));
  // More lattice points than asked for: none.
  EXPECT_TRUE(latticeVelocities({0, 0}, {0.01, 0.01}, {-1, -1}, {1, 1}, 0.0, 1000).empty());
}

}  // namespace
}  // namespace kinonav
