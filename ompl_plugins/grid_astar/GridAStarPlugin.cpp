// Planner plugin module: kinonav::GridAStar as "grid_astar".
#include "kinonav/planning/GridAStar.h"
#include "kinonav/planning/PluginApi.h"

namespace {

kinonav::plugin::PlannerPluginInfo gridAStarPlugin() {
  kinonav::plugin::PlannerPluginInfo info;
  info.name = "grid_astar";
  info.version = "1.0.0";
  info.kind = kinonav::PlannerKind::Geometric;
  info.description =
      "kinonav: 8-connected grid A* (octile heuristic, no corner cutting, optional costmap weighting) on SE(2) or R^2";
  info.parameters = {
      {"cost_weight", "w in step cost x (1 + w cost/252), with a costmap", "0.:1.:100."},
      {"resolution", "cell side [m] without a costmap; 0 = longest valid segment length", "0.:0.01:1."},
      {"check_motions", "also check every move with the motion validator", "0,1"},
  };
  info.allocate = [](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
    return std::make_shared<kinonav::GridAStar>(si);
  };
  info.requirement = [](const ompl::base::SpaceInformationPtr& si) {
    std::string why;
    return kinonav::GridAStar::supports(si, &why) ? std::string() : why;
  };
  return info;
}

}  // namespace

KINONAV_PLANNER_PLUGIN(gridAStarPlugin)
