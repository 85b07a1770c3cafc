#include "TebTestSupport.h"

#include "kinonav/common/InputError.h"
#include "kinonav/optimization/OmplPathConversion.h"
#include "kinonav/optimization/TebOptimizer.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <gtest/gtest.h>

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace kinonav::test {
namespace {

ob::SpaceInformationPtr planarInformation(int dim) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(dim);
  space->setBounds(-20, 20);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

ob::SpaceInformationPtr se2Information() {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(-20);
  bounds.setHigh(20);
  space->setBounds(bounds);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

// The double integrator of the front end: 4-D (x, y, vx, vy) states, 2-D acceleration controls.
oc::SpaceInformationPtr doubleIntegratorInformation() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  space->setBounds(-20, 20);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  controls->setBounds(ob::RealVectorBounds(2));
  ob::RealVectorBounds cb(2);
  cb.setLow(-1);
  cb.setHigh(1);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setStatePropagator([](const ob::State* from, const oc::Control* u, double t, ob::State* to) {
    const double* s = from->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* a = u->as<oc::RealVectorControlSpace::ControlType>()->values;
    double* r = to->as<ob::RealVectorStateSpace::StateType>()->values;
    r[0] = s[0] + s[2] * t + 0.5 * a[0] * t * t;
    r[1] = s[1] + s[3] * t + 0.5 * a[1] * t * t;
    r[2] = s[2] + a[0] * t;
    r[3] = s[3] + a[1] * t;
  });
  si->setup();
  return si;
}

TEST(OmplPathConversion, SE2GeometricPathKeepsItsHeadingsAndIsUntimed) {
  auto si = se2Information();
  og::PathGeometric path(si);
  ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace());
  for (const auto& [x, y, yaw] : std::vector<std::tuple<double, double, double>>{{0, 0, 0}, {1, 0, 0}, {2, 1, M_PI / 2}}) {
    s->setXY(x, y);
    s->setYaw(yaw);
    path.append(s.get());
  }
  const OmplPathSamples samples = samplesFromPath(path);
  EXPECT_TRUE(samples.has_heading);
  EXPECT_FALSE(samples.timed);
  ASSERT_EQ(samples.trajectory.size(), 3u);
  EXPECT_NEAR(samples.trajectory.back().yaw, M_PI / 2, 1e-12);

  TebOptimizer teb(jueyingMini());
  const Trajectory out = teb.optimize(path);
  SCOPED_TRACE(teb.report().summary());
  EXPECT_NEAR(out.front().x, 0.0, 1e-12);
  EXPECT_NEAR(out.back().x, 2.0, 1e-9);
  EXPECT_NEAR(out.back().y, 1.0, 1e-9);
  EXPECT_NEAR(angleDifference(out.back().yaw, M_PI / 2), 0.0, 1e-9);  // an SE(2) goal heading is kept
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
}

TEST(OmplPathConversion, PlanarGeometricPathFacesTheMotionAndLeavesTheGoalHeadingFree) {
  auto si = planarInformation(2);
  og::PathGeometric path(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0, 0}, {2, 0}, {2, 2}}) {
    s[0] = x, s[1] = y;
    path.append(s.get());
  }
  const OmplPathSamples samples = samplesFromPath(path, 0.3);
  EXPECT_FALSE(samples.has_heading);
  EXPECT_NEAR(samples.trajectory.front().yaw, 0.3, 1e-12);  // the given start heading
  EXPECT_NEAR(samples.trajectory.samples()[1].yaw, M_PI / 2, 1e-12);
  TebOptimizer teb(jueyingMini());
  TebTask task;
  task.start_yaw = 0.0;
  const Trajectory out = teb.optimize(path, task);
  SCOPED_TRACE(teb.report().summary());
  EXPECT_NEAR(out.back().x, 2.0, 1e-9);
  EXPECT_NEAR(out.back().y, 2.0, 1e-9);
  EXPECT_EQ(teb.band().fix(teb.band().poseCount() - 1), PoseFix::Position);
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
}

TEST(OmplPathConversion, DoubleIntegratorControlPathIsSubdividedExactly) {
  auto si = doubleIntegratorInformation();
  oc::PathControl path(si);
  ob::ScopedState<> start(si->getStateSpace());
  start[0] = 0, start[1] = 0, start[2] = 0, start[3] = 0;
  path.append(start.get());
  // Accelerate along x for 1.2 s, coast 2 s, brake 1.2 s.
  const std::vector<std::pair<std::array<double, 2>, double>> controls = {{{0.5, 0.0}, 1.2}, {{0.0, 0.1}, 2.0}, {{-0.5, -0.1}, 1.2}};
  ob::State* current = si->cloneState(start.get());
  for (const auto& [u, duration] : controls) {
    oc::Control* c = si->allocControl();
    c->as<oc::RealVectorControlSpace::ControlType>()->values[0] = u[0];
    c->as<oc::RealVectorControlSpace::ControlType>()->values[1] = u[1];
    ob::State* next = si->allocState();
    si->getStatePropagator()->propagate(current, c, duration, next);
    path.append(next, c, duration);  // copies state and control
    si->freeState(current);
    si->freeControl(c);
    current = next;
  }
  si->freeState(current);
  const OmplPathSamples samples = samplesFromPath(path, 0.0, 0.1);
  EXPECT_TRUE(samples.timed);
  EXPECT_FALSE(samples.has_heading);
  EXPECT_NEAR(samples.trajectory.duration(), 4.4, 1e-12);
  EXPECT_GE(samples.trajectory.size(), 44u);
  // Every interpolated sample on the exact constant-acceleration motion.
  for (const auto& q : samples.trajectory.samples()) {
    if (q.t <= 1.2 + 1e-12) {
      EXPECT_NEAR(q.x, 0.25 * q.t * q.t, 1e-9) << q.t;
      EXPECT_NEAR(q.vx, 0.5 * q.t, 1e-9) << q.t;
    }
  }
  TebOptimizer teb(jueyingMini());
  const Trajectory out = teb.optimize(path);
  SCOPED_TRACE(teb.report().summary());
  EXPECT_LE(teb.report().worstRelativeExcess(), 1e-6);
  EXPECT_LE(out.duration(), samples.trajectory.duration() + 1e-9);
  EXPECT_NEAR(out.back().x, samples.trajectory.back().x, 1e-9);
}

TEST(OmplPathConversion, FourDimensionalGeometricStatesAreTimedByTheirSpeeds) {
  auto si = planarInformation(4);
  og::PathGeometric path(si);
  ob::ScopedState<> s(si->getStateSpace());
  for (const auto& v : std::vector<std::array<double, 4>>{{0, 0, 0.5, 0}, {1, 0, 0.5, 0}, {2, 0, 0.3, 0}}) {
    for (int k = 0; k < 4; ++k) s[k] = v[k];
    path.append(s.get());
  }
  const OmplPathSamples samples = samplesFromPath(path);
  EXPECT_TRUE(samples.timed);
  EXPECT_NEAR(samples.trajectory.samples()[1].t, 2.0, 1e-12);         // 1 m at 0.5 m/s
  EXPECT_NEAR(samples.trajectory.samples()[2].t, 2.0 + 2.5, 1e-12);   // 1 m at a mean 0.4 m/s
}

TEST(OmplPathConversion, UnsupportedSpacesAreInputErrors) {
  auto so2 = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SO2StateSpace>());
  so2->setStateValidityChecker([](const ob::State*) { return true; });
  so2->setup();
  og::PathGeometric path(so2);
  ob::ScopedState<> s(so2->getStateSpace());
  path.append(s.get());
  EXPECT_THROW(samplesFromPath(path), InputError);
  auto r3 = planarInformation(3);
  og::PathGeometric path3(r3);
  ob::ScopedState<> s3(r3->getStateSpace());
  path3.append(s3.get());
  try {
    samplesFromPath(path3);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("dimension 3"), std::string::npos) << e.what();
  }
  og::PathGeometric empty(planarInformation(2));
  EXPECT_THROW(samplesFromPath(empty), InputError);
}

}  // namespace
}  // namespace kinonav::test
