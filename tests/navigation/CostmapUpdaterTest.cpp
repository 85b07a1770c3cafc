#include "kinonav/navigation/CostmapUpdater.h"

#include "kinonav/common/InputError.h"
#include "BoxRobot.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

using namespace kinonav;

namespace {
RobotModel smallRobot() {
  RobotModel r;
  r.name = "small";
  r.max_vel_x = r.acc_lim_x = r.max_vel_theta = r.acc_lim_theta = 1.0;
  r.footprint_radius = 0.1;
  return r;
}

/// Random obstacles (boxes) in a 6 m x 5 m grid; some cells Unknown.
OccupancyGrid randomGrid(std::mt19937& rng) {
  OccupancyGrid g(120, 100, 0.05, 1.0, -2.0);
  std::uniform_int_distribution<int> ux(0, 119), uy(0, 99), us(1, 6);
  for (int k = 0; k < 25; ++k) {
    const int x0 = ux(rng), y0 = uy(rng), w = us(rng), h = us(rng);
    const CellState s = k % 5 == 0 ? CellState::Unknown : CellState::Occupied;
    for (int y = y0; y < std::min(100, y0 + h); ++y)
      for (int x = x0; x < std::min(120, x0 + w); ++x) g.set(x, y, s);
  }
  return g;
}

/// The truth differs from the known map: one box added, one region removed, a mover.
SimWorld worldUnlikeItsMap(const OccupancyGrid& known) {
  SimWorld world(known, UnknownTruth::Free);
  world.addObstacle(Shape::box({3.0, 0.0}, 0.6, 0.4, 0.3));
  world.removeRegion(Shape::box({5.0, 1.5}, 1.0, 1.0));
  world.addMovingObstacle(MovingObstacle::constantVelocity("m", Shape::disc({0, 0}, 0.25), {2.0, 1.5}, {0.3, 0}));
  return world;
}

/// A random sensor position on a free cell of the true world (inside the 6 m x 5 m random grid).
Eigen::Vector2d freeScanOrigin(const SimWorld& world, std::mt19937& rng) {
  std::uniform_real_distribution<double> ux(1.2, 6.8), uy(-1.8, 2.8);
  Eigen::Vector2d o;
  int cx, cy;
  do {
    o = {ux(rng), uy(rng)};
    world.trueGrid().worldToCell(o.x(), o.y(), cx, cy);
  } while (world.trueGrid().at(cx, cy) != CellState::Free);
  return o;
}

LidarParams shortLidar() {
  LidarParams lp;
  lp.beams = 180;
  lp.range_max = 4.0;
  return lp;
}

/// Brute force: every cell whose square the segment crosses with positive length.
std::set<std::pair<int, int>> cellsOnSegment(const OccupancyGrid& g, const Eigen::Vector2d& a,
                                             const Eigen::Vector2d& b) {
  std::set<std::pair<int, int>> out;
  const double len = (b - a).norm();
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) {
      const Eigen::Vector2d lo(g.originX() + cx * g.resolution(), g.originY() + cy * g.resolution());
      double t0, t1;
      if (geometry::clipSegmentToBox(a, b, lo, lo + Eigen::Vector2d::Constant(g.resolution()), t0, t1) &&
          (t1 - t0) * len > 1e-9)
        out.insert({cx, cy});
    }
  int cx, cy;
  if (g.worldToCell(a.x(), a.y(), cx, cy)) out.insert({cx, cy});  // the start cell always counts
  return out;
}
}  // namespace

TEST(CostmapUpdater, SegmentTraversalMatchesBruteForce) {
  std::mt19937 rng(1);
  OccupancyGrid g(40, 30, 0.1, -1.0, 0.5);
  std::uniform_real_distribution<double> ux(-0.9, 2.9), uy(0.6, 3.4);
  for (int trial = 0; trial < 300; ++trial) {
    const Eigen::Vector2d a(ux(rng), uy(rng)), b(ux(rng), uy(rng));
    std::set<std::pair<int, int>> visited;
    CostmapUpdater::forEachCellOnSegment(g, a, b, [&](int x, int y) { visited.insert({x, y}); });
    EXPECT_EQ(visited, cellsOnSegment(g, a, b)) << "trial " << trial;
  }
}

TEST(CostmapUpdater, ScansMatchBruteForceBelief) {
  std::mt19937 rng(9);
  for (int trial = 0; trial < 6; ++trial) {
    const OccupancyGrid known = randomGrid(rng);
    SimWorld world = worldUnlikeItsMap(known);
    LidarSensor lidar(shortLidar());
    CostmapUpdaterParams params;
    params.prediction_time = 0.0;  // the brute force below marks where movers are, not where they go
    CostmapUpdater updater(known, smallRobot(), params);
    OccupancyGrid expected = known;
    for (int scanIndex = 0; scanIndex < 4; ++scanIndex) {
      const Eigen::Vector2d o = freeScanOrigin(world, rng);
      const LaserScan scan = lidar.scan(world, o.x(), o.y(), 0.1 * scanIndex, scanIndex * 0.5);
      updater.integrate(scan);
      // Brute force of the same rule: clear crossed cells up to half a cell before each return
      // (the whole beam when nothing returned), then mark the cell half a cell past a static return.
      const double half = 0.5 * known.resolution();
      for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        const double reach = scan.source[i] == LaserScan::kNoReturn ? scan.ranges[i] : scan.ranges[i] - half;
        if (reach <= 0.0) continue;
        for (const auto& [x, y] : cellsOnSegment(known, o, o + reach * scan.beamDirection(i)))
          expected.set(x, y, CellState::Free);
      }
      std::set<std::pair<int, int>> movingExpected;
      for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
        if (scan.source[i] == LaserScan::kNoReturn) continue;
        const Eigen::Vector2d p = o + (scan.ranges[i] + half) * scan.beamDirection(i);
        int cx, cy;
        if (!known.worldToCell(p.x(), p.y(), cx, cy)) continue;
        if (scan.source[i] == LaserScan::kStatic) expected.set(cx, cy, CellState::Occupied);
        else movingExpected.insert({cx, cy});
      }
      ASSERT_EQ(updater.persistent().cells(), expected.cells()) << "trial " << trial << " scan " << scanIndex;
      const auto& mc = updater.movingCells();
      const std::set<std::pair<int, int>> movingGot(mc.begin(), mc.end());
      EXPECT_EQ(movingGot, movingExpected);
      // Every cell the updater marked occupied is occupied in the truth, or a moving obstacle cell.
      const OccupancyGrid belief = updater.belief();
      for (const auto& [x, y] : movingExpected) EXPECT_EQ(belief.at(x, y), CellState::Occupied);
    }
  }
}

TEST(CostmapUpdater, EachRebuildEqualsAFreshCostmapOfTheBelief) {
  // The updater computes every costmap from the previous one around the cells the scans changed:
  // each must equal a costmap built from scratch from the same belief.
  std::mt19937 rng(17);
  const OccupancyGrid known = randomGrid(rng);
  SimWorld world = worldUnlikeItsMap(known);
  LidarSensor lidar(shortLidar());
  CostmapUpdaterParams params;
  params.distance_horizon = 1.5;
  CostmapUpdater updater(known, smallRobot(), params);
  CostmapParams fresh = params.costmap;
  fresh.distance_horizon = params.distance_horizon;
  std::uint64_t previous = updater.costmap()->id();
  for (int scanIndex = 0; scanIndex < 12; ++scanIndex) {
    const Eigen::Vector2d o = freeScanOrigin(world, rng);
    updater.integrate(lidar.scan(world, o.x(), o.y(), 0.1 * scanIndex, scanIndex * 0.2));
    const auto costmap = updater.costmap();
    if (costmap->id() == previous) continue;  // nothing changed
    EXPECT_EQ(costmap->baseId(), previous);
    previous = costmap->id();
    const Costmap expected(updater.belief(), smallRobot(), fresh);
    for (int y = 0; y < known.height(); ++y)
      for (int x = 0; x < known.width(); ++x) {
        ASSERT_EQ(costmap->cellCost(x, y), expected.cellCost(x, y)) << "scan " << scanIndex << " cell " << x << "," << y;
        ASSERT_EQ(costmap->distanceField().cellDistance(x, y), expected.distanceField().cellDistance(x, y));
      }
  }
}

namespace {
/// True when \p grid has an occupied cell within one cell of \p p.
bool occupiedNear(const OccupancyGrid& grid, const Eigen::Vector2d& p) {
  int cx, cy;
  grid.worldToCell(p.x(), p.y(), cx, cy);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (grid.inside(cx + dx, cy + dy) && grid.at(cx + dx, cy + dy) == CellState::Occupied) return true;
  return false;
}

/// The point of a disc (centre c, radius r) facing the sensor at o.
Eigen::Vector2d facingPoint(const Eigen::Vector2d& o, const Eigen::Vector2d& c, double r) {
  return o + ((c - o).norm() - r) * (c - o).normalized();
}
}  // namespace

TEST(CostmapUpdater, RevealsUnexpectedObstacleAndForgetsMovingOne) {
  OccupancyGrid known(100, 100, 0.05);
  SimWorld world(known);
  world.addObstacle(Shape::box({3.5, 2.5}, 0.3, 1.0));  // unknown to the robot: x in [3.35, 3.65]
  world.addMovingObstacle(
      MovingObstacle::bouncing("walker", Shape::disc({0, 0}, 0.2), {{1.5, 4.0}, {1.5, 1.0}}, 1.0));
  LidarSensor lidar;
  CostmapUpdater updater(known, smallRobot());
  EXPECT_LT(updater.costmap()->cost(3.375, 2.5), costs::kInscribed);
  const Eigen::Vector2d o(1.0, 2.5);
  // t = 0: the walker is at (1.5, 4.0).
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 0.0));
  const auto c0 = updater.costmap();
  EXPECT_EQ(c0->cost(3.375, 2.5), costs::kLethal);  // the face the lidar sees
  const Eigen::Vector2d oldFace = facingPoint(o, {1.5, 4.0}, 0.2);
  EXPECT_TRUE(occupiedNear(updater.belief(), oldFace));
  EXPECT_FALSE(occupiedNear(updater.persistent(), oldFace));  // never in the persistent layer
  const std::size_t rebuilds = updater.rebuilds();
  updater.costmap();
  EXPECT_EQ(updater.rebuilds(), rebuilds);  // no scan, no rebuild
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 0.0));
  updater.costmap();
  EXPECT_EQ(updater.rebuilds(), rebuilds);  // the same scan again changes nothing: no rebuild
  // t = 2 s: the walker is at (1.5, 2.0); its old cells are no longer marked.
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 2.0));
  const auto c1 = updater.costmap();
  EXPECT_FALSE(occupiedNear(updater.belief(), oldFace));
  EXPECT_LT(c1->cost(oldFace.x(), oldFace.y()), costs::kInscribed);
  EXPECT_TRUE(occupiedNear(updater.belief(), facingPoint(o, {1.5, 2.0}, 0.2)));
  EXPECT_EQ(c1->cost(3.375, 2.5), costs::kLethal);  // the static obstacle persists
}

TEST(CostmapUpdater, ClearsRemovedRegionsAndRevealsUnknownCells) {
  OccupancyGrid known(100, 60, 0.05);
  test::occupyCells(known, 60, 20, 70, 40);  // a pillar that was removed
  for (int y = 0; y < 60; ++y)
    for (int x = 80; x < 100; ++x) known.set(x, y, CellState::Unknown);  // unexplored strip, truly free
  SimWorld world(known, UnknownTruth::Free);
  world.removeRegion(Shape::box({3.25, 1.5}, 0.5, 1.0));
  LidarParams lp;
  lp.range_max = 3.3;
  LidarSensor lidar(lp);
  CostmapUpdater updater(known, smallRobot());
  EXPECT_EQ(updater.costmap()->cost(4.2, 1.5), costs::kLethal);  // unknown is lethal by default
  updater.integrate(lidar.scan(world, 1.0, 1.5, 0.0, 0.0));
  EXPECT_EQ(updater.persistent().at(65, 30), CellState::Free);  // the removed pillar is cleared
  int cx, cy;
  known.worldToCell(4.2, 1.5, cx, cy);
  EXPECT_EQ(updater.persistent().at(cx, cy), CellState::Free);     // revealed within range
  EXPECT_EQ(updater.persistent().at(99, 59), CellState::Unknown);  // out of range: still unknown
  EXPECT_LT(updater.costmap()->cost(3.9, 1.5), costs::kInscribed);  // 0.4 m from the unknown edge
  // Unknown counts as free-but-unknown when asked.
  CostmapUpdaterParams p;
  p.costmap.unknown_is_obstacle = false;
  CostmapUpdater optimistic(known, smallRobot(), p);
  EXPECT_EQ(optimistic.costmap()->cost(4.2, 1.5), costs::kUnknown);
}

TEST(CostmapUpdater, FootprintClearingFreesExactlyTheCoveredCellsAndTheStart) {
  std::mt19937 rng(12);
  for (int trial = 0; trial < 30; ++trial) {
    OccupancyGrid known = randomGrid(rng);
    std::uniform_real_distribution<double> ux(1.5, 6.5), uy(-1.5, 2.5), ua(-M_PI, M_PI);
    const Eigen::Vector2d c(ux(rng), uy(rng));
    const auto fp = Shape::box(c, 0.6, 0.4, ua(rng)).vertices();
    RobotModel robot = smallRobot();
    robot.footprint = test::boxFootprint();
    robot.footprint_radius = 0.0;
    CostmapUpdater updater(known, robot);
    updater.clearFootprint(fp);
    for (int cy = 0; cy < known.height(); ++cy)
      for (int cx = 0; cx < known.width(); ++cx) {
        const Eigen::Vector2d lo(known.originX() + cx * 0.05, known.originY() + cy * 0.05);
        const bool covered = geometry::polygonBoxDistance(fp, lo, lo + Eigen::Vector2d::Constant(0.05)) <= 0.0;
        EXPECT_EQ(updater.persistent().at(cx, cy), covered ? CellState::Free : known.at(cx, cy)) << cx << "," << cy;
      }
    // The inscribed disc lies inside the footprint: the centre is never on an inscribed cell now.
    EXPECT_LT(updater.costmap()->cost(c.x(), c.y()), costs::kInscribed) << "trial " << trial;
  }
}

TEST(CostmapUpdater, MovingObstaclesAreMarkedWhereTheyAreGoing) {
  OccupancyGrid known(200, 100, 0.05);
  SimWorld world(known);
  world.addMovingObstacle(MovingObstacle::constantVelocity("m", Shape::disc({0, 0}, 0.25), {3.0, 2.5}, {0.5, 0.0}));
  LidarSensor lidar;
  CostmapUpdaterParams params;
  params.prediction_time = 1.0;
  CostmapUpdater updater(known, smallRobot(), params);
  const Eigen::Vector2d o(3.0, 0.5);            // the disc passes 2 m above the sensor, moving +x
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 0.0));
  Eigen::Vector2d v;
  EXPECT_FALSE(updater.movingVelocity(0, v));  // one sighting: no velocity yet
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 0.2));
  updater.integrate(lidar.scan(world, o.x(), o.y(), 0.0, 0.4));
  ASSERT_TRUE(updater.movingVelocity(0, v));
  EXPECT_NEAR(v.x(), 0.5, 0.1);
  EXPECT_NEAR(v.y(), 0.0, 0.05);
  // At t = 0.4 s the disc is at (3.2, 2.5): its visible face near (3.2, 2.25); 1 s of motion ahead
  // is marked, nothing behind it.
  const OccupancyGrid b = updater.belief();
  auto occupiedAt = [&](double x, double y) {
    int cx, cy;
    b.worldToCell(x, y, cx, cy);
    return b.at(cx, cy) == CellState::Occupied;
  };
  EXPECT_TRUE(occupiedAt(3.2 + 0.4, 2.25 + 0.03));
  EXPECT_FALSE(occupiedAt(3.2 - 0.45, 2.25 + 0.03));
  int ahead = 0;
  for (const auto& [cx, cy] : updater.movingCells()) ahead += known.cellCenter(cx, cy).x() > 3.2 + 0.55;
  EXPECT_GT(ahead, 0);
  for (const auto& [cx, cy] : updater.movingCells()) EXPECT_LT(known.cellCenter(cx, cy).x(), 3.2 + 0.25 + 0.5 + 0.15);
}

TEST(CostmapUpdater, MoversCarryTheTrailTheyWereSeenWalking) {
  // A walker bouncing between (2, 3) and (6, 3) at 0.4 m/s (10 s a leg), seen from (4, 1) every
  // 0.1 s for 14 s: out to x = 6 and back to x = 4.4. Its trail must cover what it walked (within
  // the tolerance and the disc fit's noise), no more, with its speed; it is kept trail_time only.
  OccupancyGrid known(200, 100, 0.05);
  SimWorld world(known);
  world.addMovingObstacle(MovingObstacle::bouncing("w", Shape::disc({0, 0}, 0.3), {{2.0, 3.0}, {6.0, 3.0}}, 0.4));
  LidarSensor lidar;
  CostmapUpdaterParams params;
  params.trail_time = 20.0;
  CostmapUpdater updater(known, smallRobot(), params);
  for (int k = 0; k <= 140; ++k) updater.integrate(lidar.scan(world, 4.0, 1.0, 0.0, 0.1 * k));
  const auto obstacles = updater.predictedObstacles();
  ASSERT_EQ(obstacles.size(), 1u);
  const PredictedObstacle& o = obstacles.front();
  ASSERT_GE(o.trail.size(), 2u);
  EXPECT_LT(o.trail.size(), 20u) << "a straight walk should simplify to a few points";
  EXPECT_EQ(o.trail.back(), o.position);
  EXPECT_DOUBLE_EQ(o.trail_tolerance, params.trail_tolerance);
  EXPECT_NEAR(o.trail_speed, 0.4, 0.06);
  double xMin = 1e9, xMax = -1e9;
  for (const auto& p : o.trail) {
    xMin = std::min(xMin, p.x());
    xMax = std::max(xMax, p.x());
    EXPECT_NEAR(p.y(), 3.0, 0.1);
  }
  EXPECT_NEAR(xMin, 2.0, 0.1);  // where it was first seen (t = 0)
  EXPECT_NEAR(xMax, 6.0, 0.1);  // the turn at its track's end is kept
  EXPECT_NEAR(o.position.x(), 6.0 - 0.4 * 4.0, 0.1);
  // 20 s later (still walking) the first leg has left the window: the trail starts after t = 14 s.
  for (int k = 141; k <= 340; ++k) updater.integrate(lidar.scan(world, 4.0, 1.0, 0.0, 0.1 * k));
  const PredictedObstacle later = updater.predictedObstacles().front();
  const Eigen::Vector2d at14 = world.movingObstacles().front().positionAt(14.0);
  EXPECT_NEAR(later.trail.front().x(), at14.x(), 0.15);
  // No trails when trail_time is 0; bad values are refused naming the field.
  params.trail_time = 0.0;
  CostmapUpdater none(known, smallRobot(), params);
  for (int k = 0; k <= 20; ++k) none.integrate(lidar.scan(world, 4.0, 1.0, 0.0, 0.1 * k));
  EXPECT_TRUE(none.predictedObstacles().front().trail.empty());
  params.trail_time = -1.0;
  try {
    CostmapUpdater bad(known, smallRobot(), params);
    FAIL() << "accepted trail_time = -1";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trail_time"), std::string::npos) << e.what();
  }
}

// willow_corridor_walker's failed replans: a walker 9-10 m away gives the lidar two to four
// returns whose centroid jitters by centimetres from scan to scan; swept along the two-scan
// velocity (up to 60 degrees off), its marks crossed the corridor. Swept along the disc centre's
// velocity over the window they stay on the walker's lane.
TEST(CostmapUpdater, DistantWalkersMarksStayOnItsLane) {
  const double lane = 2.4, radius = 0.25, speed = 0.4;
  int worst = 0;
  double worstOffset = 0.0;
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    OccupancyGrid known(320, 80, 0.05);  // 16 m x 4 m, empty
    SimWorld world(known);
    world.addMovingObstacle(
        MovingObstacle::constantVelocity("walker", Shape::disc({0, 0}, radius), {2.0, lane}, {speed, 0.0}));
    LidarParams lp;
    lp.noise_std = 0.01;
    LidarSensor lidar(lp, seed);
    CostmapUpdater updater(known, smallRobot(), CostmapUpdaterParams{});
    // The robot walks towards the walker at 0.74 m/s, 0.2 m beside its lane (as in the scenario):
    // 3 s at 10 Hz, from 10.5 m to 7.1 m apart.
    for (int k = 0; k <= 30; ++k) {
      const double t = 0.1 * k;
      updater.integrate(lidar.scan(world, 12.5 - 0.74 * t, 2.2, M_PI + 0.05, t));
      if (t < 1.0) continue;  // the window's velocity needs a second of sightings
      for (const auto& [cx, cy] : updater.movingCells()) {
        const double offset = std::fabs(known.cellCenter(cx, cy).y() - lane);
        if (offset > worstOffset) worstOffset = offset, worst = k;
      }
    }
  }
  // The disc's own half-width, the mark depth and a cell: 0.25 + 0.025 + 0.05, plus 0.1 m of
  // sideways sweep (0.1 m/s of velocity error over the 1 s prediction).
  EXPECT_LE(worstOffset, radius + 0.075 + 0.1) << "scan " << worst;
}
