#pragma once
/// \file
/// kinonav's public surface for OMPL applications, in one include:
///
/// - maps: kinonav::loadMap(), OccupancyGrid, DistanceField, Costmap (Nav2 values, soft cost F of eq. 15-16);
/// - robots and trajectories: RobotModel (teb_local_planner parameter names), Trajectory;
/// - collision: FootprintChecker and the OMPL validity checkers for SE(2) and double-integrator states;
/// - planning: KinodynamicAStar and GridAStar (OMPL planners), the double-integrator propagator, goal
///   and objective, obvp() (eq. 9-11), the front end's problem (makeControlSetup) and its report
///   (PlanReport), time parameterization of geometric paths, conversion of control paths to
///   trajectories, PlannerRegistry (planners by name, Boost.DLL plugins);
/// - optimization: TebOptimizer (paper §IV: Timed Elastic Band post-optimizer with the
///   omnidirectional model) for any OMPL plan or kinonav::Trajectory, its config, task and report;
/// - pipeline: TebRefinePlanner ("plan with X, then refine with TEB": teb_refine, geometric_teb_refine;
///   call registerPipelinePlanners() to have the registry offer them by name) and planQuery().
///
/// Link `kinonav::kinonav` (CMake: `find_package(kinonav REQUIRED)`). Plugin authors also include
/// kinonav/planning/PluginApi.h; the driver bridge, navigation and rendering layers have their own
/// headers under kinonav/bridge, kinonav/navigation and kinonav/render.

#include "kinonav/common/InputError.h"

#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include "kinonav/map/Costmap.h"
#include "kinonav/map/DistanceField.h"
#include "kinonav/map/GridGeometry.h"
#include "kinonav/map/MapIO.h"
#include "kinonav/map/OccupancyGrid.h"

#include "kinonav/collision/DoubleIntegratorValidityChecker.h"
#include "kinonav/collision/FootprintChecker.h"
#include "kinonav/collision/SE2ValidityChecker.h"

#include "kinonav/planning/ControlSetup.h"
#include "kinonav/planning/DoubleIntegratorGoal.h"
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/KinodynamicObjective.h"
#include "kinonav/planning/Obvp.h"
#include "kinonav/planning/PlanReport.h"
#include "kinonav/planning/PlannerRegistry.h"
#include "kinonav/planning/TimeParameterization.h"
#include "kinonav/planning/TrajectoryConversion.h"

#include "kinonav/optimization/OmplPathConversion.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/optimization/TebReport.h"
#include "kinonav/optimization/TebTask.h"

#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/pipeline/TebRefinePlanner.h"
