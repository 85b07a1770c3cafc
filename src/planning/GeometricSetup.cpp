#include "kinonav/planning/GeometricSetup.h"

#include "kinonav/collision/GridMotionValidator.h"
#include "kinonav/collision/PointValidityChecker.h"
#include "kinonav/collision/SE2ValidityChecker.h"
#include "kinonav/common/InputError.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/QueryCheck.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>

#include <cmath>
#include <stdexcept>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace kinonav {

GeometricSetup makeGeometricSetup(std::shared_ptr<const Costmap> costmap, const RobotModel& robot,
                                  const GeometricSetupParams& params) {
  if (!costmap) throw std::invalid_argument("makeGeometricSetup: no costmap");
  if (params.cost_threshold < 1) throw InputError("geometric setup parameters", "cost_threshold", "must be in [1, 255], got 0");
  const OccupancyGrid& grid = costmap->grid();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, grid.originX());
  bounds.setHigh(0, grid.originX() + grid.widthMeters());
  bounds.setLow(1, grid.originY());
  bounds.setHigh(1, grid.originY() + grid.heightMeters());

  GeometricSetup setup;
  setup.costmap = costmap;
  setup.robot = robot;
  setup.space = params.space;
  setup.cost_threshold = params.cost_threshold;
  ob::StateSpacePtr space;
  if (params.space == GeometricSpace::SE2) {
    auto se2 = std::make_shared<ob::SE2StateSpace>();
    se2->setBounds(bounds);
    space = se2;
  } else {
    auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
    plane->setBounds(bounds);
    space = plane;
  }
  setup.simple = std::make_shared<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr& si = setup.simple->getSpaceInformation();
  if (params.space == GeometricSpace::SE2) {
    setup.footprint = params.footprint ? params.footprint : std::make_shared<FootprintChecker>(*costmap, robot);
    si->setStateValidityChecker(std::make_shared<SE2ValidityChecker>(si, setup.footprint, costmap));
  } else {
    auto checker = std::make_shared<PointValidityChecker>(si, costmap, params.cost_threshold);
    checker->setRobot(robot);  // for planners that need the robot (the TEB refinement)
    si->setStateValidityChecker(checker);
    si->setMotionValidator(std::make_shared<GridMotionValidator>(si));  // every cell a segment crosses
  }
  // OMPL's longest unchecked segment (resolution x maximum extent) = one costmap cell.
  si->setStateValidityCheckingResolution(costmap->resolution() / space->getMaximumExtent());
  return setup;
}

void GeometricSetup::setStartAndGoal(double sx, double sy, double syaw, double gx, double gy, double gyaw,
                                     double goalTolerance, const std::string& source) const {
  checkQuery(costmap->grid(), sx, sy, gx, gy, goalTolerance, source);
  if (!std::isfinite(syaw) || !std::isfinite(gyaw))
    throw InputError(source, "yaw", "must be finite, got " + numberText(syaw) + " and " + numberText(gyaw));
  const ob::SpaceInformationPtr& si = simple->getSpaceInformation();
  ob::ScopedState<> start(si), goal(si);
  if (space == GeometricSpace::SE2) {
    auto* s = start->as<ob::SE2StateSpace::StateType>();
    s->setXY(sx, sy);
    s->setYaw(syaw);
    auto* g = goal->as<ob::SE2StateSpace::StateType>();
    g->setXY(gx, gy);
    g->setYaw(gyaw);
  } else {
    start[0] = sx;
    start[1] = sy;
    goal[0] = gx;
    goal[1] = gy;
  }
  simple->getProblemDefinition()->clearStartStates();
  simple->setStartAndGoalStates(start, goal, goalTolerance);
}

ob::PlannerPtr GeometricSetup::allocatePlanner(const std::string& name,
                                               const std::map<std::string, std::string>& params) const {
  return PlannerRegistry::instance().allocate(name, simple->getSpaceInformation(), params);
}

}  // namespace kinonav
