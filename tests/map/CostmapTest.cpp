// Costmap cell values against Nav2's inflation formula evaluated independently on brute-force
// distances; the soft cost F of eq. 15-16; the border ring; parameter checks.

#include "kinonav/common/InputError.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/map/MapIO.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace kinonav;

namespace {

RobotModel boxRobot(double halfLength, double halfWidth) {
  RobotModel r;
  r.name = "box";
  r.max_vel_x = r.acc_lim_x = 1.0;
  r.footprint = {{halfLength, halfWidth}, {-halfLength, halfWidth}, {-halfLength, -halfWidth}, {halfLength, -halfWidth}};
  return r;
}

/// Brute-force squared distance in cells to the nearest obstacle (the ring outside the map included).
long long bruteForceSquaredCells(const OccupancyGrid& g, bool unknownIsObstacle, int cx, int cy) {
  long long best = -1;
  auto consider = [&](int ox, int oy) {
    const long long dx = ox - cx, dy = oy - cy, d2 = dx * dx + dy * dy;
    if (best < 0 || d2 < best) best = d2;
  };
  for (int y = -1; y <= g.height(); ++y)
    for (int x = -1; x <= g.width(); ++x) {
      if (!g.inside(x, y)) {
        consider(x, y);
        continue;
      }
      const CellState s = g.at(x, y);
      if (s == CellState::Occupied || (s == CellState::Unknown && unknownIsObstacle)) consider(x, y);
    }
  return best;
}

/// Nav2's InflationLayer::computeCost on the exact distance, with our cut at l2.
int nav2Cost(const OccupancyGrid& g, const CostmapParams& p, double l1, int cx, int cy, long long d2) {
  const CellState s = g.at(cx, cy);
  if (s == CellState::Occupied) return 254;
  if (s == CellState::Unknown) return p.unknown_is_obstacle ? 254 : 255;
  const double d = std::sqrt(static_cast<double>(d2)) * g.resolution();
  const double tol = 1e-6 * g.resolution();
  if (d <= l1 + tol) return 253;
  if (d > p.inflation_radius + tol) return 0;
  return static_cast<int>(252.0 * std::exp(-p.cost_scaling_factor * (d - l1)));
}

/// Checks every (or \p samples random) cell; returns how many were in the inflated band 1..252.
int compareCosts(const OccupancyGrid& g, const RobotModel& robot, const CostmapParams& p, int samples,
                  std::mt19937& rng) {
  const Costmap cm(g, robot, p);
  const double l1 = p.inscribed_radius >= 0 ? p.inscribed_radius : robot.inscribedRadius();
  EXPECT_DOUBLE_EQ(cm.l1(), l1);
  const std::size_t cells = static_cast<std::size_t>(g.width()) * g.height();
  const bool all = samples <= 0;
  const std::size_t n = all ? cells : static_cast<std::size_t>(samples);
  int inflated = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t idx = all ? i : rng() % cells;
    const int cx = static_cast<int>(idx % g.width()), cy = static_cast<int>(idx / g.width());
    const long long d2 = bruteForceSquaredCells(g, p.unknown_is_obstacle, cx, cy);
    const int expected = nav2Cost(g, p, l1, cx, cy, d2);
    EXPECT_EQ(static_cast<int>(cm.cellCost(cx, cy)), expected) << g.source << " cell " << cx << "," << cy << " d2 " << d2;
    const Eigen::Vector2d c = g.cellCenter(cx, cy);
    EXPECT_EQ(cm.cost(c.x(), c.y()), cm.cellCost(cx, cy));
    if (expected > 0 && expected < 253) ++inflated;
  }
  return inflated;
}

}  // namespace

TEST(Costmap, Nav2ValuesOnRealMapsMatchBruteForce) {
  KINONAV_REQUIRE_SHARED_MAPS();
  const std::string root = kinonav::test::sharedMapsDir();
  std::mt19937 rng(11);
  const RobotModel robot = boxRobot(0.30, 0.20);
  CostmapParams p;  // l2 0.8, lambda_c 3
  int inflated = 0;
  for (const char* rel : {"ros/lse_arena.yaml", "ros/tb3_sandbox.yaml", "ros/depot.yaml"}) {
    SCOPED_TRACE(rel);
    const OccupancyGrid g = loadMap(root + "/" + rel);
    inflated += compareCosts(g, robot, p, std::string(rel) == "ros/lse_arena.yaml" ? 0 : 300, rng);
    CostmapParams q = p;
    q.unknown_is_obstacle = false;
    q.inflation_radius = 0.55;
    q.cost_scaling_factor = 10.0;
    inflated += compareCosts(g, robot, q, std::string(rel) == "ros/lse_arena.yaml" ? 0 : 300, rng);
  }
  EXPECT_GT(inflated, 200) << "the comparison hardly reached the inflated band";
}

TEST(Costmap, Nav2ValuesOnRandomGridsMatchBruteForce) {
  int inflated = 0;
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    const int W = 5 + static_cast<int>(rng() % 40), H = 5 + static_cast<int>(rng() % 40);
    OccupancyGrid g(W, H, std::vector<double>{0.05, 0.1, 0.025}[seed % 3], 0.0, 0.0);
    g.source = "random seed " + std::to_string(seed);
    for (int k = 0; k < W * H / 30; ++k) g.set(rng() % W, rng() % H, CellState::Occupied);
    for (int k = 0; k < W * H / 80; ++k) g.set(rng() % W, rng() % H, CellState::Unknown);
    CostmapParams p;
    p.inflation_radius = 0.2 + 0.05 * (seed % 9);
    p.cost_scaling_factor = 1.0 + seed % 7;
    p.unknown_is_obstacle = seed % 2 == 0;
    if (seed % 3 == 0) p.inscribed_radius = 0.05 * (seed % 4);
    inflated += compareCosts(g, boxRobot(0.15, 0.1), p, 0, rng);
  }
  EXPECT_GT(inflated, 2000) << "the comparison hardly reached the inflated band";
}

TEST(Costmap, BorderRingActsAsObstacle) {
  const OccupancyGrid empty(41, 21, 0.05, 10.0, -5.0);
  CostmapParams p;
  p.inflation_radius = 0.6;
  p.cost_scaling_factor = 5.0;
  const Costmap cm(empty, boxRobot(0.1, 0.1), p);
  // Edge cells are one cell from the ring: inscribed (0.05 <= l1 = 0.1); the middle row is 0.5 m
  // from the top and bottom ring: inflated; distance grows inwards from every side.
  EXPECT_EQ(cm.cellCost(0, 10), costs::kInscribed);
  EXPECT_EQ(cm.cellCost(40, 10), costs::kInscribed);
  EXPECT_EQ(cm.cellCost(20, 0), costs::kInscribed);
  EXPECT_EQ(cm.cellCost(20, 20), costs::kInscribed);
  EXPECT_NEAR(cm.distanceField().cellDistance(20, 10), 11 * 0.05, 1e-6);
  EXPECT_EQ(cm.cellCost(20, 10), static_cast<int>(252 * std::exp(-5.0 * (0.55 - 0.1))));
  // Outside the map: lethal, full soft cost, zero distance.
  EXPECT_EQ(cm.cost(9.99, 0.0), costs::kLethal);
  EXPECT_EQ(cm.cost(10.0 + 41 * 0.05, 0.0), costs::kLethal);
  EXPECT_EQ(cm.cellCost(-1, 3), costs::kLethal);
  EXPECT_FALSE(cm.isTraversable(9.99, 0.0));
  EXPECT_TRUE(cm.isTraversable(11.0, -4.5));
  EXPECT_DOUBLE_EQ(cm.softCost(9.99, 0.0), p.c_max);
  EXPECT_EQ(cm.distance(9.99, 0.0), 0.0);
}

TEST(Costmap, SoftCostFollowsEquations15And16) {
  OccupancyGrid g(60, 60, 0.05);
  g.set(30, 30, CellState::Occupied);
  CostmapParams p;
  p.inflation_radius = 0.9;
  p.cost_scaling_factor = 2.5;
  p.c_max = 3.0;
  p.inscribed_radius = 0.25;
  const Costmap cm(g, boxRobot(0.3, 0.2), p);
  EXPECT_DOUBLE_EQ(cm.l1(), 0.25);
  EXPECT_DOUBLE_EQ(cm.l2(), 0.9);
  for (double l = 0.0; l < 1.2; l += 0.0137) {
    double expected;  // eq. 15 with C(l) of eq. 16
    if (l >= 0.9) {
      expected = 0.0;
    } else if (l >= 0.25) {
      expected = 3.0 * std::exp(-2.5 * (l - 0.25));
    } else {
      expected = 3.0;
    }
    EXPECT_NEAR(cm.softCostAtDistance(l), expected, 1e-12) << l;
  }
  EXPECT_DOUBLE_EQ(cm.softCostAtDistance(0.25), 3.0);  // C(l1) = C_max: continuous at l1
  // softCost(x, y) is F of the interpolated distance.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.05, 2.95);
  for (int i = 0; i < 500; ++i) {
    const double x = u(rng), y = u(rng);
    EXPECT_DOUBLE_EQ(cm.softCost(x, y), cm.softCostAtDistance(cm.distance(x, y)));
    EXPECT_DOUBLE_EQ(cm.distance(x, y), cm.distanceField().interpolate(x, y));
  }
}

TEST(Costmap, RejectsBadParameters) {
  const OccupancyGrid g(5, 5, 0.1);
  const RobotModel r = boxRobot(0.1, 0.1);
  auto expectError = [&](CostmapParams p, const std::string& field) {
    try {
      Costmap cm(g, r, p);
      ADD_FAILURE() << field;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("'" + field + "'"), std::string::npos) << e.what();
    }
  };
  CostmapParams p;
  p.inflation_radius = -1;
  expectError(p, "inflation_radius");
  p = {};
  p.cost_scaling_factor = std::nan("");
  expectError(p, "cost_scaling_factor");
  p = {};
  p.c_max = 0.0;
  expectError(p, "c_max");
  p = {};
  p.inscribed_radius = INFINITY;
  expectError(p, "inscribed_radius");
}

TEST(Costmap, BuiltFromItsPredecessorEqualsAFreshBuild) {
  // Property test: cell values and distances of a costmap computed from the previous one around
  // the changed cells equal a fresh build of the changed grid, bit for bit, over random grids,
  // changes and parameters; several steps in a row.
  for (unsigned seed = 1; seed <= 60; ++seed) {
    std::mt19937 rng(seed);
    const int W = 5 + static_cast<int>(rng() % 80), H = 5 + static_cast<int>(rng() % 80);
    OccupancyGrid g(W, H, 0.05, 1.0, -0.5);
    for (int cy = 0; cy < H; ++cy)
      for (int cx = 0; cx < W; ++cx)
        if (rng() % 40 == 0) g.set(cx, cy, rng() % 4 == 0 ? CellState::Unknown : CellState::Occupied);
    CostmapParams params;
    params.inflation_radius = std::vector<double>{0.3, 0.8}[seed % 2];
    params.cost_scaling_factor = 3.0 + seed % 3;
    params.unknown_is_obstacle = (seed / 2) % 2 == 0;
    params.distance_horizon = params.inflation_radius + std::vector<double>{0.05, 0.5, 2.0}[seed % 3];
    const RobotModel robot = boxRobot(0.12, 0.08);
    auto costmap = std::make_shared<const Costmap>(g, robot, params);
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int step = 0; step < 3; ++step) {
      const OccupancyGrid before = g;
      const int x = static_cast<int>(rng() % W), y = static_cast<int>(rng() % H), r = static_cast<int>(rng() % 4);
      const CellState s = static_cast<CellState>(rng() % 3);
      for (int cy = std::max(0, y - r); cy <= std::min(H - 1, y + r); ++cy)
        for (int cx = std::max(0, x - r); cx <= std::min(W - 1, x + r); ++cx) g.set(cx, cy, s);
      const auto updated = std::make_shared<const Costmap>(*costmap, g, changedCellBoxes(before, g, 4));
      EXPECT_EQ(updated->baseId(), costmap->id());
      const Costmap fresh(g, robot, params);
      for (int cy = 0; cy < H; ++cy)
        for (int cx = 0; cx < W; ++cx) {
          ASSERT_EQ(updated->cellCost(cx, cy), fresh.cellCost(cx, cy)) << cx << "," << cy;
          ASSERT_EQ(updated->distanceField().cellDistance(cx, cy), fresh.distanceField().cellDistance(cx, cy));
        }
      costmap = updated;
    }
  }
}

TEST(Costmap, EdgeNoiseSequencesEqualAFreshBuild) {
  // Property test: the loop's case, obstacle edges flipping a few cells per scan (free <-> occupied,
  // free <-> unknown, unknown <-> occupied), thirty costmaps in a chain, each equal to a fresh build;
  // from the second on, most are computed in the storage of the costmap two steps back.
  for (unsigned seed = 1; seed <= 30; ++seed) {
    std::mt19937 rng(seed);
    const int W = 30 + static_cast<int>(rng() % 60), H = 30 + static_cast<int>(rng() % 60);
    OccupancyGrid g(W, H, 0.05, -2.0, 0.5);
    for (int k = 0; k < 5; ++k) {
      const int x = static_cast<int>(rng() % W), y = static_cast<int>(rng() % H), len = 3 + static_cast<int>(rng() % 25);
      for (int i = 0; i < len; ++i) g.set(std::min(W - 1, x + (k % 2 ? 0 : i)), std::min(H - 1, y + (k % 2 ? i : 0)), CellState::Occupied);
    }
    CostmapParams params;
    params.inflation_radius = std::vector<double>{0.3, 0.8}[seed % 2];
    params.unknown_is_obstacle = (seed / 2) % 2 == 0;
    params.distance_horizon = params.inflation_radius + std::vector<double>{0.05, 0.7}[(seed / 4) % 2];
    const RobotModel robot = boxRobot(0.12, 0.08);
    auto costmap = std::make_shared<Costmap>(g, robot, params);
    std::shared_ptr<Costmap> spare;
    SCOPED_TRACE("seed " + std::to_string(seed));
    for (int step = 0; step < 30; ++step) {
      const OccupancyGrid before = g;
      for (int k = 0, flips = 1 + static_cast<int>(rng() % 8), tries = 0; k < flips && tries < 2000; ++tries) {
        const int cx = static_cast<int>(rng() % W), cy = static_cast<int>(rng() % H);
        bool edge = false;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx)
            if (g.inside(cx + dx, cy + dy) && g.at(cx + dx, cy + dy) != g.at(cx, cy)) edge = true;
        if (!edge) continue;
        g.set(cx, cy, static_cast<CellState>((static_cast<int>(g.at(cx, cy)) + 1 + rng() % 2) % 3));
        ++k;
      }
      std::vector<CellBox> changed = changedCellBoxes(before, g, static_cast<int>(rng() % 6));
      const auto updated = spare && rng() % 4 != 0 ? std::make_shared<Costmap>(std::move(*spare), *costmap, g, std::move(changed))
                                                   : std::make_shared<Costmap>(*costmap, g, std::move(changed));
      const Costmap fresh(g, robot, params);
      for (int cy = 0; cy < H; ++cy)
        for (int cx = 0; cx < W; ++cx) {
          ASSERT_EQ(updated->cellCost(cx, cy), fresh.cellCost(cx, cy)) << "step " << step << ": " << cx << "," << cy;
          ASSERT_EQ(updated->distanceField().cellDistance(cx, cy), fresh.distanceField().cellDistance(cx, cy));
        }
      spare = costmap;
      costmap = updated;
    }
  }
}

TEST(Costmap, ReusesOnlyTheStorageOfTheCostmapItsPredecessorWasComputedFrom) {
  OccupancyGrid g(20, 20, 0.05);
  CostmapParams params;
  params.distance_horizon = 1.0;
  const RobotModel robot = boxRobot(0.12, 0.08);
  Costmap first(g, robot, params);
  g.set(3, 3, CellState::Occupied);
  const Costmap second(first, g, {CellBox{3, 3, 3, 3}});
  Costmap unrelated(g, robot, params);
  EXPECT_THROW(Costmap(std::move(unrelated), second, g, {}), std::invalid_argument);
}

TEST(Costmap, DistanceHorizonMustExceedTheInflationRadius) {
  OccupancyGrid g(10, 10, 0.1);
  CostmapParams p;
  p.inflation_radius = 0.8;
  p.distance_horizon = 0.8;
  EXPECT_THROW(Costmap(g, boxRobot(0.1, 0.1), p), InputError);
  p.distance_horizon = std::nan("");
  EXPECT_THROW(Costmap(g, boxRobot(0.1, 0.1), p), InputError);
  p.distance_horizon = 1.0;
  EXPECT_NO_THROW(Costmap(g, boxRobot(0.1, 0.1), p));
}
