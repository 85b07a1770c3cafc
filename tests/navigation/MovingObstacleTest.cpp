#include "kinonav/navigation/MovingObstacle.h"

#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

using namespace kinonav;

TEST(MovingObstacle, ConstantVelocityIsLinear) {
  const auto m = MovingObstacle::constantVelocity("m", Shape::disc({0, 0}, 0.3), {1.0, 2.0}, {0.5, -0.25});
  EXPECT_TRUE(m.positionAt(4.0).isApprox(Eigen::Vector2d(3.0, 1.0)));
  EXPECT_TRUE(m.velocityAt(100.0).isApprox(Eigen::Vector2d(0.5, -0.25)));
  EXPECT_TRUE(m.shapeAt(2.0).centre().isApprox(Eigen::Vector2d(2.0, 1.5)));
}

TEST(MovingObstacle, BouncesBetweenWaypoints) {
  // L-shaped path 0 -> (4,0) -> (4,3): length 7, period 14 s at 1 m/s.
  const auto m = MovingObstacle::bouncing("b", Shape::box({0, 0}, 0.5, 0.5), {{0, 0}, {4, 0}, {4, 3}}, 1.0);
  EXPECT_TRUE(m.positionAt(0.0).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(m.positionAt(2.0).isApprox(Eigen::Vector2d(2, 0)));
  EXPECT_TRUE(m.positionAt(5.0).isApprox(Eigen::Vector2d(4, 1)));
  EXPECT_TRUE(m.positionAt(7.0).isApprox(Eigen::Vector2d(4, 3)));
  EXPECT_TRUE(m.positionAt(8.0).isApprox(Eigen::Vector2d(4, 2)));   // coming back
  EXPECT_TRUE(m.positionAt(12.0).isApprox(Eigen::Vector2d(2, 0)));
  EXPECT_TRUE(m.positionAt(14.0 + 5.0).isApprox(Eigen::Vector2d(4, 1)));  // periodic
  EXPECT_TRUE(m.velocityAt(5.0).isApprox(Eigen::Vector2d(0, 1)));
  EXPECT_TRUE(m.velocityAt(8.0).isApprox(Eigen::Vector2d(0, -1)));
  EXPECT_TRUE(m.velocityAt(12.0).isApprox(Eigen::Vector2d(-1, 0)));
  // Speed is constant: finite differences of the position everywhere off the turning points.
  for (double t = 0.05; t < 30.0; t += 0.37) {
    const double v = (m.positionAt(t + 1e-4) - m.positionAt(t)).norm() / 1e-4;
    EXPECT_NEAR(v, 1.0, 1e-6) << t;
  }
}

TEST(MovingObstacle, RejectsBadInput) {
  EXPECT_THROW(MovingObstacle::bouncing("b", Shape::disc({0, 0}, 1), {{0, 0}}, 1.0), InputError);
  EXPECT_THROW(MovingObstacle::bouncing("b", Shape::disc({0, 0}, 1), {{0, 0}, {0, 0}}, 1.0), InputError);
  EXPECT_THROW(MovingObstacle::bouncing("b", Shape::disc({0, 0}, 1), {{0, 0}, {1, 0}}, 0.0), InputError);
}
