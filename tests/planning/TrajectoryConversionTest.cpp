#include "kinonav/planning/TrajectoryConversion.h"

#include "kinonav/planning/DoubleIntegratorPropagator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <gtest/gtest.h>

#include <random>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

TEST(TrajectoryConversion, SamplesConstantAccelerationPiecesExactly) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  space->setBounds(-100, 100);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-2);
  cb.setHigh(2);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<kinonav::DoubleIntegratorPropagator>(si));
  si->setup();
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> acc(-2, 2), dur(0.03, 0.7);
  oc::PathControl path(si);
  ob::State* s = si->allocState();
  ob::State* next = si->allocState();
  oc::Control* c = si->allocControl();
  double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  x[0] = 1; x[1] = 2; x[2] = 0.3; x[3] = -0.1;
  path.append(s);
  std::vector<double> durations, us;
  for (int k = 0; k < 15; ++k) {
    double* u = c->as<oc::RealVectorControlSpace::ControlType>()->values;
    u[0] = acc(rng);
    u[1] = acc(rng);
    const double d = dur(rng);
    si->getStatePropagator()->propagate(s, c, d, next);
    path.append(next, c, d);
    std::swap(s, next);
    durations.push_back(d);
    us.push_back(u[0]);
    us.push_back(u[1]);
  }
  const kinonav::Trajectory traj = kinonav::toTrajectory(path, 0.05);
  EXPECT_NEAR(traj.duration(), path.length(), 1e-12);
  EXPECT_NEAR(kinonav::controlEffort(path), [&] {
    double J = 0;
    for (std::size_t k = 0; k < durations.size(); ++k) J += (us[2 * k] * us[2 * k] + us[2 * k + 1] * us[2 * k + 1]) * durations[k];
    return J;
  }(), 1e-12);
  // Every sample equals an independent propagation from the start to that time.
  for (const auto& smp : traj.samples()) {
    double t = smp.t;
    std::size_t k = 0;
    ob::State* cur = si->cloneState(path.getState(0));
    while (k < durations.size() && t > durations[k] + 1e-12) {
      si->getStatePropagator()->propagate(cur, path.getControl(k), durations[k], cur);
      t -= durations[k];
      ++k;
    }
    if (k == durations.size()) k = durations.size() - 1, t = 0.0 + (t > 0 ? t : 0.0);
    ob::State* at = si->allocState();
    si->getStatePropagator()->propagate(cur, path.getControl(k), t, at);
    const double* y = at->as<ob::RealVectorStateSpace::StateType>()->values;
    EXPECT_NEAR(smp.x, y[0], 1e-9);
    EXPECT_NEAR(smp.y, y[1], 1e-9);
    EXPECT_NEAR(smp.vx, y[2], 1e-9);
    EXPECT_NEAR(smp.vy, y[3], 1e-9);
    si->freeState(cur);
    si->freeState(at);
  }
  for (std::size_t i = 1; i + 1 < traj.size(); ++i) EXPECT_NEAR(traj.samples()[i].t - traj.samples()[i - 1].t, 0.05, 1e-9);
  EXPECT_THROW(kinonav::toTrajectory(path, 0.0), std::invalid_argument);
  si->freeState(s);
  si->freeState(next);
  si->freeControl(c);
}

}  // namespace
