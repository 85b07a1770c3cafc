#include "kinonav/planning/KinodynamicObjective.h"

#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/OmniMotion.h"
#include "SmallGrids.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace ob = ompl::base;
namespace oc = ompl::control;
using kinonav::KinodynamicObjective;

namespace {

oc::SpaceInformationPtr makeSpace(unsigned int n) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2 * n);
  space->setBounds(-100.0, 100.0);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, n);
  controls->setBounds(ob::RealVectorBounds(n));
  return std::make_shared<oc::SpaceInformation>(space, controls);
}

/// 6 m x 6 m at 0.05 m with a 1 m square block in the middle; point robot of radius 0.1 m.
std::shared_ptr<const kinonav::Costmap> blockCostmap() {
  kinonav::OccupancyGrid grid(120, 120, 0.05);
  kinonav::test::occupyCells(grid, 50, 50, 70, 70);
  kinonav::RobotModel robot;
  robot.footprint_radius = 0.1;
  kinonav::CostmapParams params;
  params.inflation_radius = 0.8;
  params.cost_scaling_factor = 3.0;
  params.c_max = 1.0;
  return std::make_shared<kinonav::Costmap>(grid, robot, params);
}

/// Fine midpoint rule of F(p(t)) |v(t)| over the primitive.
double fineSoftCost(const kinonav::Costmap& map, const double* p0, const double* v0, const double* u, double tau) {
  const int N = 20000;
  double s = 0.0;
  for (int i = 0; i < N; ++i) {
    const double t = (i + 0.5) * tau / N;
    const double px = p0[0] + v0[0] * t + 0.5 * u[0] * t * t, py = p0[1] + v0[1] * t + 0.5 * u[1] * t * t;
    s += map.softCost(px, py) * std::hypot(v0[0] + u[0] * t, v0[1] + u[1] * t);
  }
  return s * tau / N;
}

TEST(KinodynamicObjective, EffortAndTime) {
  auto si = makeSpace(2);
  KinodynamicObjective obj(si, 2.5);
  const double u[2] = {0.6, -0.8};
  EXPECT_DOUBLE_EQ(obj.effortTimeCost(u, 0.4), (1.0 + 2.5) * 0.4);  // eq. 8
  const double p[2] = {0, 0}, v[2] = {1, 0};
  EXPECT_DOUBLE_EQ(obj.primitiveCost(p, v, u, 0.4), (1.0 + 2.5) * 0.4);  // no costmap: no soft term
  EXPECT_FALSE(obj.hasSoftCost());
}

TEST(KinodynamicObjective, SoftCostMatchesFineIntegration) {
  auto si = makeSpace(2);
  auto map = blockCostmap();
  KinodynamicObjective obj(si, 1.0, 2.0, map);
  ASSERT_TRUE(obj.hasSoftCost());
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> pos(1.0, 5.0), vel(-1.0, 1.0), acc(-1.0, 1.0), dur(0.1, 1.0);
  int nonZero = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double p[2] = {pos(rng), pos(rng)}, v[2] = {vel(rng), vel(rng)}, u[2] = {acc(rng), acc(rng)};
    const double tau = dur(rng);
    const double expected = fineSoftCost(*map, p, v, u, tau);
    const double got = obj.softCost(p, v, u, tau);
    // Samples are at most R apart in arc length; F jumps from C_max exp(-lambda_c (l2 - l1)) to 0 at
    // l2 (eq. 15), so each crossing of l2 may cost up to that jump times R.
    const double jump = map->softCostAtDistance(map->l2() - 1e-9);
    EXPECT_NEAR(got, expected, 0.02 * expected + 2.0 * jump * map->resolution()) << "trial " << trial;
    EXPECT_NEAR(obj.primitiveCost(p, v, u, tau), obj.effortTimeCost(u, tau) + 2.0 * got, 1e-12);
    nonZero += expected > 1e-3;
  }
  EXPECT_GT(nonZero, 100);  // the cases do cross the inflated zone
}

TEST(KinodynamicObjective, SoftCostInsideTheBlockIsCmaxTimesArcLength) {
  auto si = makeSpace(2);
  auto map = blockCostmap();
  KinodynamicObjective obj(si, 1.0, 1.0, map);
  // A straight, accelerating motion inside the block (F = C_max = 1 everywhere on it).
  const double p[2] = {2.6, 3.0}, v[2] = {0.2, 0.0}, u[2] = {0.5, 0.0};
  const double tau = 1.0;
  const double length = 0.2 * tau + 0.25 * tau * tau;
  EXPECT_NEAR(obj.softCost(p, v, u, tau), length, 1e-9);
  // Far from obstacles: zero.
  const double far[2] = {0.9, 0.9}, still[2] = {0.0, 0.0};
  EXPECT_EQ(obj.softCost(far, v, still, 0.5), 0.0);
}

// Kinodynamic A*'s omni model adds the soft cost to the effort and time it has already computed,
// with the primitive's end it has integrated and F at its start (omniSoftCost with frame, end and
// start F): its cost must be omniPrimitiveCost's, bit for bit (the search's results are compared
// exactly across builds).
TEST(KinodynamicObjective, OmniSoftCostFromAKnownEndAddsUpToThePrimitiveCostExactly) {
  auto si = makeSpace(3);
  auto map = blockCostmap();
  const double rho = 1.3, rhoC = 2.5;
  KinodynamicObjective obj(si, rho, rhoC, map);
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> pos(1.0, 5.0), U(-1.0, 1.0), dur(0.05, 1.0);
  int nonZero = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const double yaw = M_PI * U(rng), vbx = 0.4 + 0.4 * U(rng), vby = 0.2 * U(rng);
    const double x[6] = {pos(rng), pos(rng), yaw, std::cos(yaw) * vbx - std::sin(yaw) * vby,
                         std::sin(yaw) * vbx + std::cos(yaw) * vby, 0.7 * U(rng)};
    const double u[3] = {U(rng), 0.17 * U(rng), 0.52 * U(rng)};
    const double tau = dur(rng);
    const kinonav::OmniFrame f = kinonav::OmniFrame::of(x);
    double end[6];
    kinonav::OmniMotion::integrate(x, f, u, tau, end);
    const double soft = obj.omniSoftCost(x, f, u, tau, end);
    EXPECT_EQ(soft, obj.omniSoftCost(x, u, tau)) << trial;
    // F at the start as the search passes it (shared by one expansion's primitives).
    EXPECT_EQ(soft, obj.omniSoftCost(x, f, u, tau, end, map->softCost(x[0], x[1]))) << trial;
    const double effortTime = kinonav::OmniMotion::effort(x, f, u, tau) + rho * tau;
    EXPECT_EQ(effortTime + rhoC * soft, obj.omniPrimitiveCost(x, u, tau)) << trial;
    nonZero += soft > 1e-3;
  }
  EXPECT_GT(nonZero, 100);  // the cases do cross the inflated zone
}

TEST(KinodynamicObjective, StateToStateCostIsTheObvpAndBoundsPrimitives) {
  auto si = makeSpace(2);
  KinodynamicObjective obj(si, 1.5);
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> val(-2.0, 2.0), dur(0.05, 2.0);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  for (int trial = 0; trial < 500; ++trial) {
    double* x = a->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int i = 0; i < 4; ++i) x[i] = val(rng);
    const double u[2] = {val(rng), val(rng)};
    const double tau = dur(rng);
    kinonav::DoubleIntegratorPropagator::integrate(x, u, tau, 2, b->as<ob::RealVectorStateSpace::StateType>()->values);
    const double* y = b->as<ob::RealVectorStateSpace::StateType>()->values;
    const double expected = kinonav::obvp(x, x + 2, y, y + 2, 2, 1.5).cost;
    EXPECT_NEAR(obj.motionCost(a, b).value(), expected, 1e-12 * expected);
    EXPECT_NEAR(obj.motionCostHeuristic(a, b).value(), expected, 1e-12 * expected);
    // The constant-acceleration motion is one trajectory between the states: it costs at least the optimum.
    EXPECT_LE(obj.motionCost(a, b).value(), obj.primitiveCost(x, x + 2, u, tau) * (1 + 1e-9));
  }
  EXPECT_EQ(obj.stateCost(a).value(), 0.0);
  EXPECT_FALSE(obj.isSymmetric());
  si->freeState(a);
  si->freeState(b);
}

TEST(KinodynamicObjective, StateToStateSoftCostAddsOnlyNearObstacles) {
  auto si = makeSpace(2);
  auto map = blockCostmap();
  KinodynamicObjective plain(si, 1.0), soft(si, 1.0, 3.0, map);
  ob::State* a = si->allocState();
  ob::State* b = si->allocState();
  double* x = a->as<ob::RealVectorStateSpace::StateType>()->values;
  double* y = b->as<ob::RealVectorStateSpace::StateType>()->values;
  x[0] = 1.2; x[1] = 1.2; x[2] = 0; x[3] = 0;
  y[0] = 2.0; y[1] = 1.2; y[2] = 0; y[3] = 0;  // > l2 from the block and from the map border
  EXPECT_NEAR(soft.motionCost(a, b).value(), plain.motionCost(a, b).value(), 1e-12);
  y[0] = 2.2; y[1] = 3.0;  // towards the block's inflated zone
  EXPECT_GT(soft.motionCost(a, b).value(), plain.motionCost(a, b).value() + 1e-3);
  si->freeState(a);
  si->freeState(b);
}

TEST(KinodynamicObjective, RejectsBadWeights) {
  auto si = makeSpace(2);
  EXPECT_THROW(KinodynamicObjective(si, 0.0), std::invalid_argument);
  EXPECT_THROW(KinodynamicObjective(si, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(KinodynamicObjective(makeSpace(1), 1.0, 1.0, blockCostmap()), std::invalid_argument);
}

}  // namespace
