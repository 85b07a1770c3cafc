#include "kinonav/planning/DoubleIntegratorPropagator.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <ompl/util/Exception.h>
#include <gtest/gtest.h>

#include <random>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace {

oc::SpaceInformationPtr makeSpace(unsigned int n) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(2 * n);
  space->setBounds(-100.0, 100.0);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, n);
  controls->setBounds(ob::RealVectorBounds(n));
  return std::make_shared<oc::SpaceInformation>(space, controls);
}

/// Classic RK4 on x' = A x + B u with fixed step: an independent numeric integration.
std::vector<double> rk4(const std::vector<double>& x0, const std::vector<double>& u, double T, int steps) {
  const std::size_t n = u.size();
  auto f = [&](const std::vector<double>& x) {
    std::vector<double> d(2 * n);
    for (std::size_t i = 0; i < n; ++i) {
      d[i] = x[n + i];
      d[n + i] = u[i];
    }
    return d;
  };
  std::vector<double> x = x0;
  const double h = T / steps;
  for (int s = 0; s < steps; ++s) {
    auto axpy = [&](const std::vector<double>& a, const std::vector<double>& k, double c) {
      std::vector<double> r(a.size());
      for (std::size_t i = 0; i < a.size(); ++i) r[i] = a[i] + c * k[i];
      return r;
    };
    const auto k1 = f(x), k2 = f(axpy(x, k1, h / 2)), k3 = f(axpy(x, k2, h / 2)), k4 = f(axpy(x, k3, h));
    for (std::size_t i = 0; i < x.size(); ++i) x[i] += h / 6.0 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  return x;
}

TEST(DoubleIntegratorPropagator, MatchesRk4In2DAnd3D) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> val(-5.0, 5.0), dur(0.0, 3.0);
  for (unsigned int n : {1u, 2u, 3u}) {
    auto si = makeSpace(n);
    kinonav::DoubleIntegratorPropagator prop(si);
    EXPECT_EQ(prop.dimension(), n);
    ob::State* a = si->allocState();
    ob::State* b = si->allocState();
    oc::Control* c = si->allocControl();
    for (int trial = 0; trial < 500; ++trial) {
      std::vector<double> x(2 * n), u(n);
      for (auto& v : x) v = val(rng);
      for (auto& v : u) v = val(rng);
      for (unsigned int i = 0; i < 2 * n; ++i) a->as<ob::RealVectorStateSpace::StateType>()->values[i] = x[i];
      for (unsigned int i = 0; i < n; ++i) c->as<oc::RealVectorControlSpace::ControlType>()->values[i] = u[i];
      const double T = dur(rng);
      prop.propagate(a, c, T, b);
      const auto expected = rk4(x, u, T, 50);
      for (unsigned int i = 0; i < 2 * n; ++i)
        EXPECT_NEAR(b->as<ob::RealVectorStateSpace::StateType>()->values[i], expected[i], 1e-9);
      // Backward propagation undoes forward propagation.
      ob::State* back = si->allocState();
      prop.propagate(b, c, -T, back);
      for (unsigned int i = 0; i < 2 * n; ++i)
        EXPECT_NEAR(back->as<ob::RealVectorStateSpace::StateType>()->values[i], x[i], 1e-9);
      si->freeState(back);
    }
    si->freeState(a);
    si->freeState(b);
    si->freeControl(c);
  }
}

TEST(DoubleIntegratorPropagator, RejectsOtherSpaces) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(3);  // odd dimension
  space->setBounds(-1, 1);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 1);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  EXPECT_THROW(kinonav::DoubleIntegratorPropagator{si}, ompl::Exception);
  auto space4 = std::make_shared<ob::RealVectorStateSpace>(4);
  auto controls3 = std::make_shared<oc::RealVectorControlSpace>(space4, 3);
  auto si4 = std::make_shared<oc::SpaceInformation>(space4, controls3);
  EXPECT_THROW(kinonav::DoubleIntegratorPropagator{si4}, ompl::Exception);
}

}  // namespace
