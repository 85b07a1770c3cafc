// Planner plugin module: kinonav::KinodynamicAStar as "kinodynamic_astar".
#include "kinonav/planning/DoubleIntegratorPropagator.h"
#include "kinonav/planning/KinodynamicAStar.h"
#include "kinonav/planning/PluginApi.h"

#include <ompl/control/SpaceInformation.h>

namespace {

kinonav::plugin::PlannerPluginInfo kinodynamicAStarPlugin() {
  kinonav::plugin::PlannerPluginInfo info;
  info.name = "kinodynamic_astar";
  info.version = "1.0.0";
  info.kind = kinonav::PlannerKind::Control;
  info.description =
      "kinonav: Kinodynamic A* over a double integrator (paper section III): constant-acceleration primitives, "
      "OBVP heuristic (eq. 9-11), soft collision cost (eq. 13-19)";
  info.parameters = {
      {"tau", "duration of a motion primitive [s]", "0.05:0.05:2.0"},
      {"mu", "acceleration steps per side of 0 on each axis", "1:1:6"},
      {"rho", "time weight rho (without a KinodynamicObjective)", "0.01:0.01:100.0"},
      {"rho_c", "soft collision weight rho_c", "0.0:0.1:100.0"},
      {"lambda_heuristic", "heuristic weight lambda (1 = admissible)", "0.0:0.1:10.0"},
      {"resolution", "position cell size of the closed set", "0.01:0.01:2.0"},
      {"velocity_resolution", "velocity cell size (0 = position only, < 0 = one lattice step)", "-1.0:0.05:2.0"},
      {"max_expansions", "expansion budget", "1:1000:10000000"},
      {"shot_distance", "try the OBVP shot within this distance of the goal", "0.0:0.5:50.0"},
      {"goal_tolerance", "accept states this close to the goal (0 = the goal's own test)", "0.0:0.05:5.0"},
      {"collision_resolution", "largest distance between validity checks", "0.0:0.01:1.0"},
      {"max_speed", "bound on |v| (0 = per-axis bounds only)", "0.0:0.05:10.0"},
      {"max_start_acceleration_jump", "largest acceleration change at t = 0 when replanning", "-1.0:0.05:10.0"},
  };
  info.allocate = [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
    return std::make_shared<kinonav::KinodynamicAStar>(std::dynamic_pointer_cast<ompl::control::SpaceInformation>(si));
  };
  info.requirement = [](const ompl::base::SpaceInformationPtr& si) -> std::string {
    try {
      kinonav::doubleIntegratorDimension(dynamic_cast<const ompl::control::SpaceInformation&>(*si));
    } catch (const std::exception& e) {
      return std::string("needs a double-integrator problem: ") + e.what();
    }
    return "";
  };
  return info;
}

}  // namespace

KINONAV_PLANNER_PLUGIN(kinodynamicAStarPlugin)
