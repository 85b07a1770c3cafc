#include "kinonav/trajectory/HeadingMetrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace kinonav {
namespace {

/// Walks at 0.5 m/s along the heading yaw(t), wz = yaw'(t), sampled every dt.
template <class Yaw, class Rate>
Trajectory walk(double T, double dt, Yaw yaw, Rate rate) {
  Trajectory tr;
  double x = 0.0, y = 0.0;
  for (int k = 0; k * dt <= T + 1e-12; ++k) {
    const double t = k * dt;
    TrajectorySample s;
    s.t = t, s.x = x, s.y = y, s.yaw = yaw(t), s.wz = rate(t);
    tr.append(s);
    x += 0.5 * dt * std::cos(s.yaw);
    y += 0.5 * dt * std::sin(s.yaw);
  }
  return tr;
}

TEST(HeadingMetrics, ConstantArcTravelsItsTurnWithoutReversals) {
  // 0.3 rad/s for 20 s: 6 rad travelled (more than a full turn), net 6 - 2 pi, 10 m walked.
  const Trajectory tr = walk(20.0, 0.01, [](double t) { return 0.3 * t; }, [](double) { return 0.3; });
  const HeadingMetrics m = measureHeading(tr);
  EXPECT_NEAR(m.turn_travelled, 6.0, 1e-9);
  EXPECT_NEAR(m.net_turn, 2.0 * M_PI - 6.0, 1e-9);
  EXPECT_NEAR(m.length, 10.0, 1e-6);
  EXPECT_EQ(m.yaw_rate_reversals, 0u);
  EXPECT_NEAR(m.turnPerMetre(), 0.6, 1e-6);
}

TEST(HeadingMetrics, SnakingCountsEveryReversalAndItsTurn) {
  // yaw = A sin(w t) over 5 periods: 10 reversals of the rate (one per half period, the first
  // sample's sign included), 4 A travelled per period.
  const double A = 0.4, w = 2.0 * M_PI / 4.0, T = 20.0;
  const Trajectory tr = walk(T, 0.005, [&](double t) { return A * std::sin(w * t); },
                             [&](double t) { return A * w * std::cos(w * t); });
  const HeadingMetrics m = measureHeading(tr);
  EXPECT_EQ(m.yaw_rate_reversals, 10u);
  EXPECT_NEAR(m.turn_travelled, 5 * 4 * A, 1e-6);
  EXPECT_NEAR(m.net_turn, 0.0, 1e-9);
  EXPECT_NEAR(m.reversalsPerMetre(), 10.0 / m.length, 1e-12);
}

TEST(HeadingMetrics, RatesInsideTheDeadBandDoNotCount) {
  // A rate that dithers within +-0.04 rad/s around one turn of 0.2 rad/s: one sign only.
  const Trajectory tr = walk(10.0, 0.01, [](double t) { return 0.02 * std::sin(3 * t) + (t > 5 ? 0.2 * (t - 5) : 0.0); },
                             [](double t) { return 0.04 * std::cos(3 * t) + (t > 5 ? 0.2 : 0.0); });
  EXPECT_EQ(measureHeading(tr, 0.05).yaw_rate_reversals, 0u);
  EXPECT_GT(measureHeading(tr, 0.0).yaw_rate_reversals, 3u);
  EXPECT_THROW(measureHeading(tr, -1.0), std::invalid_argument);
  EXPECT_EQ(measureHeading(Trajectory{}).yaw_rate_reversals, 0u);
}

}  // namespace
}  // namespace kinonav
