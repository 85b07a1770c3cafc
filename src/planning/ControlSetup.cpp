#include "kinonav/planning/ControlSetup.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/QueryCheck.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/control/spaces/RealVectorControlSpace.h>

#include <cmath>

namespace ob = ompl::base;
namespace oc = ompl::control;

namespace kinonav {

ControlSetup makeControlSetup(std::shared_ptr<const Costmap> costmap, const RobotModel& robot,
                              const ControlSetupParams& params) {
  if (!costmap) throw std::invalid_argument("makeControlSetup: no costmap");
  const std::string source = robot.source.empty() ? "robot '" + robot.name + "'" : robot.source;
  if (!(robot.max_vel_x > 0.0) || !std::isfinite(robot.max_vel_x))
    throw InputError(source, "max_vel_x", "must be > 0 for kinodynamic planning, got " + numberText(robot.max_vel_x));
  if (!(robot.acc_lim_x > 0.0) || !std::isfinite(robot.acc_lim_x))
    throw InputError(source, "acc_lim_x", "must be > 0 for kinodynamic planning, got " + numberText(robot.acc_lim_x));
  const char* ps = "control setup parameters";
  if (!(params.rho > 0.0) || !std::isfinite(params.rho)) throw InputError(ps, "rho", "must be > 0, got " + numberText(params.rho));
  if (!(params.rho_c >= 0.0) || !std::isfinite(params.rho_c))
    throw InputError(ps, "rho_c", "must be >= 0, got " + numberText(params.rho_c));
  if (!(params.propagation_step > 0.0) || !std::isfinite(params.propagation_step))
    throw InputError(ps, "propagation_step", "must be > 0, got " + numberText(params.propagation_step));
  if (params.min_control_steps < 1 || params.max_control_steps < params.min_control_steps)
    throw InputError(ps, "max_control_steps", "need 1 <= min_control_steps <= max_control_steps");
  if (params.cost_threshold < 1) throw InputError(ps, "cost_threshold", "must be in [1, 255], got 0");

  const OccupancyGrid& grid = costmap->grid();
  auto space = std::make_shared<ob::RealVectorStateSpace>(4);
  ob::RealVectorBounds bounds(4);
  bounds.setLow(0, grid.originX());
  bounds.setHigh(0, grid.originX() + grid.widthMeters());
  bounds.setLow(1, grid.originY());
  bounds.setHigh(1, grid.originY() + grid.heightMeters());
  for (int i = 2; i < 4; ++i) {
    bounds.setLow(i, -robot.max_vel_x);
    bounds.setHigh(i, robot.max_vel_x);
  }
  space->setBounds(bounds);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, 2);
  ob::RealVectorBounds cb(2);
  cb.setLow(-robot.acc_lim_x);
  cb.setHigh(robot.acc_lim_x);
  controls->setBounds(cb);

  ControlSetup setup;
  setup.costmap = costmap;
  setup.max_speed = robot.max_vel_x;
  setup.max_acceleration = robot.acc_lim_x;
  setup.simple = std::make_shared<oc::SimpleSetup>(controls);
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  si->setStatePropagator(std::make_shared<DoubleIntegratorPropagator>(si));
  DoubleIntegratorValidityOptions validity;
  validity.cost_threshold = params.cost_threshold;
  validity.max_speed = robot.max_vel_x;
  si->setStateValidityChecker(std::make_shared<DoubleIntegratorValidityChecker>(si, costmap, validity));
  // OMPL's longest unchecked segment (resolution x maximum extent) = one costmap cell.
  si->setStateValidityCheckingResolution(costmap->resolution() / space->getMaximumExtent());
  si->setPropagationStepSize(params.propagation_step);
  si->setMinMaxControlDuration(params.min_control_steps, params.max_control_steps);
  setup.objective = std::make_shared<KinodynamicObjective>(si, params.rho, params.rho_c, costmap);
  setup.simple->setOptimizationObjective(setup.objective);
  return setup;
}

void ControlSetup::setStartAndGoal(double sx, double sy, double svx, double svy, double gx, double gy,
                                   double positionTolerance, double velocityTolerance,
                                   const std::string& source) const {
  checkQuery(costmap->grid(), sx, sy, gx, gy, positionTolerance, source);
  // A start above the speed limit is allowed: Kinodynamic A* slows down from it.
  if (!std::isfinite(svx) || !std::isfinite(svy))
    throw InputError(source, "start velocity", "must be finite, got (" + numberText(svx) + ", " + numberText(svy) + ")");
  if (!(velocityTolerance > 0.0))
    throw InputError(source, "goal velocity tolerance", "must be > 0, got " + numberText(velocityTolerance));
  const oc::SpaceInformationPtr& si = simple->getSpaceInformation();
  ob::ScopedState<ob::RealVectorStateSpace> start(si);
  start[0] = sx;
  start[1] = sy;
  start[2] = svx;
  start[3] = svy;
  simple->getProblemDefinition()->clearStartStates();
  simple->setStartState(start);
  simple->setGoal(std::make_shared<DoubleIntegratorGoal>(si, Eigen::Vector2d(gx, gy), Eigen::Vector2d::Zero(),
                                                         positionTolerance, velocityTolerance));
}

void ControlSetup::configure(KinodynamicAStar& planner) const {
  planner.setMaxSpeed(max_speed);
  planner.setCollisionResolution(costmap->resolution());
}

}  // namespace kinonav
