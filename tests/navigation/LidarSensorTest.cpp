#include "kinonav/navigation/LidarSensor.h"

#include "kinonav/common/InputError.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {
/// A 10 m x 6 m room (0.05 m cells) whose walls are one cell thick at the border.
OccupancyGrid room() {
  OccupancyGrid g(200, 120, 0.05, -2.0, -1.0);
  for (int x = 0; x < g.width(); ++x) {
    g.set(x, 0, CellState::Occupied);
    g.set(x, g.height() - 1, CellState::Occupied);
  }
  for (int y = 0; y < g.height(); ++y) {
    g.set(0, y, CellState::Occupied);
    g.set(g.width() - 1, y, CellState::Occupied);
  }
  return g;
}

/// Analytic distance from o along d to the inner faces of the room's walls.
double roomDistance(const Eigen::Vector2d& o, const Eigen::Vector2d& d) {
  const double xMin = -2.0 + 0.05, xMax = 8.0 - 0.05, yMin = -1.0 + 0.05, yMax = 5.0 - 0.05;
  double t = 1e9;
  if (d.x() > 0) t = std::min(t, (xMax - o.x()) / d.x());
  if (d.x() < 0) t = std::min(t, (xMin - o.x()) / d.x());
  if (d.y() > 0) t = std::min(t, (yMax - o.y()) / d.y());
  if (d.y() < 0) t = std::min(t, (yMin - o.y()) / d.y());
  return t;
}
}  // namespace

TEST(LidarSensor, GridRangesMatchAnalyticWallDistances) {
  const SimWorld world(room());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> ux(-1.5, 7.5), uy(-0.5, 4.5), ua(-M_PI, M_PI);
  for (int trial = 0; trial < 2000; ++trial) {
    const Eigen::Vector2d o(ux(rng), uy(rng));
    const double a = ua(rng);
    const Eigen::Vector2d d(std::cos(a), std::sin(a));
    EXPECT_NEAR(LidarSensor::castGrid(world.trueGrid(), o, d, 100.0), roomDistance(o, d), 1e-9) << trial;
  }
}

TEST(LidarSensor, AxisAlignedAndOutOfRangeBeams) {
  const SimWorld world(room());
  LidarParams p;
  p.beams = 4;  // -pi, -pi/2, 0, pi/2 relative to the heading
  p.range_max = 5.0;
  LidarSensor lidar(p);
  const LaserScan s = lidar.scan(world, 0.0, 0.0, 0.0, 0.0);
  ASSERT_EQ(s.ranges.size(), 4u);
  EXPECT_NEAR(s.ranges[0], 1.95, 1e-9);  // -x wall at -1.95
  EXPECT_NEAR(s.ranges[1], 0.95, 1e-9);  // -y wall at -0.95
  EXPECT_EQ(s.source[2], LaserScan::kNoReturn);  // +x wall 7.95 m away > range_max
  EXPECT_EQ(s.ranges[2], 5.0);
  EXPECT_NEAR(s.ranges[3], 4.95, 1e-9);
  EXPECT_EQ(s.source[3], LaserScan::kStatic);
}

TEST(LidarSensor, FieldOfViewIsCentredOnHeading) {
  const SimWorld world(room());
  LidarParams p;
  p.fov = M_PI / 2;
  p.beams = 3;
  LidarSensor lidar(p);
  const LaserScan s = lidar.scan(world, 1.0, 1.0, M_PI / 2, 0.0);
  EXPECT_NEAR(s.beamAngle(0), M_PI / 4, 1e-12);
  EXPECT_NEAR(s.beamAngle(2), 3 * M_PI / 4, 1e-12);
  EXPECT_NEAR(s.ranges[1], 3.95, 1e-9);
  EXPECT_NEAR(s.ranges[0], 3.95 * std::sqrt(2.0), 1e-9);
}

TEST(LidarSensor, MovingObstaclesOccludeAndAreLabelled) {
  SimWorld world(room());
  world.addMovingObstacle(MovingObstacle::constantVelocity("disc", Shape::disc({0, 0}, 0.5), {2.0, 2.0}, {1.0, 0.0}));
  world.addMovingObstacle(MovingObstacle::constantVelocity("box", Shape::box({0, 0}, 1.0, 1.0), {0.0, 4.0}, {0, 0}));
  LidarParams p;
  p.beams = 720;
  LidarSensor lidar(p);
  const double t = 2.0;  // the disc is at (4, 2)
  const Eigen::Vector2d o(0.0, 2.0);
  const LaserScan s = lidar.scan(world, o.x(), o.y(), 0.0, t);
  int discBeams = 0;
  for (std::size_t i = 0; i < s.ranges.size(); ++i) {
    const Eigen::Vector2d d = s.beamDirection(i);
    // Analytic ray-disc distance: centre c, radius R.
    const Eigen::Vector2d oc = o - Eigen::Vector2d(4.0, 2.0);
    const double b = oc.dot(d), disc = b * b - (oc.squaredNorm() - 0.25);
    double expected = roomDistance(o, d);
    int source = LaserScan::kStatic;
    if (disc >= 0.0 && -b - std::sqrt(disc) >= 0.0 && -b - std::sqrt(disc) < expected) {
      expected = -b - std::sqrt(disc);
      source = 0;
    }
    // Box [-0.5, 0.5] x [3.5, 4.5]: its bottom face y = 3.5 for upward beams through it.
    if (d.y() > 0) {
      const double tb = (3.5 - o.y()) / d.y();
      const double xb = o.x() + tb * d.x();
      if (xb >= -0.5 && xb <= 0.5 && tb < expected) {
        expected = tb;
        source = 1;
      }
    }
    if (expected > p.range_max) continue;
    EXPECT_NEAR(s.ranges[i], expected, 1e-9) << i;
    EXPECT_EQ(s.source[i], source) << i;
    discBeams += source == 0;
  }
  // The disc subtends 2 asin(0.5 / 4) = 14.4 deg: about 28 beams at 0.5 deg.
  EXPECT_NEAR(discBeams, 28, 2);
}

TEST(LidarSensor, NoiseIsSeededAndUnbiased) {
  const SimWorld world(room());
  LidarParams p;
  p.beams = 2000;
  p.noise_std = 0.02;
  LidarSensor a(p, 42), b(p, 42), c(p, 43);
  const LaserScan sa = a.scan(world, 3.0, 2.0, 0.3, 0.0);
  const LaserScan sb = b.scan(world, 3.0, 2.0, 0.3, 0.0);
  const LaserScan sc = c.scan(world, 3.0, 2.0, 0.3, 0.0);
  EXPECT_EQ(sa.ranges, sb.ranges);
  EXPECT_NE(sa.ranges, sc.ranges);
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 0; i < sa.ranges.size(); ++i) {
    const double e = sa.ranges[i] - roomDistance(sa.origin, sa.beamDirection(i));
    sum += e;
    sum2 += e * e;
  }
  const double n = static_cast<double>(sa.ranges.size());
  EXPECT_NEAR(sum / n, 0.0, 4 * 0.02 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), 0.02, 0.002);
}

TEST(LidarSensor, RejectsBadParameters) {
  LidarParams p;
  p.beams = 0;
  EXPECT_THROW(LidarSensor{p}, InputError);
  p = {};
  p.range_max = -1;
  EXPECT_THROW(LidarSensor{p}, InputError);
  p = {};
  p.fov = 7.0;
  EXPECT_THROW(LidarSensor{p}, InputError);
  p = {};
  p.fov = 1.0;
  p.beams = 1;
  EXPECT_THROW(LidarSensor{p}, InputError);
}
