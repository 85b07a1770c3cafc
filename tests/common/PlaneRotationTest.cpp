// PlaneRotation against Eigen's rotation matrix, over seeded random headings and vectors.

#include "kinonav/common/PlaneRotation.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

TEST(PlaneRotation, ToWorldIsTheRotationMatrixAndToBodyItsTranspose) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> yawDist(-4.0 * M_PI, 4.0 * M_PI), value(-5.0, 5.0);
  for (int trial = 0; trial < 500; ++trial) {
    const double yaw = yawDist(rng);
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(yaw).toRotationMatrix();
    const Eigen::Vector2d v(value(rng), value(rng));
    const PlaneRotation rotation(yaw);
    EXPECT_LT((rotation.toWorld(v) - R * v).norm(), 1e-12) << trial;
    EXPECT_LT((rotation.toBody(v) - R.transpose() * v).norm(), 1e-12) << trial;
    EXPECT_LT((rotation.toBody(rotation.toWorld(v)) - v).norm(), 1e-12) << trial;
    const Eigen::Vector2d at(value(rng), value(rng));
    EXPECT_LT((rotation.placeAt(at.x(), at.y(), v.x(), v.y()) - (at + R * v)).norm(), 1e-12) << trial;
  }
}

TEST(PlaneRotation, BodyAxesOfAQuarterTurn) {
  // Facing +y (yaw pi/2): world +y is body forward, world +x is body right (-y).
  const PlaneRotation rotation(M_PI / 2);
  EXPECT_NEAR(rotation.toBody(0.0, 1.0).x(), 1.0, 1e-15);
  EXPECT_NEAR(rotation.toBody(0.0, 1.0).y(), 0.0, 1e-15);
  EXPECT_NEAR(rotation.toBody(1.0, 0.0).x(), 0.0, 1e-15);
  EXPECT_NEAR(rotation.toBody(1.0, 0.0).y(), -1.0, 1e-15);
}
