#include "kinonav/planning/ControlSetup.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/common/Angles.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/OmniGoal.h"
#include "kinonav/planning/OmniPropagator.h"
#include "kinonav/planning/PlannerRegistry.h"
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
  const bool omni = params.model == PlanningModel::Omni;
  if (!omni && (params.footprint || params.escape_footprint))
    throw InputError(ps, "footprint", "the oriented footprint needs the omni model (the isotropic one has no yaw)");
  const OmniLimits limits = omni ? OmniLimits::fromRobot(robot) : OmniLimits{};
  const unsigned int n = omni ? 3 : 2;
  const double maxSpeed = omni ? limits.maxPlanarSpeed() : robot.max_vel_x;
  auto space = std::make_shared<ob::RealVectorStateSpace>(2 * n);
  ob::RealVectorBounds bounds(2 * n);
  bounds.setLow(0, grid.originX());
  bounds.setHigh(0, grid.originX() + grid.widthMeters());
  bounds.setLow(1, grid.originY());
  bounds.setHigh(1, grid.originY() + grid.heightMeters());
  for (unsigned int i = n; i < n + 2; ++i) {
    bounds.setLow(i, -maxSpeed);
    bounds.setHigh(i, maxSpeed);
  }
  if (omni) {
    bounds.setLow(2, -M_PI);
    bounds.setHigh(2, M_PI);
    bounds.setLow(5, -limits.max_vel_theta);
    bounds.setHigh(5, limits.max_vel_theta);
  }
  space->setBounds(bounds);
  auto controls = std::make_shared<oc::RealVectorControlSpace>(space, n);
  ob::RealVectorBounds cb(n);
  cb.setLow(-robot.acc_lim_x);
  cb.setHigh(robot.acc_lim_x);
  if (omni) {
    cb.setLow(1, -limits.acc_lim_y);
    cb.setHigh(1, limits.acc_lim_y);
    cb.setLow(2, -limits.acc_lim_theta);
    cb.setHigh(2, limits.acc_lim_theta);
  }
  controls->setBounds(cb);

  ControlSetup setup;
  setup.model = params.model;
  setup.costmap = costmap;
  setup.robot = robot;
  setup.max_speed = maxSpeed;
  setup.max_acceleration = robot.acc_lim_x;
  setup.simple = std::make_shared<oc::SimpleSetup>(controls);
  const oc::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  if (omni)
    si->setStatePropagator(std::make_shared<OmniPropagator>(si, limits));
  else
    si->setStatePropagator(std::make_shared<DoubleIntegratorPropagator>(si));
  DoubleIntegratorValidityOptions validity;
  validity.cost_threshold = params.cost_threshold;
  validity.max_speed = maxSpeed;
  validity.escape = params.escape;
  validity.footprint = params.footprint;
  validity.escape_footprint = params.escape_footprint;
  auto checker = std::make_shared<DoubleIntegratorValidityChecker>(si, costmap, validity);
  checker->setRobot(robot);  // for planners that need the robot (the TEB refinement)
  si->setStateValidityChecker(checker);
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
  ControlQuery q;
  q.start_x = sx;
  q.start_y = sy;
  q.start_vx = svx;
  q.start_vy = svy;
  // Omni without a heading: facing the direction of travel, or +x at rest.
  if (std::hypot(svx, svy) > 1e-9) q.start_yaw = std::atan2(svy, svx);
  q.goal_x = gx;
  q.goal_y = gy;
  q.position_tolerance = positionTolerance;
  q.velocity_tolerance = velocityTolerance;
  setQuery(q, source);
}

void ControlSetup::setQuery(const ControlQuery& q, const std::string& source) const {
  checkQuery(costmap->grid(), q.start_x, q.start_y, q.goal_x, q.goal_y, q.position_tolerance, source);
  // A start above the speed limit is allowed: Kinodynamic A* slows down from it.
  if (!std::isfinite(q.start_vx) || !std::isfinite(q.start_vy))
    throw InputError(source, "start velocity",
                     "must be finite, got (" + numberText(q.start_vx) + ", " + numberText(q.start_vy) + ")");
  if (!(q.velocity_tolerance > 0.0))
    throw InputError(source, "goal velocity tolerance", "must be > 0, got " + numberText(q.velocity_tolerance));
  const oc::SpaceInformationPtr& si = simple->getSpaceInformation();
  simple->getProblemDefinition()->clearStartStates();
  ob::ScopedState<ob::RealVectorStateSpace> start(si);
  if (model == PlanningModel::Isotropic) {
    start[0] = q.start_x;
    start[1] = q.start_y;
    start[2] = q.start_vx;
    start[3] = q.start_vy;
    simple->setStartState(start);
    simple->setGoal(std::make_shared<DoubleIntegratorGoal>(si, Eigen::Vector2d(q.goal_x, q.goal_y),
                                                           Eigen::Vector2d::Zero(), q.position_tolerance,
                                                           q.velocity_tolerance));
    return;
  }
  for (double v : {q.start_yaw, q.start_wz})
    if (!std::isfinite(v)) throw InputError(source, "start yaw / yaw rate", "must be finite, got " + numberText(v));
  if (q.goal_yaw && !std::isfinite(*q.goal_yaw))
    throw InputError(source, "goal yaw", "must be finite, got " + numberText(*q.goal_yaw));
  if (!(q.yaw_tolerance > 0.0))
    throw InputError(source, "goal yaw tolerance", "must be > 0, got " + numberText(q.yaw_tolerance));
  start[0] = q.start_x;
  start[1] = q.start_y;
  start[2] = normalizeAngle(q.start_yaw);
  start[3] = q.start_vx;
  start[4] = q.start_vy;
  start[5] = q.start_wz;
  simple->setStartState(start);
  OmniGoalSpec goal;
  goal.x = q.goal_x;
  goal.y = q.goal_y;
  goal.yaw_free = !q.goal_yaw.has_value();
  goal.yaw = q.goal_yaw.value_or(0.0);
  goal.position_tolerance = q.position_tolerance;
  goal.yaw_tolerance = q.yaw_tolerance;
  goal.velocity_tolerance = q.velocity_tolerance;
  goal.yaw_rate_tolerance = q.velocity_tolerance;
  simple->setGoal(std::make_shared<OmniGoal>(si, goal));
}

const char* toString(PlanningModel model) { return model == PlanningModel::Omni ? "omni" : "isotropic"; }

PlanningModel planningModelFromString(const std::string& text, const std::string& source, const std::string& field) {
  if (text == "omni") return PlanningModel::Omni;
  if (text == "isotropic") return PlanningModel::Isotropic;
  throw InputError(source, field, "unknown planning model '" + text + "' (available: isotropic, omni)");
}

PlanningModel takePlanningModel(std::map<std::string, std::string>& params, PlanningModel fallback,
                                const std::string& source) {
  const auto it = params.find("model");
  if (it == params.end() || it->second == "auto") {
    if (it != params.end()) params.erase(it);
    return fallback;
  }
  const PlanningModel model = planningModelFromString(it->second, source, "model");
  params.erase(it);
  return model;
}

ompl::base::PlannerPtr ControlSetup::allocatePlanner(const std::string& name,
                                                     const std::map<std::string, std::string>& params) const {
  return PlannerRegistry::instance().allocate(name, simple->getSpaceInformation(), params);
}

}  // namespace kinonav
