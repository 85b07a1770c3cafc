// FootprintChecker against brute force: exact polygon-vs-square tests and distances written here,
// a rasterisation, many seeded random poses on random grids and on a real map, every footprint
// kind (box, convex polygon, non-convex polygon, circle, point), with and without the fast path.

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include "BoxRobot.h"
#include "CollisionReference.h"
#include "TestSupport.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <thread>
#include <vector>

namespace kinonav {
namespace {

namespace ref = reference;

RobotModel baseRobot(const std::string& name) {
  RobotModel r;
  r.name = name;
  r.source = "test robot " + name;
  r.max_vel_x = 1.0;
  r.max_vel_x_backwards = 0.2;
  r.max_vel_y = 0.3;
  r.max_vel_theta = 1.0;
  r.acc_lim_x = 1.0;
  r.acc_lim_y = 0.5;
  r.acc_lim_theta = 1.0;
  return r;
}

RobotModel polygonRobot(const std::string& name, std::vector<Eigen::Vector2d> polygon) {
  RobotModel r = baseRobot(name);
  r.footprint = std::move(polygon);
  return r;
}

// Every footprint kind the checker handles differently.
std::vector<RobotModel> robots() {
  std::vector<RobotModel> rs;
  rs.push_back(polygonRobot("box", test::boxFootprint()));
  rs.push_back(polygonRobot("offset_box_cw", {{0.40, -0.15}, {-0.20, -0.15}, {-0.20, 0.25}, {0.40, 0.25}}));
  rs.push_back(polygonRobot("hexagon", {{0.35, 0.0}, {0.18, 0.25}, {-0.2, 0.25}, {-0.3, 0.0}, {-0.2, -0.22}, {0.15, -0.25}}));
  rs.push_back(polygonRobot("rotated_square", {{0.25, 0.0}, {0.0, 0.25}, {-0.25, 0.0}, {0.0, -0.25}}));
  // A U shape opening forwards, and an L: non-convex.
  rs.push_back(polygonRobot("u_shape", {{0.35, 0.30}, {-0.25, 0.30}, {-0.25, -0.30}, {0.35, -0.30}, {0.35, -0.15},
                                        {0.10, -0.15}, {0.10, 0.15}, {0.35, 0.15}}));
  rs.push_back(polygonRobot("l_shape", {{0.4, -0.1}, {0.4, 0.1}, {0.1, 0.1}, {0.1, 0.45}, {-0.1, 0.45}, {-0.1, -0.1}}));
  RobotModel circle = baseRobot("circle");
  circle.footprint_radius = 0.23;
  rs.push_back(circle);
  rs.push_back(baseRobot("point"));
  return rs;
}

// Random obstacles (single cells and blocks) and unknown cells.
OccupancyGrid randomGrid(std::mt19937& rng, int w, int h, double res, double occupiedShare = 0.05) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  OccupancyGrid g(w, h, res, -0.37 * w * res + u(rng), -0.21 * h * res - u(rng));
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx) {
      const double p = u(rng);
      if (p < occupiedShare) g.set(cx, cy, CellState::Occupied);
      else if (p < 1.4 * occupiedShare) g.set(cx, cy, CellState::Unknown);
    }
  std::uniform_int_distribution<int> X(0, w - 1), Y(0, h - 1), S(1, 6);
  for (int b = 0; b < 6; ++b) {
    const int x0 = X(rng), y0 = Y(rng), bw = S(rng), bh = S(rng);
    test::occupyCells(g, x0, y0, std::min(w, x0 + bw), std::min(h, y0 + bh));
  }
  return g;
}

struct Pose {
  double x, y, yaw;
};

Pose randomPose(std::mt19937& rng, const OccupancyGrid& g, double overhang) {
  std::uniform_real_distribution<double> ux(g.originX() - overhang, g.originX() + g.widthMeters() + overhang);
  std::uniform_real_distribution<double> uy(g.originY() - overhang, g.originY() + g.heightMeters() + overhang);
  std::uniform_real_distribution<double> ua(-M_PI, M_PI);
  return {ux(rng), uy(rng), ua(rng)};
}

// The reference answer, or "ambiguous" when growing / shrinking the footprint by 1e-7 relative
// changes it (a pose that just touches an obstacle: either answer is right).
enum class RefAnswer { Free, Collision, Ambiguous };
RefAnswer referenceCollision(const OccupancyGrid& g, const RobotModel& robot, const Pose& p, bool unknownIsObstacle) {
  const bool mid = ref::inCollision(g, ref::placed(robot, p.x, p.y, p.yaw), unknownIsObstacle);
  const bool grown = ref::inCollision(g, ref::placed(robot, p.x, p.y, p.yaw, 1.0 + 1e-7), unknownIsObstacle);
  const bool shrunk = ref::inCollision(g, ref::placed(robot, p.x, p.y, p.yaw, 1.0 - 1e-7), unknownIsObstacle);
  if (grown != shrunk || grown != mid) return RefAnswer::Ambiguous;
  return mid ? RefAnswer::Collision : RefAnswer::Free;
}

TEST(FootprintCheckerTest, ShapesAreDecomposedAsDocumented) {
  OccupancyGrid g(20, 20, 0.1);
  const Costmap cm(g, polygonRobot("box", {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}}));
  for (const RobotModel& r : robots()) {
    const FootprintChecker c(cm, r);
    const std::size_t expected = r.name == "u_shape" ? 6u : r.name == "l_shape" ? 4u : 1u;
    EXPECT_EQ(c.footprintPieceCount(), expected) << r.name;
    EXPECT_NEAR(c.circumscribedRadius(), r.circumscribedRadius(), 1e-12);
  }
}

TEST(FootprintCheckerTest, MatchesBruteForceOnRandomGrids) {
  std::mt19937 rng(20240611);
  int compared = 0, ambiguous = 0, collisions = 0;
  for (int gridIndex = 0; gridIndex < 12; ++gridIndex) {
    const double res = gridIndex % 3 == 0 ? 0.05 : gridIndex % 3 == 1 ? 0.1 : 0.25;
    const OccupancyGrid g = randomGrid(rng, 30 + 3 * gridIndex, 24 + 2 * gridIndex, res);
    const bool unknownIsObstacle = gridIndex % 2 == 0;
    CostmapParams params;
    params.unknown_is_obstacle = unknownIsObstacle;
    for (const RobotModel& robot : robots()) {
      const Costmap cm(g, robot, params);
      const FootprintChecker fast(cm, robot);
      const FootprintChecker slow(cm, robot, {std::nullopt, false});
      ASSERT_EQ(fast.unknownIsObstacle(), unknownIsObstacle);
      for (int k = 0; k < 150; ++k) {
        const Pose p = randomPose(rng, g, 0.3);
        const RefAnswer want = referenceCollision(g, robot, p, unknownIsObstacle);
        if (want == RefAnswer::Ambiguous) {
          ++ambiguous;
          continue;
        }
        ++compared;
        collisions += want == RefAnswer::Collision;
        const bool got = fast.inCollision(p.x, p.y, p.yaw);
        ASSERT_EQ(got, want == RefAnswer::Collision)
            << robot.name << " grid " << gridIndex << " pose " << p.x << " " << p.y << " " << p.yaw;
        ASSERT_EQ(slow.inCollision(p.x, p.y, p.yaw), got) << robot.name << " fast path disagrees with FCL";
      }
      const FootprintCheckerStats s = fast.stats();
      EXPECT_EQ(s.queries, 150u);
      EXPECT_EQ(s.queries, s.out_of_map + s.fast_free + s.fast_collision + s.fcl_collide);
      EXPECT_EQ(slow.stats().fast_free + slow.stats().fast_collision, 0u);
    }
  }
  EXPECT_GT(compared, 12 * 8 * 150 * 99 / 100);
  EXPECT_LT(ambiguous, compared / 100 + 1);
  // Both answers occur often: the test would notice a checker stuck on one answer.
  EXPECT_GT(collisions, compared / 5);
  EXPECT_LT(collisions, compared * 4 / 5);
}

TEST(FootprintCheckerTest, RasterisedCellsAgree) {
  // A second, cruder reference: cells hit by points sampled over the footprint. A hit obstacle
  // cell implies a collision; the exact test may find more (thin slivers between samples).
  std::mt19937 rng(7);
  const OccupancyGrid g = randomGrid(rng, 50, 40, 0.1);
  int agree = 0, total = 0;
  for (const RobotModel& robot : robots()) {
    if (robot.isPoint()) continue;
    const Costmap cm(g, robot);
    const FootprintChecker checker(cm, robot);
    for (int k = 0; k < 300; ++k) {
      const Pose p = randomPose(rng, g, 0.0);
      bool rasterHit = false;
      for (const auto& [cx, cy] : ref::rasterise(g, ref::placed(robot, p.x, p.y, p.yaw), 0.01))
        rasterHit = rasterHit || ref::isObstacle(g, cx, cy, true);
      const bool got = checker.inCollision(p.x, p.y, p.yaw);
      if (rasterHit) {
        EXPECT_TRUE(got) << robot.name << " " << p.x << " " << p.y << " " << p.yaw;
      }
      agree += rasterHit == got;
      ++total;
    }
  }
  EXPECT_GT(agree, total * 97 / 100);
}

TEST(FootprintCheckerTest, DistancesMatchBruteForce) {
  std::mt19937 rng(99);
  int positive = 0;
  for (int gridIndex = 0; gridIndex < 4; ++gridIndex) {
    const OccupancyGrid g = randomGrid(rng, 40, 32, gridIndex % 2 ? 0.1 : 0.05, 0.005);
    for (const RobotModel& robot : robots()) {
      const Costmap cm(g, robot);
      const FootprintChecker fast(cm, robot);
      const FootprintChecker slow(cm, robot, {std::nullopt, false});
      for (int k = 0; k < 60; ++k) {
        const Pose p = randomPose(rng, g, 0.1);
        const double cap = 10.0;  // larger than the grids: uncapped
        const double want = ref::distance(g, ref::placed(robot, p.x, p.y, p.yaw), true, cap);
        const double got = fast.signedDistance(p.x, p.y, p.yaw);
        ASSERT_NEAR(got, want, 2e-6) << robot.name << " " << p.x << " " << p.y << " " << p.yaw;
        ASSERT_NEAR(slow.signedDistance(p.x, p.y, p.yaw), got, 1e-9);
        ASSERT_EQ(got == 0.0, fast.inCollision(p.x, p.y, p.yaw) || want < 1e-6) << robot.name;
        positive += got > 0.0;
        // clearance(max) = min(distance, max), with and without the fast path.
        for (const double maxDistance : {0.05, 0.3, 1.0}) {
          ASSERT_NEAR(fast.clearance(p.x, p.y, p.yaw, maxDistance), std::min(want, maxDistance), 2e-6) << robot.name;
          ASSERT_NEAR(slow.clearance(p.x, p.y, p.yaw, maxDistance), std::min(want, maxDistance), 2e-6) << robot.name;
        }
      }
    }
  }
  EXPECT_GT(positive, 4 * 8 * 60 / 4);
}

TEST(FootprintCheckerTest, KnownGeometry) {
  // One obstacle cell [1.0, 1.1] x [1.0, 1.1] in an empty 4 m x 4 m map at 0.1 m.
  OccupancyGrid g(40, 40, 0.1);
  g.set(10, 10, CellState::Occupied);
  const RobotModel box = polygonRobot("box", test::boxFootprint());
  const Costmap cm(g, box);
  const FootprintChecker c(cm, box);
  // Facing +x, front edge at x = 0.5 + 0.3: 0.2 m short of the cell.
  EXPECT_NEAR(c.signedDistance(0.5, 1.05, 0.0), 0.2, 1e-6);
  EXPECT_FALSE(c.inCollision(0.5, 1.05, 0.0));
  // Turned 90 degrees the front edge is at x = 0.5 + 0.2: 0.3 m away.
  EXPECT_NEAR(c.signedDistance(0.5, 1.05, M_PI / 2), 0.3, 1e-6);
  // Overlapping the cell.
  EXPECT_TRUE(c.inCollision(0.75, 1.05, 0.0));
  EXPECT_EQ(c.signedDistance(0.75, 1.05, 0.0), 0.0);
  // Diagonal: corner (0.9, 0.8) of the box at (0.6, 0.6) to the cell corner (1.0, 1.0); the border is 0.3 away.
  EXPECT_NEAR(c.signedDistance(0.6, 0.6, 0.0), std::hypot(0.1, 0.2), 1e-6);
  // The map border is an obstacle: 0.1 m from the left edge, straddling it, and far outside.
  EXPECT_NEAR(c.signedDistance(0.4, 2.0, 0.0), 0.1, 1e-9);
  EXPECT_TRUE(c.inCollision(0.25, 2.0, 0.0));
  EXPECT_TRUE(c.inCollision(-5.0, 2.0, 0.0));
  EXPECT_EQ(c.signedDistance(-5.0, 2.0, 0.0), 0.0);
  EXPECT_TRUE(c.inCollision(std::nan(""), 2.0, 0.0));
  EXPECT_TRUE(c.inCollision(2.0, 2.0, std::nan("")));
  EXPECT_EQ(c.signedDistance(2.0, 2.0, std::numeric_limits<double>::infinity()), 0.0);
  RobotModel circle = baseRobot("circle");
  circle.footprint_radius = 0.2;
  const FootprintChecker round(cm, circle);
  EXPECT_TRUE(round.inCollision(2.0, 2.0, std::nan("")));  // yaw does not matter, but NaN is no pose
  EXPECT_FALSE(round.inCollision(2.0, 2.0, 1.0));
}

TEST(FootprintCheckerTest, NonConvexFootprintIsNotItsHull) {
  // A pillar inside the notch of the U does not collide, though it is inside the convex hull.
  OccupancyGrid g(40, 40, 0.05);
  g.set(20, 20, CellState::Occupied);  // [1.0, 1.05] x [1.0, 1.05]
  const RobotModel u = polygonRobot("u_shape", {{0.35, 0.30}, {-0.25, 0.30}, {-0.25, -0.30}, {0.35, -0.30}, {0.35, -0.15},
                                                {0.10, -0.15}, {0.10, 0.15}, {0.35, 0.15}});
  const Costmap cm(g, u);
  const FootprintChecker c(cm, u);
  // Centre at (0.8, 1.025): the notch spans x in [0.9, 1.15], y in [0.875, 1.175].
  EXPECT_FALSE(c.inCollision(0.8, 1.025, 0.0));
  EXPECT_NEAR(c.signedDistance(0.8, 1.025, 0.0), 0.1, 1e-6);  // to the notch's back wall (sides: 0.125)
  EXPECT_TRUE(c.inCollision(0.8, 1.025, M_PI));  // turned around, the solid back covers the pillar
}

TEST(FootprintCheckerTest, UnknownCellsFollowTheCostmapUnlessOverridden) {
  OccupancyGrid g(30, 30, 0.1, 0.0, 0.0);
  for (int cy = 12; cy < 18; ++cy)
    for (int cx = 12; cx < 18; ++cx) g.set(cx, cy, CellState::Unknown);
  const RobotModel circle = [] {
    RobotModel r = baseRobot("circle");
    r.footprint_radius = 0.2;
    return r;
  }();
  CostmapParams lethal, kept;
  kept.unknown_is_obstacle = false;
  EXPECT_TRUE(FootprintChecker(Costmap(g, circle, lethal), circle).inCollision(1.5, 1.5, 0.0));
  EXPECT_FALSE(FootprintChecker(Costmap(g, circle, kept), circle).inCollision(1.5, 1.5, 0.0));
  EXPECT_TRUE(FootprintChecker(Costmap(g, circle, kept), circle, {true, true}).inCollision(1.5, 1.5, 0.0));
  EXPECT_FALSE(FootprintChecker(Costmap(g, circle, lethal), circle, {false, true}).inCollision(1.5, 1.5, 0.0));
  // The override also builds its own distance field: the fast path must not say "collision".
  const FootprintChecker overridden(Costmap(g, circle, lethal), circle, {false, true});
  EXPECT_NEAR(overridden.signedDistance(1.5, 1.5, 0.0), 1.5 - 0.2, 1e-6);  // to the border
}

TEST(FootprintCheckerTest, MergedBoxesAreFewOnBlockyMaps) {
  OccupancyGrid g(100, 100, 0.05);
  test::occupyCells(g, 40, 0, 45, 100);  // a wall: one box
  test::occupyCells(g, 60, 10, 80, 30);  // a block: one box
  const RobotModel box = polygonRobot("box", test::boxFootprint());
  const FootprintChecker c(Costmap(g, box), box);
  EXPECT_EQ(c.obstacleBoxCount(), 2u);
}

TEST(FootprintCheckerTest, InvalidFootprintsAreRejected) {
  OccupancyGrid g(10, 10, 0.1);
  const RobotModel ok = polygonRobot("box", {{0.3, 0.2}, {-0.3, 0.2}, {-0.3, -0.2}, {0.3, -0.2}});
  const Costmap cm(g, ok);
  // Self-crossing (bow tie) and origin outside.
  EXPECT_THROW(FootprintChecker(cm, polygonRobot("bowtie", {{0.3, 0.2}, {-0.3, -0.2}, {-0.3, 0.2}, {0.3, -0.2}})),
               InputError);
  EXPECT_THROW(FootprintChecker(cm, polygonRobot("away", {{1.3, 0.2}, {0.7, 0.2}, {0.7, -0.2}, {1.3, -0.2}})), InputError);
}

TEST(FootprintCheckerTest, ConcurrentQueriesAgreeWithSerialOnes) {
  std::mt19937 rng(5);
  const OccupancyGrid g = randomGrid(rng, 60, 60, 0.05);
  const RobotModel robot = robots()[2];  // hexagon: a Convex prism
  const Costmap cm(g, robot);
  const FootprintChecker checker(cm, robot);
  std::vector<Pose> poses;
  for (int k = 0; k < 4000; ++k) poses.push_back(randomPose(rng, g, 0.0));
  std::vector<double> serial(poses.size());
  for (std::size_t k = 0; k < poses.size(); ++k) serial[k] = checker.signedDistance(poses[k].x, poses[k].y, poses[k].yaw);
  std::vector<double> parallel(poses.size());
  std::vector<char> collide(poses.size());
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (std::size_t k = t; k < poses.size(); k += 4) {
        parallel[k] = checker.signedDistance(poses[k].x, poses[k].y, poses[k].yaw);
        collide[k] = checker.inCollision(poses[k].x, poses[k].y, poses[k].yaw);
      }
    });
  for (auto& th : threads) th.join();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    ASSERT_EQ(parallel[k], serial[k]);
    if (serial[k] > 1e-6) {
      ASSERT_FALSE(collide[k]);
    }
  }
  EXPECT_EQ(checker.stats().queries, 3u * poses.size());
}

TEST(FootprintCheckerTest, RealMapAgreesWithBruteForce) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const OccupancyGrid g = loadMap(test::sharedMapsDir() + "/ros/tb3_sandbox.yaml");
  const RobotModel robot = RobotModel::fromYaml(test::sourcePath("robots/jueying_mini.yaml"));
  const Costmap cm(g, robot);
  const FootprintChecker fast(cm, robot);
  const FootprintChecker slow(cm, robot, {std::nullopt, false});
  // Poses over the arena (about [-2.8, 2.8] x [-2.6, 2.6]) and a margin around it.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> ux(-3.2, 3.2), uy(-3.0, 3.0), ua(-M_PI, M_PI);
  int compared = 0, collisions = 0;
  for (int k = 0; k < 3000; ++k) {
    const Pose p{ux(rng), uy(rng), ua(rng)};
    const RefAnswer want = referenceCollision(g, robot, p, true);
    if (want == RefAnswer::Ambiguous) continue;
    ++compared;
    collisions += want == RefAnswer::Collision;
    const bool got = fast.inCollision(p.x, p.y, p.yaw);
    ASSERT_EQ(got, want == RefAnswer::Collision) << p.x << " " << p.y << " " << p.yaw;
    ASSERT_EQ(slow.inCollision(p.x, p.y, p.yaw), got);
    if (k % 5 == 0) {
      const double wantDistance = ref::distance(g, ref::placed(robot, p.x, p.y, p.yaw), true, 1.0);
      ASSERT_NEAR(fast.clearance(p.x, p.y, p.yaw, 1.0), wantDistance, 2e-6) << p.x << " " << p.y << " " << p.yaw;
    }
  }
  EXPECT_GT(compared, 2950);
  EXPECT_GT(collisions, compared / 5);
  EXPECT_LT(collisions, compared * 4 / 5);
  const FootprintCheckerStats s = fast.stats();
  EXPECT_GT(s.fast_free + s.fast_collision + s.out_of_map, 0u);
  EXPECT_GT(s.fcl_collide, 0u);
}

}  // namespace
}  // namespace kinonav
