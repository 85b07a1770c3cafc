// The continuous centre test of Kinodynamic A*'s motions against dense sampling: random motions
// of both models near walls, sampled as the planner samples them (one collision_resolution of
// travel apart), are accepted only when the centre's path, sampled every millimetre, stays below
// the inscribed cost; the samples alone accept some that do not (what the test guards against),
// and few motions that stay valid are rejected.

#include "kinonav/planning/CentrePath.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/OmniMotion.h"

#include "BoxRobot.h"
#include "SmallGrids.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <memory>
#include <random>

namespace kinonav {
namespace {

namespace ob = ompl::base;

constexpr double kCollisionResolution = 0.05;

struct WallMap {
  std::shared_ptr<const Costmap> costmap;
  std::shared_ptr<DoubleIntegratorValidityChecker> checker;
};

// 4 m x 4 m at 0.05 m: blocks and single cells (corners a chord can clip).
WallMap makeWallMap() {
  OccupancyGrid g = test::freeGrid(4.0, 4.0);
  test::occupyCells(g, 20, 20, 35, 28);
  test::occupyCells(g, 50, 10, 53, 60);
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> cell(5, 74);
  for (int k = 0; k < 25; ++k) {
    const int cx = cell(rng), cy = cell(rng);
    test::occupyCells(g, cx, cy, cx + 1, cy + 1);
  }
  WallMap s;
  s.costmap = std::make_shared<const Costmap>(g, test::boxRobot());
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds b(4);
  b.setLow(0), b.setHigh(0, 4.0), b.setLow(1), b.setHigh(1, 4.0);
  b.setLow(2, -1.0), b.setHigh(2, 1.0), b.setLow(3, -1.0), b.setHigh(3, 1.0);
  space->setBounds(b);
  s.checker = std::make_shared<DoubleIntegratorValidityChecker>(std::make_shared<ob::SpaceInformation>(space), s.costmap);
  return s;
}

bool centreValid(const Costmap& costmap, double x, double y) {
  return costmap.grid().containsPoint(x, y) && costmap.cost(x, y) < costs::kInscribed;
}

struct Outcome {
  bool samples = true;  // every sample valid (the check before the continuous test)
  bool check = true;    // samples and the continuous test
};

// The planner's loop (KinodynamicAStar::motionSamplesValid) on the centre alone.
Outcome checkMotion(const WallMap& s, const double* from, double duration, double vmax, const ChordBend& bend,
                    const MotionStateAt& stateAt) {
  Outcome o;
  const int I = std::max(1, static_cast<int>(std::ceil(vmax * duration / kCollisionResolution)));
  const double dt = duration / I;
  double previous[2] = {from[0], from[1]};
  double previousRadius = s.checker->clearRadius(from[0], from[1]);
  double x[6];
  for (int i = 1; i <= I; ++i) {
    stateAt(duration * i / I, x);
    if (!centreValid(*s.costmap, x[0], x[1])) o.samples = o.check = false;
    if (!o.check) continue;
    const double radius = s.checker->clearRadius(x[0], x[1]);
    o.check = centreIntervalValid(*s.checker, previous, previousRadius, x, radius, duration * (i - 1) / I, dt, vmax,
                                  bend, stateAt);
    previous[0] = x[0], previous[1] = x[1];
    previousRadius = radius;
  }
  return o;
}

// Every millimetre of the path (from the exact state at time s).
bool denseValid(const Costmap& costmap, double duration, double vmax, const MotionStateAt& exactAt) {
  const int n = std::max(1, static_cast<int>(std::ceil(vmax * duration / 1e-3)));
  double x[6];
  for (int i = 0; i <= n; ++i) {
    exactAt(duration * i / n, x);
    if (!centreValid(costmap, x[0], x[1])) return false;
  }
  return true;
}

// A start near an obstacle: its distance within 0.25 m of the inscribed radius, its cell valid.
void nearWall(const WallMap& s, std::mt19937& rng, double& x, double& y) {
  std::uniform_real_distribution<double> u(0.1, 3.9);
  do {
    x = u(rng), y = u(rng);
  } while (!centreValid(*s.costmap, x, y) || s.costmap->distance(x, y) > s.costmap->l1() + 0.25);
}

struct Tally {
  int checkAccepted = 0, samplesOnlyMissed = 0, validRejected = 0, valid = 0;
  // Motion k's check and its dense samples: accepted must mean valid throughout.
  ::testing::AssertionResult add(const Outcome& o, bool dense, int k) {
    checkAccepted += o.check;
    samplesOnlyMissed += o.samples && !dense;
    valid += dense;
    validRejected += dense && !o.check;
    if (o.check && !dense) return ::testing::AssertionFailure() << "motion " << k << " accepted, invalid between samples";
    return ::testing::AssertionSuccess();
  }
  void expectSharp() const {
    EXPECT_GT(checkAccepted, 1000);
    EXPECT_GT(samplesOnlyMissed, 10);       // the samples alone let these through
    EXPECT_LT(validRejected, valid / 50);  // conservative by a millimetre, not more
  }
};

// 4 000 motions from starts near walls, each made by \p motion(rng, from, dense) (from[0..1] set;
// it fills the rest of the start, checks the motion and says whether its dense path is valid).
template <typename Motion>
void checkNearWalls(unsigned seed, const Motion& motion) {
  const WallMap s = makeWallMap();
  std::mt19937 rng(seed);
  Tally tally;
  for (int k = 0; k < 4000; ++k) {
    double from[6];
    nearWall(s, rng, from[0], from[1]);
    bool dense = false;
    const Outcome o = motion(s, rng, from, dense);
    ASSERT_TRUE(tally.add(o, dense, k)) << " from (" << from[0] << ", " << from[1] << ")";
  }
  tally.expectSharp();
}

TEST(CentrePath, DoubleIntegratorMotionsAcceptedOnlyWhenEveryMillimetreIsValid) {
  checkNearWalls(7, [](const WallMap& s, std::mt19937& rng, double* from, bool& dense) {
    std::uniform_real_distribution<double> U(-1.0, 1.0), T(0.1, 0.8);
    const double speed = 0.75 * std::fabs(U(rng)), heading = M_PI * U(rng);
    from[2] = speed * std::cos(heading), from[3] = speed * std::sin(heading);
    const double u[2] = {1.5 * U(rng), 1.5 * U(rng)}, duration = T(rng);
    double end[4];
    DoubleIntegratorPropagator::integrate(from, u, duration, 2, end);
    const double vmax = std::max(std::hypot(from[2], from[3]), std::hypot(end[2], end[3]));
    const MotionStateAt at = [&](double t, double* x) { DoubleIntegratorPropagator::integrate(from, u, t, 2, x); };
    ChordBend bend;
    bend.accel = std::hypot(u[0], u[1]);
    dense = denseValid(*s.costmap, duration, vmax, at);
    return checkMotion(s, from, duration, vmax, bend, at);
  });
}

TEST(CentrePath, OmniMotionsAcceptedOnlyWhenEveryMillimetreIsValid) {
  checkNearWalls(8, [](const WallMap& s, std::mt19937& rng, double* from, bool& dense) {
    std::uniform_real_distribution<double> U(-1.0, 1.0), T(0.1, 0.5);
    const double yaw = M_PI * U(rng), vbx = 0.4 + 0.4 * U(rng), vby = 0.2 * U(rng);
    from[2] = yaw;
    from[3] = std::cos(yaw) * vbx - std::sin(yaw) * vby;
    from[4] = std::sin(yaw) * vbx + std::cos(yaw) * vby;
    from[5] = 0.8 * U(rng);
    const double u[3] = {U(rng), 0.5 * U(rng), U(rng)}, duration = T(rng);
    double end[6];
    OmniMotion::integrate(from, u, duration, end);
    const double vmax = std::max(std::hypot(from[3], from[4]), std::hypot(end[3], end[4]));
    // The planner's samples: interpolated between the ends; the path: integrated.
    const MotionStateAt sampled = [&](double t, double* x) {
      if (t >= duration)
        std::copy(end, end + 6, x);
      else
        OmniMotion::sampleBetween(from, end, duration, t, x);
    };
    const MotionStateAt exact = [&](double t, double* x) { OmniMotion::integrate(from, u, t, x); };
    ChordBend bend;
    bend.accel = OmniMotion::maxWorldAcceleration(from, end, u);
    bend.offset = OmniMotion::sampleBetweenError(from, end, u, duration) + 1e-5;
    dense = denseValid(*s.costmap, duration, vmax, exact);
    return checkMotion(s, from, duration, vmax, bend, sampled);
  });
}

}  // namespace
}  // namespace kinonav
