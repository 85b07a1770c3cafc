#pragma once
// Problems and checks shared by the Kinodynamic A* tests. The validity checker here is a test
// double (a disc robot on the costmap's distance field); the product's checker lives in the
// collision layer.

#include "kinonav/map/Costmap.h"
#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/KinodynamicObjective.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

namespace kinonav::test {

namespace ob = ompl::base;
namespace oc = ompl::control;

/// Valid when the disc of radius r around (x, y) is clear: distance to the nearest obstacle cell
/// centre >= r + half a cell diagonal, and the cell is not lethal.
class DiscValidityChecker : public ob::StateValidityChecker {
public:
  DiscValidityChecker(const oc::SpaceInformationPtr& si, std::shared_ptr<const Costmap> map, double radius)
      : ob::StateValidityChecker(si), map_(std::move(map)), radius_(radius) {}
  bool isValid(const ob::State* s) const override {
    const double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return clear(x[0], x[1]);
  }
  bool clear(double x, double y) const {
    if (!map_->grid().containsPoint(x, y) || !map_->isTraversable(x, y)) return false;
    return map_->distanceField().distance(x, y) >= radius_ + map_->resolution() * 0.7072;
  }
  /// The disc itself clear, without the half-diagonal margin: what sampling the motion at one cell
  /// of travel guarantees between its samples (the margin covers a chord that clips a cell).
  bool discClear(double x, double y) const {
    if (!map_->grid().containsPoint(x, y) || !map_->isTraversable(x, y)) return false;
    return map_->distanceField().distance(x, y) >= radius_;
  }

private:
  std::shared_ptr<const Costmap> map_;
  double radius_;
};

struct Limits {
  double vmax = 1.0;     // per-axis velocity bound
  double speed = 0.0;    // total speed bound (0 = none)
  double amax = 1.0;     // per-axis acceleration bound
};

struct Problem2D {
  std::shared_ptr<const Costmap> map;
  oc::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  std::shared_ptr<KinodynamicObjective> objective;
  Limits limits;
};

inline Problem2D makeProblem2D(std::shared_ptr<const Costmap> map, Limits limits, double radius, double rho = 1.0,
                               double rhoC = 0.0) {
  Problem2D p;
  p.map = map;
  p.limits = limits;
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds b(4);
  const auto& g = map->grid();
  b.setLow(0, g.originX());
  b.setHigh(0, g.originX() + g.widthMeters());
  b.setLow(1, g.originY());
  b.setHigh(1, g.originY() + g.heightMeters());
  for (int i = 2; i < 4; ++i) {
    b.setLow(i, -limits.vmax);
    b.setHigh(i, limits.vmax);
  }
  space->setBounds(b);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-limits.amax);
  cb.setHigh(limits.amax);
  controls->setBounds(cb);
  p.si = std::make_shared<oc::SpaceInformation>(space, controls);
  p.si->setStatePropagator(std::make_shared<DoubleIntegratorPropagator>(p.si));
  p.si->setStateValidityChecker(std::make_shared<DiscValidityChecker>(p.si, map, radius));
  p.si->setPropagationStepSize(0.05);
  p.si->setup();
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  p.objective = std::make_shared<KinodynamicObjective>(p.si, rho, rhoC, rhoC > 0.0 ? map : nullptr);
  p.pdef->setOptimizationObjective(p.objective);
  return p;
}

inline void setStartGoal(Problem2D& p, double sx, double sy, double gx, double gy, double tolerance = 0.1,
                         double svx = 0.0, double svy = 0.0, double velocityTolerance = 0.1) {
  ob::ScopedState<ob::RealVectorStateSpace> start(p.si);
  start[0] = sx;
  start[1] = sy;
  start[2] = svx;
  start[3] = svy;
  p.pdef->clearStartStates();
  p.pdef->addStartState(start);
  p.pdef->setGoal(std::make_shared<DoubleIntegratorGoal>(p.si, Eigen::Vector2d(gx, gy), Eigen::Vector2d::Zero(),
                                                         tolerance, velocityTolerance));
}

/// Closed-form state at time s into a constant-acceleration control.
inline void integrateDI(const double* x, const double* u, double s, unsigned int n, double* out) {
  for (unsigned int i = 0; i < n; ++i) {
    out[i] = x[i] + x[n + i] * s + 0.5 * u[i] * s * s;
    out[n + i] = x[n + i] + u[i] * s;
  }
}

/// Checks a double-integrator path: each state follows from the previous one by its control
/// (continuity), and every point every ~1 cm of travel satisfies the velocity, speed and
/// acceleration bounds, the position bounds and \p valid(x, y).
template <typename Valid>
void expectPathFeasible(const oc::PathControl& path, const oc::SpaceInformation& si, const Limits& limits,
                        const Valid& valid, double firstSpeedAllowance = 0.0) {
  const unsigned int n = si.getStateDimension() / 2;
  const auto& b = si.getStateSpace()->as<ob::RealVectorStateSpace>()->getBounds();
  const double eps = 1e-7;
  std::vector<double> x(2 * n);
  for (std::size_t k = 0; k < path.getControlCount(); ++k) {
    const double* from = path.getState(k)->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* to = path.getState(k + 1)->as<ob::RealVectorStateSpace::StateType>()->values;
    const double* u = path.getControl(k)->as<oc::RealVectorControlSpace::ControlType>()->values;
    const double d = path.getControlDuration(k);
    ASSERT_GT(d, 0.0);
    integrateDI(from, u, d, n, x.data());
    for (unsigned int i = 0; i < 2 * n; ++i) ASSERT_NEAR(x[i], to[i], 1e-7) << "discontinuity after control " << k;
    for (unsigned int i = 0; i < n; ++i) {
      ASSERT_LE(u[i], limits.amax + eps) << "control " << k;
      ASSERT_GE(u[i], -limits.amax - eps) << "control " << k;
    }
    // ~1 cm of travel between checks.
    double vmax = 0.0;
    for (double s : {0.0, d}) {
      integrateDI(from, u, s, n, x.data());
      double v2 = 0.0;
      for (unsigned int i = 0; i < n; ++i) v2 += x[n + i] * x[n + i];
      vmax = std::max(vmax, std::sqrt(v2));
    }
    const int steps = std::max(2, static_cast<int>(std::ceil(vmax * d / 0.01)));
    for (int j = 0; j <= steps; ++j) {
      integrateDI(from, u, d * j / steps, n, x.data());
      double v2 = 0.0;
      for (unsigned int i = 0; i < n; ++i) {
        ASSERT_GE(x[i], b.low[i] - eps);
        ASSERT_LE(x[i], b.high[i] + eps);
        v2 += x[n + i] * x[n + i];
      }
      const double allowance = k == 0 ? firstSpeedAllowance : 0.0;
      for (unsigned int i = 0; i < n; ++i) ASSERT_LE(std::fabs(x[n + i]), limits.vmax + eps + allowance) << "control " << k;
      if (limits.speed > 0.0) {
        ASSERT_LE(std::sqrt(v2), limits.speed + eps + allowance) << "control " << k;
      }
      ASSERT_TRUE(valid(x.data())) << "invalid point (" << x[0] << ", " << x[1] << ") in control " << k;
    }
  }
}

/// A planar double integrator (state x, y, vx, vy; control ax, ay) on [0, 5]^2, propagated by the
/// project's exact propagator, with a validity checker of its own (a disc at 2.5, 2.5).
inline oc::SpaceInformationPtr discDoubleIntegrator() {
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds b(4);
  b.setLow(0, 0.0);
  b.setHigh(0, 5.0);
  b.setLow(1, 0.0);
  b.setHigh(1, 5.0);
  b.setLow(2, -1.0);
  b.setHigh(2, 1.0);
  b.setLow(3, -1.0);
  b.setHigh(3, 1.0);
  space->setBounds(b);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  controls->setBounds(ob::RealVectorBounds(2));
  ob::RealVectorBounds cb(2);
  cb.setLow(-1.0);
  cb.setHigh(1.0);
  controls->setBounds(cb);
  auto si = std::make_shared<oc::SpaceInformation>(space, controls);
  si->setStatePropagator(std::make_shared<DoubleIntegratorPropagator>(si));
  si->setStateValidityChecker([si = si.get()](const ob::State* s) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return si->satisfiesBounds(s) && std::hypot(v[0] - 2.5, v[1] - 2.5) > 0.5;
  });
  si->setPropagationStepSize(0.1);
  si->setMinMaxControlDuration(1, 20);
  si->setup();
  return si;
}

inline std::shared_ptr<Costmap> makeCostmap(const OccupancyGrid& grid, double inflation = 0.6) {
  RobotModel robot;
  robot.footprint_radius = 0.2;
  CostmapParams params;
  params.inflation_radius = inflation;
  return std::make_shared<Costmap>(grid, robot, params);
}

}  // namespace kinonav::test
