// OMPL validity checkers: the 4-D double-integrator checker against its definition on random
// states, the SE(2) checker against the footprint checker, bad spaces rejected, threads.

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/SE2ValidityChecker.h"

#include "CollisionReference.h"

#include "BoxRobot.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <random>
#include <thread>

namespace kinonav {
namespace {

namespace ob = ompl::base;

// 6 m x 5 m at 0.05 m with a few blocks.
OccupancyGrid makeGrid() {
  OccupancyGrid g(120, 100, 0.05, -1.0, -1.0);
  auto block = [&](int x0, int y0, int x1, int y1) {
    test::occupyCells(g, x0, y0, x1, y1);
  };
  block(30, 30, 40, 70);
  block(70, 10, 90, 25);
  block(80, 60, 85, 95);
  return g;
}

DoubleIntegratorValidityOptions validityOptions(std::uint8_t threshold, double maxSpeed, StartEscape escape = {}) {
  DoubleIntegratorValidityOptions o;
  o.cost_threshold = threshold;
  o.max_speed = maxSpeed;
  o.escape = escape;
  return o;
}

/// Bounds of dimension \p n whose position (the first two coordinates) is \p g's extent.
ob::RealVectorBounds mapBounds(const OccupancyGrid& g, unsigned int n) {
  ob::RealVectorBounds b(n);
  b.setLow(0, g.originX());
  b.setHigh(0, g.originX() + g.widthMeters());
  b.setLow(1, g.originY());
  b.setHigh(1, g.originY() + g.heightMeters());
  return b;
}

ob::SpaceInformationPtr doubleIntegratorSpace(const OccupancyGrid& g, double vmaxX, double vmaxY) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds b = mapBounds(g, 4);
  b.setLow(2, -0.2);
  b.setHigh(2, vmaxX);
  b.setLow(3, -vmaxY);
  b.setHigh(3, vmaxY);
  space->setBounds(b);
  return std::make_shared<ob::SpaceInformation>(space);
}

TEST(DoubleIntegratorValidityCheckerTest, MatchesItsDefinitionOnRandomStates) {
  const OccupancyGrid g = makeGrid();
  auto costmap = std::make_shared<const Costmap>(g, test::boxRobot());
  auto si = doubleIntegratorSpace(g, 0.75, 0.3);
  const DoubleIntegratorValidityChecker inscribed(si, costmap);
  const DoubleIntegratorValidityChecker lethal(si, costmap, validityOptions(costs::kLethal, 0.0));
  const DoubleIntegratorValidityChecker speed(si, costmap, validityOptions(costs::kInscribed, 0.5));
  // A start's escape (StartEscape): below 253 within 0.8 m of (2, 1.5), below 100 elsewhere.
  StartEscape escape;
  escape.x = 2.0, escape.y = 1.5, escape.radius = 0.8, escape.cost_threshold = costs::kInscribed;
  const DoubleIntegratorValidityChecker escaping(si, costmap, validityOptions(100, 0.0, escape));
  int escapedOnly = 0;
  EXPECT_EQ(inscribed.getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::APPROXIMATE);

  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ux(-1.3, 5.3), uy(-1.3, 4.3), uvx(-0.4, 0.9), uvy(-0.5, 0.5);
  ob::ScopedState<ob::RealVectorStateSpace> s(si);
  int valid = 0, inscribedOnly = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = ux(rng), y = uy(rng), vx = uvx(rng), vy = uvy(rng);
    s[0] = x, s[1] = y, s[2] = vx, s[3] = vy;
    const bool inBounds = x >= -1.0 && x <= 5.0 && y >= -1.0 && y <= 4.0 && vx >= -0.2 && vx <= 0.75 && vy >= -0.3 &&
                          vy <= 0.3;
    const std::uint8_t cost = costmap->cost(x, y);
    ASSERT_EQ(inscribed.isValid(s.get()), inBounds && cost < 253) << x << " " << y << " cost " << int(cost);
    ASSERT_EQ(lethal.isValid(s.get()), inBounds && cost < 254);
    ASSERT_EQ(speed.isValid(s.get()), inBounds && cost < 253 && std::hypot(vx, vy) <= 0.5);
    const bool near = std::hypot(x - 2.0, y - 1.5) <= 0.8;
    ASSERT_EQ(escaping.isValid(s.get()), inBounds && cost < (near ? 253 : 100)) << x << " " << y;
    escapedOnly += inBounds && near && cost >= 100 && cost < 253;
    double dist = -1.0;
    ASSERT_EQ(inscribed.isValid(s.get(), dist), inscribed.isValid(s.get()));
    ASSERT_DOUBLE_EQ(dist, costmap->distance(x, y));
    ASSERT_DOUBLE_EQ(inscribed.clearance(s.get()), costmap->distance(x, y));
    valid += inscribed.isValid(s.get());
    inscribedOnly += cost == costs::kInscribed && inBounds;
  }
  EXPECT_GT(valid, 2000);          // both answers occur
  EXPECT_LT(valid, 18000);
  EXPECT_GT(inscribedOnly, 100);   // the threshold matters on this map
  EXPECT_GT(escapedOnly, 50);      // and so does the escape
}

TEST(DoubleIntegratorValidityCheckerTest, EveryPointInsideTheClearRadiusIsValid) {
  // Brute force: points on rings up to the clear radius (and its boundary) all have cost below the
  // threshold and lie in the map; the radius is not trivially 0 in open space; and it is 0 where
  // the checker cannot tell (threshold 200, unknown cells free).
  const OccupancyGrid g = makeGrid();
  auto costmap = std::make_shared<const Costmap>(g, test::boxRobot());
  CostmapParams unknownFree;
  unknownFree.unknown_is_obstacle = false;
  auto costmapUnknownFree = std::make_shared<const Costmap>(g, test::boxRobot(), unknownFree);
  auto si = doubleIntegratorSpace(g, 0.75, 0.3);
  const DoubleIntegratorValidityChecker inscribed(si, costmap);
  const DoubleIntegratorValidityChecker lethal(si, costmap, validityOptions(costs::kLethal, 0.0));
  const DoubleIntegratorValidityChecker other(si, costmap, validityOptions(200, 0.0));
  const DoubleIntegratorValidityChecker unknownIsFree(si, costmapUnknownFree);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ux(-1.2, 5.2), uy(-1.2, 4.2), angle(0.0, 2.0 * M_PI), unit(0.0, 1.0);
  int positive = 0, tight = 0;
  for (int k = 0; k < 4000; ++k) {
    const double x = ux(rng), y = uy(rng);
    for (const auto* checker : {&inscribed, &lethal}) {
      const double r = checker->clearRadius(x, y);
      ASSERT_GE(r, 0.0);
      if (r == 0.0) continue;
      ++positive;
      for (int j = 0; j < 64; ++j) {
        const double a = angle(rng), rho = j < 16 ? r : r * std::sqrt(unit(rng));
        const double px = x + rho * std::cos(a), py = y + rho * std::sin(a);
        ASSERT_TRUE(g.containsPoint(px, py)) << px << " " << py;
        ASSERT_LT(costmap->cost(px, py), checker->options().cost_threshold)
            << "(" << px << ", " << py << ") at " << rho << " of (" << x << ", " << y << "), r = " << r;
      }
      // Conservative by at most the documented margins (sqrt(2) cells and the cell's own offset).
      const double exactish = checker == &inscribed ? costmap->distance(x, y) - costmap->l1() : costmap->distance(x, y);
      if (r > exactish - 0.2) ++tight;
    }
    EXPECT_EQ(other.clearRadius(x, y), 0.0);
    EXPECT_EQ(unknownIsFree.clearRadius(x, y), 0.0);
  }
  EXPECT_GT(positive, 3000);
  EXPECT_GT(tight, positive * 9 / 10);
}

ob::SpaceInformationPtr omniSpace(const OccupancyGrid& g) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(6);
  ob::RealVectorBounds b = mapBounds(g, 6);
  b.setLow(2, -M_PI);
  b.setHigh(2, M_PI);
  for (int i = 3; i < 6; ++i) b.setLow(i, -1.0), b.setHigh(i, 1.0);
  space->setBounds(b);
  return std::make_shared<ob::SpaceInformation>(space);
}

TEST(DoubleIntegratorValidityCheckerTest, OmniStatesHoldTheFootprintAtTheirYawOutsideTheEscape) {
  // The oriented footprint constraint (the navigator's hard_constraint "footprint"): valid = the
  // centre below 253 and the footprint at the state's yaw clear (the exact FCL check), except in
  // the escape disc; and the clear radius vouches for every centre and yaw within it.
  const OccupancyGrid g = makeGrid();
  const RobotModel robot = test::boxRobot();
  auto costmap = std::make_shared<const Costmap>(g, robot);
  auto footprint = std::make_shared<const FootprintChecker>(*costmap, robot);
  auto si = omniSpace(g);
  StartEscape escape;
  escape.x = 2.0, escape.y = 1.5, escape.radius = 0.8, escape.cost_threshold = costs::kInscribed;
  DoubleIntegratorValidityOptions options = validityOptions(costs::kInscribed, 0.0, escape);
  options.footprint = footprint;
  const DoubleIntegratorValidityChecker checker(si, costmap, options);
  EXPECT_FALSE(checker.problemContext().centre_on_costmap);
  std::mt19937 rng(29);
  std::uniform_real_distribution<double> ux(-1.0, 5.0), uy(-1.0, 4.0), uyaw(-M_PI, M_PI), angle(0.0, 2.0 * M_PI),
      unit(0.0, 1.0);
  ob::ScopedState<ob::RealVectorStateSpace> s(si);
  int valid = 0, notAtEveryHeading = 0, escaped = 0, vouched = 0;
  for (int k = 0; k < 20000; ++k) {
    const double x = ux(rng), y = uy(rng), yaw = uyaw(rng);
    s[0] = x, s[1] = y, s[2] = yaw, s[3] = s[4] = s[5] = 0.0;
    const bool near = std::hypot(x - 2.0, y - 1.5) <= 0.8;
    const bool centre = costmap->cost(x, y) < costs::kInscribed;
    ASSERT_EQ(checker.isValid(s.get()), centre && (near || !footprint->inCollision(x, y, yaw))) << x << " " << y;
    valid += checker.isValid(s.get());
    escaped += centre && near && footprint->inCollision(x, y, yaw);
    if (!near && checker.isValid(s.get()) && footprint->inCollision(x, y, yaw + M_PI / 2)) ++notAtEveryHeading;
    const double r = checker.clearRadius(x, y);
    if (r <= 0.0) continue;
    ++vouched;
    for (int j = 0; j < 16; ++j) {
      const double a = angle(rng), rho = j < 4 ? r : r * std::sqrt(unit(rng));
      const double px = x + rho * std::cos(a), py = y + rho * std::sin(a);
      s[0] = px, s[1] = py, s[2] = uyaw(rng);
      ASSERT_TRUE(checker.isValid(s.get())) << "(" << px << ", " << py << ") at " << rho << " of (" << x << ", " << y
                                            << "), r = " << r;
    }
  }
  EXPECT_GT(valid, 2000);
  EXPECT_GT(notAtEveryHeading, 100);  // the yaw matters: poses the circumscribed disc would forbid
  EXPECT_GT(escaped, 20);
  EXPECT_GT(vouched, 5000);
  // Only omni states have a yaw.
  EXPECT_THROW(DoubleIntegratorValidityChecker(doubleIntegratorSpace(g, 0.75, 0.3), costmap, options),
               std::invalid_argument);
}

TEST(DoubleIntegratorValidityCheckerTest, CentreSegmentsAreValidExactlyWhenTheirWidenedCellsAre) {
  // Brute force on random short segments near the blocks (and a few long ones), widened by 0 to 2 mm:
  // accepted -> every point of the widened segment (1 mm along, a 5 x 5 grid across) is below the
  // threshold at its position (the escape's inside its disc); rejected -> some cell within the
  // widening (+ 0.1 mm) of the segment is at or above the threshold. Both outcomes often enough.
  const OccupancyGrid g = makeGrid();
  auto costmap = std::make_shared<const Costmap>(g, test::boxRobot());
  auto si = doubleIntegratorSpace(g, 0.75, 0.3);
  StartEscape escape;
  escape.x = 0.45, escape.y = 0.4, escape.radius = 0.3, escape.cost_threshold = costs::kLethal;
  const DoubleIntegratorValidityChecker plain(si, costmap);
  const DoubleIntegratorValidityChecker escaping(si, costmap, validityOptions(costs::kInscribed, 0.0, escape));
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> ux(0.0, 4.0), uy(-0.5, 4.0), angle(0.0, 2.0 * M_PI), unit(0.0, 1.0);
  int accepted = 0, rejected = 0, acceptedInscribed = 0;
  for (int k = 0; k < 6000; ++k) {
    const bool nearEscape = k % 4 == 0;
    const double x0 = nearEscape ? 0.45 + 0.4 * (unit(rng) - 0.5) : ux(rng);
    const double y0 = nearEscape ? 0.4 + 0.4 * (unit(rng) - 0.5) : uy(rng);
    const double length = k % 10 == 0 ? 0.5 * unit(rng) : 0.06 * unit(rng), a = angle(rng);
    const double x1 = x0 + length * std::cos(a), y1 = y0 + length * std::sin(a);
    const double margin = k % 3 == 0 ? 0.0 : 0.002 * unit(rng);
    for (const auto* checker : {&plain, &escaping}) {
      const bool valid = checker->centreSegmentValid(x0, y0, x1, y1, margin);
      const int along = std::max(1, static_cast<int>(std::ceil(length / 0.001)));
      if (valid) {
        ++accepted;
        bool inscribed = false;
        for (int i = 0; i <= along; ++i)
          for (int jx = -2; jx <= 2; ++jx)
            for (int jy = -2; jy <= 2; ++jy) {
              const double px = x0 + (x1 - x0) * i / along + margin * jx / 2.0;
              const double py = y0 + (y1 - y0) * i / along + margin * jy / 2.0;
              const std::uint8_t threshold = checker->options().escape.thresholdAt(px, py, costs::kInscribed);
              inscribed = inscribed || costmap->cost(px, py) >= costs::kInscribed;
              ASSERT_LT(costmap->cost(px, py), threshold)
                  << "(" << px << ", " << py << ") on (" << x0 << ", " << y0 << ")-(" << x1 << ", " << y1
                  << ") widened by " << margin;
            }
        acceptedInscribed += inscribed;
        continue;
      }
      ++rejected;
      bool near = false;  // a cell at or above the threshold within margin (per axis) of the segment
      for (int i = 0; i <= 10 * along && !near; ++i) {
        const double px = x0 + (x1 - x0) * i / (10 * along), py = y0 + (y1 - y0) * i / (10 * along);
        const double reach = margin + 1e-4;
        for (double qx : {px - reach, px, px + reach})
          for (double qy : {py - reach, py, py + reach}) near = near || costmap->cost(qx, qy) >= costs::kInscribed;
      }
      ASSERT_TRUE(near) << "(" << x0 << ", " << y0 << ")-(" << x1 << ", " << y1 << ") widened by " << margin;
    }
  }
  EXPECT_GT(accepted, 3000);
  EXPECT_GT(rejected, 1000);
  EXPECT_GT(acceptedInscribed, 20);  // the escape's threshold is used
  // A widening of half a cell or more: cannot tell.
  EXPECT_FALSE(plain.centreSegmentValid(2.0, 3.5, 2.01, 3.5, 0.025));
}

TEST(DoubleIntegratorValidityCheckerTest, InscribedCentresCollideAtEveryHeading) {
  // Why 253 is the default: a centre on an inscribed cell collides whatever the yaw.
  const OccupancyGrid g = makeGrid();
  const RobotModel robot = test::boxRobot();
  const Costmap costmap(g, robot);
  const FootprintChecker footprint(costmap, robot);
  int checked = 0;
  for (int cy = 0; cy < g.height(); ++cy)
    for (int cx = 0; cx < g.width(); ++cx) {
      if (costmap.cellCost(cx, cy) != costs::kInscribed) continue;
      const Eigen::Vector2d c = g.cellCenter(cx, cy);
      for (double yaw = -M_PI; yaw < M_PI; yaw += M_PI / 8) ASSERT_TRUE(footprint.inCollision(c.x(), c.y(), yaw));
      ++checked;
    }
  EXPECT_GT(checked, 100);
}

TEST(DoubleIntegratorValidityCheckerTest, RejectsWrongSpacesAndOptions) {
  const OccupancyGrid g = makeGrid();
  auto costmap = std::make_shared<const Costmap>(g, test::boxRobot());
  auto se2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SE2StateSpace>());
  auto rv3 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
  auto si = doubleIntegratorSpace(g, 0.75, 0.3);
  EXPECT_THROW(DoubleIntegratorValidityChecker(se2, costmap), std::invalid_argument);
  EXPECT_THROW(DoubleIntegratorValidityChecker(rv3, costmap), std::invalid_argument);
  EXPECT_THROW(DoubleIntegratorValidityChecker(si, nullptr), std::invalid_argument);
  EXPECT_THROW(DoubleIntegratorValidityChecker(si, costmap, validityOptions(0, 0.0)), std::invalid_argument);
  EXPECT_THROW(DoubleIntegratorValidityChecker(si, costmap, validityOptions(253, -1.0)), std::invalid_argument);
  EXPECT_THROW(DoubleIntegratorValidityChecker(si, costmap, validityOptions(253, std::nan(""))), std::invalid_argument);
}

TEST(SE2ValidityCheckerTest, AgreesWithTheFootprintCheckerAndBounds) {
  const OccupancyGrid g = makeGrid();
  const RobotModel robot = test::boxRobot();
  const Costmap costmap(g, robot);
  auto footprint = std::make_shared<const FootprintChecker>(costmap, robot);
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, -0.5);  // tighter than the map in x
  b.setHigh(0, 4.5);
  b.setLow(1, -1.0);
  b.setHigh(1, 4.0);
  space->setBounds(b);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const SE2ValidityChecker checker(si, footprint);
  EXPECT_EQ(checker.getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);

  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ux(-1.2, 5.2), uy(-1.2, 4.2), ua(-M_PI, M_PI);
  ob::ScopedState<ob::SE2StateSpace> s(si);
  int valid = 0;
  for (int k = 0; k < 5000; ++k) {
    const double x = ux(rng), y = uy(rng), yaw = ua(rng);
    s->setXY(x, y);
    s->setYaw(yaw);
    const bool inBounds = x >= -0.5 && x <= 4.5 && y >= -1.0 && y <= 4.0;
    const bool free = !reference::inCollision(g, reference::placed(robot, x, y, yaw), true);
    ASSERT_EQ(checker.isValid(s.get()), inBounds && free) << x << " " << y << " " << yaw;
    ASSERT_EQ(checker.clearance(s.get()), footprint->signedDistance(x, y, yaw));
    double dist = -1.0;
    ASSERT_EQ(checker.isValid(s.get(), dist), inBounds && free);
    ASSERT_EQ(dist, footprint->signedDistance(x, y, yaw));
    valid += inBounds && free;
  }
  EXPECT_GT(valid, 1000);
  EXPECT_LT(valid, 4500);
  auto rv = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(3));
  EXPECT_THROW(SE2ValidityChecker(rv, footprint), std::invalid_argument);
  EXPECT_THROW(SE2ValidityChecker(si, nullptr), std::invalid_argument);
}

TEST(ValidityCheckersTest, ConcurrentCallsMatchSerialOnes) {
  const OccupancyGrid g = makeGrid();
  const RobotModel robot = test::boxRobot();
  auto costmap = std::make_shared<const Costmap>(g, robot);
  auto footprint = std::make_shared<const FootprintChecker>(*costmap, robot);
  auto se2Space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds b(2);
  b.setLow(0, -1.0);
  b.setHigh(0, 5.0);
  b.setLow(1, -1.0);
  b.setHigh(1, 4.0);
  se2Space->setBounds(b);
  auto se2 = std::make_shared<ob::SpaceInformation>(se2Space);
  auto di = doubleIntegratorSpace(g, 0.75, 0.3);
  const SE2ValidityChecker se2Checker(se2, footprint);
  const DoubleIntegratorValidityChecker diChecker(di, costmap);

  std::mt19937 rng(29);
  std::uniform_real_distribution<double> ux(-1.0, 5.0), uy(-1.0, 4.0), ua(-M_PI, M_PI), uv(-0.3, 0.3);
  const int n = 3000;
  std::vector<ob::State*> se2States, diStates;
  for (int k = 0; k < n; ++k) {
    ob::State* s = se2->allocState();
    s->as<ob::SE2StateSpace::StateType>()->setXY(ux(rng), uy(rng));
    s->as<ob::SE2StateSpace::StateType>()->setYaw(ua(rng));
    se2States.push_back(s);
    ob::State* d = di->allocState();
    double* v = d->as<ob::RealVectorStateSpace::StateType>()->values;
    v[0] = ux(rng), v[1] = uy(rng), v[2] = uv(rng), v[3] = uv(rng);
    diStates.push_back(d);
  }
  std::vector<char> serialSe2(n), serialDi(n), parSe2(n), parDi(n);
  for (int k = 0; k < n; ++k) {
    serialSe2[k] = se2Checker.isValid(se2States[k]);
    serialDi[k] = diChecker.isValid(diStates[k]);
  }
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int k = t; k < n; k += 4) {
        parSe2[k] = se2Checker.isValid(se2States[k]);
        parDi[k] = diChecker.isValid(diStates[k]);
      }
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(parSe2, serialSe2);
  EXPECT_EQ(parDi, serialDi);
  for (int k = 0; k < n; ++k) {
    se2->freeState(se2States[k]);
    di->freeState(diStates[k]);
  }
}

}  // namespace
}  // namespace kinonav
