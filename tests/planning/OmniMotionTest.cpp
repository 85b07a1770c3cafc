// The omni model's primitive against independent numerics: fine RK4 integration of the body-frame
// dynamics, finite differences of the world velocity, and dense sampling of the limits.

#include "kinonav/planning/OmniMotion.h"

#include "kinonav/common/Angles.h"

#include "JueyingMiniLimits.h"
#include "OmniShotTestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace kinonav {
namespace {

/// RK4 on z = (x, y, yaw, vbx, vby, wz): x' = R(yaw) v_b, yaw' = wz, v_b' = u, wz' = alpha.
void rk4(const double* x0, const double* u, double t, int steps, double* out) {
  double vbx = 0.0, vby = 0.0;
  OmniMotion::bodyVelocity(x0, vbx, vby);
  double z[6] = {x0[0], x0[1], x0[2], vbx, vby, x0[5]};
  const double h = t / steps;
  for (int k = 0; k < steps; ++k) test::rk4BodyStep(z, u, h);
  out[0] = z[0];
  out[1] = z[1];
  out[2] = z[2];
  out[3] = std::cos(z[2]) * z[3] - std::sin(z[2]) * z[4];
  out[4] = std::sin(z[2]) * z[3] + std::cos(z[2]) * z[4];
  out[5] = z[5];
}

struct Case {
  double x[6];
  double u[3];
  double t;
};

Case randomCase(std::mt19937& rng) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Case c;
  const double yaw = M_PI * U(rng);
  const double vbx = 0.4 + 0.4 * U(rng), vby = 0.2 * U(rng);
  c.x[0] = 5.0 * U(rng);
  c.x[1] = 5.0 * U(rng);
  c.x[2] = yaw;
  c.x[3] = std::cos(yaw) * vbx - std::sin(yaw) * vby;
  c.x[4] = std::sin(yaw) * vbx + std::cos(yaw) * vby;
  c.x[5] = 0.7 * U(rng);
  c.u[0] = U(rng);
  c.u[1] = 0.17 * U(rng);
  c.u[2] = 0.52 * U(rng);
  c.t = 0.05 + 0.95 * (0.5 + 0.5 * U(rng));
  return c;
}

TEST(OmniMotion, TheTurnSeriesOfATinyTurnRoundsToOneAndTheTurnItself) {
  // integrate() returns (cos, sin) = (1, d) for turns below 2^-27 rad without evaluating its
  // Taylor series: the series as OmniMotion.cpp evaluates it gives exactly that there (and no
  // longer at 2^-26, where the shortcut would change the result).
  const auto series = [](double d, double& c, double& s) {
    const double d2 = d * d;
    c = 1.0 + d2 * (-1.0 / 2 + d2 * (1.0 / 24 + d2 * (-1.0 / 720 + d2 * (1.0 / 40320 + d2 * (-1.0 / 3628800 +
        d2 * (1.0 / 479001600 + d2 * (-1.0 / 87178291200.0)))))));
    s = d * (1.0 + d2 * (-1.0 / 6 + d2 * (1.0 / 120 + d2 * (-1.0 / 5040 + d2 * (1.0 / 362880 + d2 * (-1.0 / 39916800 +
        d2 * (1.0 / 6227020800.0)))))));
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> U(-1.0, 1.0), E(-80.0, 0.0);
  for (int k = 0; k < 200000; ++k) {
    const double d = std::copysign(std::ldexp(1.0, -27) * std::exp2(E(rng) / 10.0) * std::fabs(U(rng)), U(rng));
    double c = 0.0, s = 0.0;
    series(d, c, s);
    ASSERT_EQ(c, 1.0) << d;
    ASSERT_EQ(s, d) << d;
  }
  double c = 0.0, s = 0.0;
  series(std::ldexp(1.0, -26), c, s);
  EXPECT_NE(c, 1.0);
}

TEST(OmniMotion, IntegrationMatchesFineRungeKutta) {
  std::mt19937 rng(11);
  for (int k = 0; k < 500; ++k) {
    const Case c = randomCase(rng);
    double a[6], b[6];
    OmniMotion::integrate(c.x, c.u, c.t, a);
    rk4(c.x, c.u, c.t, 2000, b);
    EXPECT_NEAR(a[0], b[0], 1e-5);
    EXPECT_NEAR(a[1], b[1], 1e-5);
    EXPECT_NEAR(angleDifference(a[2], b[2]), 0.0, 1e-9);
    for (int i = 3; i < 6; ++i) EXPECT_NEAR(a[i], b[i], 1e-9);
    EXPECT_GT(a[2], -M_PI - 1e-12);
    EXPECT_LE(a[2], M_PI + 1e-12);
  }
}

TEST(OmniMotion, BodyAccelerationIsTheControlAndWorldAccelerationMatchesFiniteDifferences) {
  std::mt19937 rng(12);
  for (int k = 0; k < 300; ++k) {
    const Case c = randomCase(rng);
    const double s = 0.3 * c.t, h = 1e-5;
    double p[6], q[6], mid[6];
    OmniMotion::integrate(c.x, c.u, s - h, p);
    OmniMotion::integrate(c.x, c.u, s + h, q);
    OmniMotion::integrate(c.x, c.u, s, mid);
    double ax = 0.0, ay = 0.0;
    OmniMotion::worldAcceleration(mid, c.u, ax, ay);
    EXPECT_NEAR(ax, (q[3] - p[3]) / (2 * h), 1e-5);
    EXPECT_NEAR(ay, (q[4] - p[4]) / (2 * h), 1e-5);
    double bpx = 0, bpy = 0, bqx = 0, bqy = 0;
    OmniMotion::bodyVelocity(p, bpx, bpy);
    OmniMotion::bodyVelocity(q, bqx, bqy);
    EXPECT_NEAR((bqx - bpx) / (2 * h), c.u[0], 1e-5);  // d/dt v_b = u
    EXPECT_NEAR((bqy - bpy) / (2 * h), c.u[1], 1e-5);
  }
}

TEST(OmniMotion, EffortIsTheIntegralOfWorldAccelerationSquaredPlusYawAcceleration) {
  std::mt19937 rng(13);
  for (int k = 0; k < 300; ++k) {
    const Case c = randomCase(rng);
    const int N = 4000;
    double sum = 0.0;
    for (int i = 0; i < N; ++i) {  // midpoint rule
      double y[6];
      OmniMotion::integrate(c.x, c.u, (i + 0.5) * c.t / N, y);
      double ax = 0, ay = 0;
      OmniMotion::worldAcceleration(y, c.u, ax, ay);
      sum += (ax * ax + ay * ay + c.u[2] * c.u[2]) * c.t / N;
    }
    EXPECT_NEAR(OmniMotion::effort(c.x, c.u, c.t), sum, 1e-6 * (1.0 + sum));
  }
}

TEST(OmniMotion, VelocityCheckAtTheEndsIsExactForTheWholeMotion) {
  const OmniMotion motion(test::jueyingMiniLimits());
  const OmniLimits& l = motion.limits();
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int allowed = 0, refused = 0;
  for (int k = 0; k < 3000; ++k) {
    // A start within the limits.
    const double yaw = M_PI * U(rng);
    const double vbx = 0.425 * (U(rng) + 1.0) - 0.1, vby = 0.2 * U(rng);
    if (std::hypot(vbx, vby) > l.max_vel_trans) continue;
    const double x[6] = {0, 0, yaw, std::cos(yaw) * vbx - std::sin(yaw) * vby, std::sin(yaw) * vbx + std::cos(yaw) * vby,
                         0.7 * U(rng)};
    const double u[3] = {U(rng), 0.17 * U(rng), 0.52 * U(rng)};
    const double t = 0.5;
    double end[6];
    OmniMotion::integrate(x, u, t, end);
    bool denseOk = true;
    for (int i = 1; i <= 200; ++i) {
      double y[6];
      OmniMotion::integrate(x, u, t * i / 200, y);
      double bx = 0, by = 0;
      OmniMotion::bodyVelocity(y, bx, by);
      denseOk = denseOk && bx <= l.max_vel_x + 1e-9 && -bx <= l.max_vel_x_backwards + 1e-9 &&
                std::fabs(by) <= l.max_vel_y + 1e-9 && std::fabs(y[5]) <= l.max_vel_theta + 1e-9 &&
                std::hypot(bx, by) <= l.max_vel_trans + 1e-9;
    }
    const bool ok = motion.velocityAllowed(x, end);
    EXPECT_EQ(ok, denseOk) << k;
    EXPECT_EQ(motion.velocityAllowed(x, u, t), ok) << k;
    (ok ? allowed : refused)++;
  }
  EXPECT_GT(allowed, 300);
  EXPECT_GT(refused, 300);
}

TEST(OmniMotion, SamplesBetweenTheEndsAreWithinHalfAMillimetreOfTheIntegration) {
  std::mt19937 rng(15);
  for (int k = 0; k < 300; ++k) {
    Case c = randomCase(rng);
    c.t = std::min(c.t, 0.5);  // the planner's primitives (tau) and shot pieces are at most this long
    double end[6];
    OmniMotion::integrate(c.x, c.u, c.t, end);
    for (double f : {0.1, 0.37, 0.5, 0.81}) {
      double a[6], b[6];
      OmniMotion::integrate(c.x, c.u, f * c.t, a);
      OmniMotion::sampleBetween(c.x, end, c.t, f * c.t, b);
      EXPECT_NEAR(a[0], b[0], 5e-4);
      EXPECT_NEAR(a[1], b[1], 5e-4);
      EXPECT_NEAR(angleDifference(a[2], b[2]), 0.0, 1e-9);
      EXPECT_NEAR(a[5], b[5], 1e-9);
      EXPECT_NEAR(std::hypot(a[3], a[4]), std::hypot(b[3], b[4]), 5e-3);
    }
  }
}

TEST(OmniMotion, ChordBoundsHoldAlongThePrimitive) {
  // Dense samples of random primitives (up to 1 s): the world acceleration (finite differences of
  // the integrated velocity) within maxWorldAcceleration, and sampleBetween within
  // sampleBetweenError of the integration (+ its 1e-5 m quadrature error) on each axis.
  std::mt19937 rng(17);
  double worst = 0.0;
  for (int k = 0; k < 300; ++k) {
    const Case c = randomCase(rng);
    double end[6];
    OmniMotion::integrate(c.x, c.u, c.t, end);
    const double accel = OmniMotion::maxWorldAcceleration(c.x, end, c.u);
    const double error = OmniMotion::sampleBetweenError(c.x, end, c.u, c.t);
    for (int i = 1; i < 100; ++i) {
      const double s = c.t * i / 100.0, h = 1e-5;
      double p[6], q[6], a[6], b[6];
      OmniMotion::integrate(c.x, c.u, s - h, p);
      OmniMotion::integrate(c.x, c.u, s + h, q);
      ASSERT_LE(std::hypot(q[3] - p[3], q[4] - p[4]) / (2 * h), accel + 1e-4) << k << " at " << s;
      OmniMotion::integrate(c.x, c.u, s, a);
      OmniMotion::sampleBetween(c.x, end, c.t, s, b);
      ASSERT_LE(std::fabs(a[0] - b[0]), error + 1e-5) << k << " at " << s;
      ASSERT_LE(std::fabs(a[1] - b[1]), error + 1e-5) << k << " at " << s;
      worst = std::max({worst, std::fabs(a[0] - b[0]), std::fabs(a[1] - b[1])});
    }
  }
  EXPECT_GT(worst, 1e-4);  // the interpolation's error is real, not below the tolerance
}

// The search builds one OmniTurn per start and yaw acceleration and integrates the primitives of
// that alpha with it: their ends must be those of integrating each primitive on its own, bit for
// bit (the search's results are compared exactly across builds). Long turns (more sub-intervals
// than OmniTurn tables) included, and against RK4 there.
TEST(OmniMotion, PrimitivesSharingOneTurnEndWhereEachIntegratedAloneEnds) {
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  int untabled = 0;
  for (int k = 0; k < 300; ++k) {
    Case c = randomCase(rng);
    if (k % 3 == 0) c.t *= 8.0;  // up to 8 s: more than OmniTurn::kMaxTabled sub-intervals
    if (k % 7 == 0) c.x[5] = 0.0, c.u[2] = 0.0;  // the straight case
    const OmniFrame f = OmniFrame::of(c.x);
    const OmniTurn turn = OmniTurn::of(c.x, f, c.u[2], c.t);
    untabled += turn.steps > OmniTurn::kMaxTabled;
    for (int m = 0; m < 15; ++m) {
      const double u[3] = {U(rng), 0.17 * U(rng), c.u[2]};
      double shared[6], alone[6];
      OmniMotion::integrate(c.x, f, turn, u, c.t, shared);
      OmniMotion::integrate(c.x, u, c.t, alone);
      for (int i = 0; i < 6; ++i) EXPECT_EQ(shared[i], alone[i]) << k << " " << m << " " << i;
      if (turn.steps > OmniTurn::kMaxTabled && m == 0) {
        double b[6];
        rk4(c.x, u, c.t, 8000, b);
        EXPECT_NEAR(shared[0], b[0], 1e-4) << k;
        EXPECT_NEAR(shared[1], b[1], 1e-4) << k;
      }
    }
  }
  EXPECT_GT(untabled, 10);
}

TEST(OmniMotion, ControlBoxIsTheAccelerationLimits) {
  const OmniMotion motion(test::jueyingMiniLimits());
  const double inside[3] = {1.0, -0.17, 0.52}, outside[3] = {0.0, 0.18, 0.0};
  EXPECT_TRUE(motion.controlAllowed(inside));
  EXPECT_FALSE(motion.controlAllowed(outside));
  double u[3] = {2.0, -1.0, 0.1};
  motion.clampControl(u);
  EXPECT_EQ(u[0], 1.0);
  EXPECT_EQ(u[1], -0.17);
  EXPECT_EQ(u[2], 0.1);
  EXPECT_NEAR(test::jueyingMiniLimits().maxPlanarSpeed(), 0.75, 1e-12);
}

}  // namespace
}  // namespace kinonav
