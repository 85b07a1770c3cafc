#include "kinonav/robot/SimulatedQuadruped.h"
#include "kinonav/robot/VelocityLimits.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace kinonav;

namespace {

// Limits far above the commands so that only the lag acts.
RobotModel looseRobot() {
  RobotModel r;
  r.name = "loose";
  r.max_vel_x = r.max_vel_x_backwards = r.max_vel_y = 5.0;
  r.max_vel_theta = 5.0;
  r.acc_lim_x = r.acc_lim_y = r.acc_lim_theta = 100.0;
  r.validate();
  return r;
}

SimulatedQuadrupedParams lag(double T) {
  SimulatedQuadrupedParams p;
  p.time_constant = T;
  return p;
}

}  // namespace

TEST(SimulatedQuadruped, FirstOrderStepResponseMatchesAnalyticSolution) {
  const double T = 0.2, c = 0.6;
  SimulatedQuadruped sim(looseRobot(), lag(T));
  sim.setCommand(c, 0.0, 0.0);
  double t = 0.0;
  for (int k = 0; k < 40; ++k) {
    sim.step(0.025);
    t += 0.025;
    const double e = std::exp(-t / T);
    EXPECT_NEAR(sim.vx(), c * (1.0 - e), 1e-12) << "t=" << t;
    // x(t) = c (t - T (1 - e^{-t/T}))
    EXPECT_NEAR(sim.pose().x, c * (t - T * (1.0 - e)), 1e-12) << "t=" << t;
    EXPECT_NEAR(sim.odometry().ax, c / T * e, 1e-9) << "t=" << t;
    EXPECT_DOUBLE_EQ(sim.pose().y, 0.0);
    EXPECT_DOUBLE_EQ(sim.pose().yaw, 0.0);
  }
  EXPECT_NEAR(sim.time(), 1.0, 1e-12);
}

TEST(SimulatedQuadruped, YawAndLateralLagAreIndependentFirstOrderResponses) {
  const double T = 0.1;
  SimulatedQuadruped sim(looseRobot(), lag(T));
  sim.setCommand(0.0, -0.3, 0.0);
  sim.step(0.37);
  EXPECT_NEAR(sim.vy(), -0.3 * (1.0 - std::exp(-0.37 / T)), 1e-12);
  EXPECT_NEAR(sim.pose().y, -0.3 * (0.37 - T * (1.0 - std::exp(-0.37 / T))), 1e-12);
  SimulatedQuadruped rot(looseRobot(), lag(T));
  rot.setCommand(0.0, 0.0, 1.2);
  rot.step(0.5);
  EXPECT_NEAR(rot.wz(), 1.2 * (1.0 - std::exp(-0.5 / T)), 1e-12);
  EXPECT_NEAR(rot.pose().yaw, 1.2 * (0.5 - T * (1.0 - std::exp(-0.5 / T))), 1e-12);
  EXPECT_NEAR(rot.pose().x, 0.0, 1e-15);
}

TEST(SimulatedQuadruped, AccelerationLimitGivesRampThenExponential) {
  // c / T = 5 m/s^2 > a = 1 m/s^2: constant acceleration a until (c - v) / T = a, i.e. until
  // v1 = c - a T at t1 = v1 / a, then the exponential v = c - a T e^{-(t - t1)/T}.
  RobotModel r = looseRobot();
  r.acc_lim_x = 1.0;
  const double T = 0.1, c = 0.5, a = 1.0;
  const double v1 = c - a * T, t1 = v1 / a;
  SimulatedQuadruped sim(r, lag(T));
  sim.setCommand(c, 0.0, 0.0);
  double t = 0.0;
  for (int k = 0; k < 100; ++k) {
    sim.step(0.01);
    t += 0.01;
    double v, x;
    if (t <= t1) {
      v = a * t;
      x = 0.5 * a * t * t;
    } else {
      const double e = std::exp(-(t - t1) / T);
      v = c - a * T * e;
      x = 0.5 * a * t1 * t1 + c * (t - t1) - a * T * T * (1.0 - e);
    }
    // One sub-step (1 ms) straddles the switch: error O(a h).
    EXPECT_NEAR(sim.vx(), v, 2e-4) << "t=" << t;
    EXPECT_NEAR(sim.pose().x, x, 2e-5) << "t=" << t;
    EXPECT_LE(std::fabs(sim.odometry().ax), a + 1e-12);
  }
}

TEST(SimulatedQuadruped, ZeroTimeConstantTracksAtTheAccelerationLimit) {
  RobotModel r = looseRobot();
  r.acc_lim_theta = 2.0;
  SimulatedQuadruped sim(r, lag(0.0));
  sim.setCommand(0.0, 0.0, 1.0);
  sim.step(0.25);
  EXPECT_NEAR(sim.wz(), 0.5, 1e-12);
  EXPECT_NEAR(sim.pose().yaw, 0.5 * 2.0 * 0.25 * 0.25, 1e-9);
  sim.step(0.5);
  EXPECT_NEAR(sim.wz(), 1.0, 1e-12);  // reached, then held exactly
}

TEST(SimulatedQuadruped, SteadyTurnFollowsTheExactCircle) {
  const double v = 0.4, vy = 0.1, w = 0.7;
  SimulatedQuadruped sim(looseRobot(), lag(0.15), PlanarPose{1.0, -2.0, 0.3});
  sim.setCommand(v, vy, w);
  sim.reset(PlanarPose{1.0, -2.0, 0.3}, v, vy, w);
  for (int k = 1; k <= 50; ++k) {
    sim.step(0.1);
    const double t = 0.1 * k;
    // Body twist constant: p(t) = p0 + R(yaw0) [sin(wt) -(1-cos wt); (1-cos wt) sin(wt)] (v, vy) / w.
    const double s = std::sin(w * t) / w, q = (1.0 - std::cos(w * t)) / w;
    const double dxb = s * v - q * vy, dyb = q * v + s * vy;
    const double c0 = std::cos(0.3), s0 = std::sin(0.3);
    EXPECT_NEAR(sim.pose().x, 1.0 + c0 * dxb - s0 * dyb, 1e-9) << t;
    EXPECT_NEAR(sim.pose().y, -2.0 + s0 * dxb + c0 * dyb, 1e-9) << t;
    EXPECT_NEAR(sim.pose().yaw, std::remainder(0.3 + w * t, 2.0 * M_PI), 1e-9) << t;
    const Odometry o = sim.odometry();
    const double yaw = 0.3 + w * t;
    EXPECT_NEAR(o.vx_world, std::cos(yaw) * v - std::sin(yaw) * vy, 1e-9);
    EXPECT_NEAR(o.vy_world, std::sin(yaw) * v + std::cos(yaw) * vy, 1e-9);
    EXPECT_NEAR(o.ax, -w * vy, 1e-12);  // centripetal only
    EXPECT_NEAR(o.ay, w * v, 1e-12);
    EXPECT_DOUBLE_EQ(o.stamp, sim.time());
  }
}

TEST(SimulatedQuadruped, SubStepSizeDoesNotChangeTheResult) {
  SimulatedQuadrupedParams fine = lag(0.15), coarse = lag(0.15);
  fine.max_substep = 2e-4;
  coarse.max_substep = 2e-3;
  SimulatedQuadruped a(looseRobot(), fine), b(looseRobot(), coarse);
  for (auto* s : {&a, &b}) s->setCommand(0.8, 0.2, 1.1);
  for (int k = 0; k < 30; ++k) {
    a.step(0.1);
    b.step(0.1);
  }
  EXPECT_NEAR(a.pose().x, b.pose().x, 1e-5);
  EXPECT_NEAR(a.pose().y, b.pose().y, 1e-5);
  EXPECT_NEAR(a.pose().yaw, b.pose().yaw, 1e-9);
}

TEST(SimulatedQuadruped, NeverExceedsTheRobotsLimits) {
  const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  SimulatedQuadrupedParams p = lag(0.05);
  p.linear_noise = 0.5;
  p.angular_noise = 0.5;
  SimulatedQuadruped sim(r, p);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int k = 0; k < 2000; ++k) {
    if (k % 20 == 0) sim.setCommand(u(rng), u(rng), u(rng));
    sim.step(0.01);
    EXPECT_LE(sim.vx(), r.max_vel_x + 1e-12);
    EXPECT_GE(sim.vx(), -r.max_vel_x_backwards - 1e-12);
    EXPECT_LE(std::fabs(sim.vy()), r.max_vel_y + 1e-12);
    EXPECT_LE(std::fabs(sim.wz()), r.max_vel_theta + 1e-12);
    EXPECT_LE(std::hypot(sim.vx(), sim.vy()), r.max_vel_trans + 1e-12);
  }
}

TEST(SimulatedQuadruped, DeterministicVelocityChangesRespectAccelerationLimits) {
  const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  SimulatedQuadruped sim(r, lag(0.02));
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    if (k % 15 == 0) sim.setCommand(u(rng), u(rng), u(rng));
    const double v0[3] = {sim.vx(), sim.vy(), sim.wz()};
    sim.step(0.01);
    EXPECT_LE(std::fabs(sim.vx() - v0[0]), r.acc_lim_x * 0.01 + 1e-12);
    EXPECT_LE(std::fabs(sim.vy() - v0[1]), r.acc_lim_y * 0.01 + 1e-12);
    EXPECT_LE(std::fabs(sim.wz() - v0[2]), r.acc_lim_theta * 0.01 + 1e-12);
  }
}

TEST(SimulatedQuadruped, CommandsAreClampedLikeTheBridgeClamps) {
  const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  SimulatedQuadruped sim(r, lag(0.1));
  sim.setCommand(2.0, -1.0, -3.0);
  double vx = 2.0, vy = -1.0, wz = -3.0;
  clampToVelocityLimits(r, vx, vy, wz);
  EXPECT_DOUBLE_EQ(sim.commandVx(), vx);
  EXPECT_DOUBLE_EQ(sim.commandVy(), vy);
  EXPECT_DOUBLE_EQ(sim.commandWz(), -0.70);
  sim.setCommand(std::nan(""), 0.1, INFINITY);
  EXPECT_EQ(sim.commandVx(), 0.0);
  EXPECT_EQ(sim.commandWz(), 0.0);
  EXPECT_DOUBLE_EQ(sim.commandVy(), 0.1);
}

TEST(SimulatedQuadruped, NoiseIsSeededAndHasTheOrnsteinUhlenbeckSpread) {
  SimulatedQuadrupedParams p = lag(0.15);
  p.linear_noise = 0.04;
  p.angular_noise = 0.02;
  p.seed = 42;
  SimulatedQuadruped a(looseRobot(), p), b(looseRobot(), p);
  p.seed = 43;
  SimulatedQuadruped c(looseRobot(), p);
  for (auto* s : {&a, &b, &c}) s->setCommand(0.3, 0.0, 0.0);
  for (int k = 0; k < 100; ++k)
    for (auto* s : {&a, &b, &c}) s->step(0.01);
  EXPECT_EQ(a.pose().x, b.pose().x);
  EXPECT_EQ(a.vy(), b.vy());
  EXPECT_NE(a.vy(), c.vy());
  // Stationary spread of dv = -v/T dt + sigma dW: sigma sqrt(T/2). Samples 0.5 s apart (> 3 T)
  // are nearly independent; 4000 of them estimate the spread to about 1 %.
  double sum = 0.0, sum2 = 0.0, sumW2 = 0.0;
  const int n = 4000;
  for (int k = 0; k < n; ++k) {
    a.step(0.5);
    const double e = a.vx() - 0.3;
    sum += e;
    sum2 += e * e;
    sumW2 += a.wz() * a.wz();
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sd, 0.04 * std::sqrt(0.15 / 2.0), 0.05 * 0.04 * std::sqrt(0.15 / 2.0));
  EXPECT_NEAR(std::sqrt(sumW2 / n), 0.02 * std::sqrt(0.15 / 2.0), 0.05 * 0.02 * std::sqrt(0.15 / 2.0));
}

TEST(SimulatedQuadruped, RejectsBadParameters) {
  SimulatedQuadrupedParams p;
  p.time_constant = -1.0;
  EXPECT_THROW(SimulatedQuadruped(looseRobot(), p), std::invalid_argument);
  p = {};
  p.max_substep = 0.0;
  EXPECT_THROW(SimulatedQuadruped(looseRobot(), p), std::invalid_argument);
  p = {};
  p.linear_noise = std::nan("");
  EXPECT_THROW(SimulatedQuadruped(looseRobot(), p), std::invalid_argument);
  SimulatedQuadruped sim(looseRobot());
  EXPECT_THROW(sim.step(-0.1), std::invalid_argument);
  EXPECT_THROW(sim.step(std::nan("")), std::invalid_argument);
  sim.step(0.0);
  EXPECT_EQ(sim.time(), 0.0);
}

TEST(VelocityLimits, ClampsPerAxisThenTotalSpeedKeepingDirection) {
  const RobotModel r = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  for (int k = 0; k < 5000; ++k) {
    const double in[3] = {u(rng), u(rng), u(rng)};
    double vx = in[0], vy = in[1], wz = in[2];
    const bool changed = clampToVelocityLimits(r, vx, vy, wz);
    ASSERT_LE(vx, r.max_vel_x + 1e-15);
    ASSERT_GE(vx, -r.max_vel_x_backwards - 1e-15);
    ASSERT_LE(std::fabs(vy), r.max_vel_y + 1e-15);
    ASSERT_LE(std::fabs(wz), r.max_vel_theta + 1e-15);
    ASSERT_LE(std::hypot(vx, vy), r.max_vel_trans + 1e-12);
    const bool inside = in[0] <= r.max_vel_x && in[0] >= -r.max_vel_x_backwards && std::fabs(in[1]) <= r.max_vel_y &&
                        std::fabs(in[2]) <= r.max_vel_theta && std::hypot(in[0], in[1]) <= r.max_vel_trans;
    ASSERT_EQ(changed, !inside);
    if (inside) {
      ASSERT_EQ(vx, in[0]);
      ASSERT_EQ(vy, in[1]);
    }
    // The total-speed step only scales: (vx, vy) stays parallel to the per-axis clamp.
    const double px = std::clamp(in[0], -r.max_vel_x_backwards, r.max_vel_x);
    const double py = std::clamp(in[1], -r.max_vel_y, r.max_vel_y);
    ASSERT_NEAR(vx * py - vy * px, 0.0, 1e-12);
    ASSERT_GE(vx * px + vy * py, 0.0);
  }
  double vx = 1.0, vy = 0.0, wz = 0.0;
  RobotModel diff = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini_diff.yaml"));
  vy = 0.3;
  EXPECT_TRUE(clampToVelocityLimits(diff, vx, vy, wz));
  EXPECT_EQ(vy, 0.0);
  EXPECT_DOUBLE_EQ(vx, 0.75);
}
