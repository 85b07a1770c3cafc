#include "TebTestSupport.h"

#include "kinonav/optimization/FootprintCircles.h"

#include <gtest/gtest.h>

#include <iostream>

namespace kinonav::test {
namespace {

RobotModel withFootprint(std::vector<Eigen::Vector2d> polygon) {
  RobotModel r = jueyingMini();
  r.footprint = std::move(polygon);
  return r;
}

// Circle-model clearance of a point q: min_j (|q - c_j| - r_j).
double circleClearance(const std::vector<FootprintCircle>& circles, const Eigen::Vector2d& q) {
  double d = std::numeric_limits<double>::infinity();
  for (const auto& c : circles) d = std::min(d, (q - c.centre).norm() - c.radius);
  return d;
}

// The circles cover the polygon (every inside point is in a circle), so their clearance never
// exceeds the exact one; how much they under-estimate it is measured and printed.
void checkCover(const RobotModel& robot, const char* name) {
  const auto circles = coverFootprint(robot);
  ASSERT_FALSE(circles.empty());
  std::mt19937 rng(7);
  const double reach = robot.circumscribedRadius();
  std::uniform_real_distribution<double> u(-reach - 0.6, reach + 0.6);
  double worstOver = -1e9, worstUnder = 0.0;
  for (int k = 0; k < 20000; ++k) {
    const Eigen::Vector2d q(u(rng), u(rng));
    bool inside = false;
    const double exact = pointPolygonDistance(q, robot.footprint, &inside);
    if (inside) {
      EXPECT_LE(circleClearance(circles, q), 1e-9) << "uncovered point " << q.transpose();
      continue;
    }
    if (exact > 0.6) continue;
    const double approx = circleClearance(circles, q);
    worstOver = std::max(worstOver, approx - exact);
    worstUnder = std::max(worstUnder, exact - approx);
  }
  EXPECT_LE(worstOver, 1e-9) << "circle clearance above the exact polygon clearance";
  const double excess = footprintCoverExcess(robot.footprint, circles);
  std::cout << "[ footprint cover " << name << " ] " << circles.size() << " circles, radii";
  for (const auto& c : circles) std::cout << " " << c.radius << "@(" << c.centre.x() << "," << c.centre.y() << ")";
  std::cout << "; reach beyond the polygon " << excess << " m; clearance under-estimated by up to " << worstUnder
            << " m within 0.6 m of it\n";
  EXPECT_NEAR(worstUnder, excess, 0.02);
}

TEST(FootprintCircles, CoverTheJueyingMiniRectangle) {
  const RobotModel robot = jueyingMini();
  const auto circles = coverFootprint(robot);
  EXPECT_GE(circles.size(), 2u);  // one 0.36 m circle would reach 0.16 m beyond the sides
  checkCover(robot, "0.6 x 0.4");
  EXPECT_LT(footprintCoverExcess(robot.footprint, circles), 0.1);
}

TEST(FootprintCircles, CoverOtherShapes) {
  checkCover(withFootprint({{0.45, 0.15}, {-0.45, 0.15}, {-0.45, -0.15}, {0.45, -0.15}}), "0.9 x 0.3");
  checkCover(withFootprint({{0.3, 0.3}, {-0.3, 0.3}, {-0.3, -0.3}, {0.3, -0.3}}), "square");
  checkCover(withFootprint({{0.4, 0.0}, {0.1, 0.25}, {-0.3, 0.2}, {-0.3, -0.2}, {0.1, -0.25}}), "pentagon");
  // A circular robot is one circle of its radius; a point robot one of radius 0.
  RobotModel round = jueyingMini();
  round.footprint.clear();
  round.footprint_radius = 0.25;
  const auto one = coverFootprint(round);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].radius, 0.25);
  EXPECT_EQ(one[0].centre, Eigen::Vector2d::Zero());
}

TEST(FootprintCircles, ForcedCount) {
  const auto three = coverFootprint(jueyingMini(), 3);
  EXPECT_EQ(three.size(), 3u);
  checkCover(jueyingMini(), "0.6 x 0.4 (auto)");
}

TEST(FootprintCircles, PointPolygonDistance) {
  const std::vector<Eigen::Vector2d> square = {{1, 1}, {-1, 1}, {-1, -1}, {1, -1}};
  bool inside = false;
  EXPECT_DOUBLE_EQ(pointPolygonDistance({3, 0}, square, &inside), 2.0);
  EXPECT_FALSE(inside);
  EXPECT_DOUBLE_EQ(pointPolygonDistance({0.5, 0}, square, &inside), 0.5);
  EXPECT_TRUE(inside);
  EXPECT_DOUBLE_EQ(pointPolygonDistance({2, 2}, square, &inside), std::sqrt(2.0));
}

}  // namespace
}  // namespace kinonav::test
