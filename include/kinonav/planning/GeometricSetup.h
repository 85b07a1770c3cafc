#pragma once
/// \file
/// A geometric OMPL problem for one of our robots on a costmap: the plane (R^2, the robot's centre
/// on the inflated costmap, as the front end's hard constraint) or SE(2) (the full footprint at
/// each pose). What `grid_astar`, `rrtstar`, `prmstar` and OMPL's other geometric planners solve;
/// their paths get timed afterwards (TimeParameterization).

#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cstdint>
#include <map>
#include <memory>
#include <string>

namespace kinonav {

enum class GeometricSpace {
  Plane,  ///< RealVectorStateSpace(2) with PointValidityChecker (centre cost < threshold)
  SE2     ///< SE2StateSpace with SE2ValidityChecker (footprint at the pose's yaw)
};

struct GeometricSetupParams {
  GeometricSpace space = GeometricSpace::Plane;
  /// Plane: the centre's cell cost must be below this (253 = inscribed).
  std::uint8_t cost_threshold = costs::kInscribed;
  /// SE2: the footprint checker to use (built from the costmap and robot when null).
  std::shared_ptr<const FootprintChecker> footprint;
};

/// A SimpleSetup and the pieces callers need to see. The same interface as ControlSetup: the
/// problem (simple, costmap, robot), its start and goal, and planners by name that are ready to
/// solve it (each takes what it needs from the problem in setup(), see ProblemContext).
struct GeometricSetup {
  ompl::geometric::SimpleSetupPtr simple;
  std::shared_ptr<const Costmap> costmap;
  RobotModel robot;  ///< the robot the problem is for (also in the validity checker's ProblemContext)
  std::shared_ptr<const FootprintChecker> footprint;  ///< SE2 only
  GeometricSpace space = GeometricSpace::Plane;
  std::uint8_t cost_threshold = costs::kInscribed;

  /// Start and goal poses (yaw used on SE(2) only), the goal reached within \p goalTolerance in
  /// the space's distance (metres in the plane; SE(2) adds the yaw difference). Positions outside
  /// the map are InputErrors naming \p source.
  void setStartAndGoal(double sx, double sy, double syaw, double gx, double gy, double gyaw, double goalTolerance = 0.1,
                       const std::string& source = "start/goal") const;
  /// Planner \p name from PlannerRegistry::instance() for this problem with \p params applied
  /// (InputErrors as PlannerRegistry::allocate). Not set on `simple`. A GridAStar, for one, takes
  /// its grid from the problem: the costmap's cells in the plane at threshold 253, else cells of
  /// the costmap's resolution checked by the validity checker (the footprint on SE(2)).
  ompl::base::PlannerPtr allocatePlanner(const std::string& name,
                                         const std::map<std::string, std::string>& params = {}) const;
};

/// Builds the problem: bounds = the map's extent, the validity checker of \p params.space and a
/// state validity checking resolution that makes OMPL's longest unchecked segment one costmap
/// cell. The optimization objective stays OMPL's default (path length). No planner is set.
GeometricSetup makeGeometricSetup(std::shared_ptr<const Costmap> costmap, const RobotModel& robot,
                                  const GeometricSetupParams& params = {});

}  // namespace kinonav
