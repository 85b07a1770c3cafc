// Planner plugin module: kinonav::TebRefinePlanner, "plan with the inner planner, then refine with
// TEB", as "teb_refine" (control problems) or "geometric_teb_refine" (built with
// KINONAV_TEB_REFINE_GEOMETRIC=1). The inner planner comes from this module's own registry: kinonav's
// and OMPL's built-in planners.
#include "kinonav/pipeline/PipelinePlanners.h"
#include "kinonav/pipeline/TebRefinePlanner.h"
#include "kinonav/planning/PluginApi.h"

namespace {

kinonav::plugin::PlannerPluginInfo tebRefinePlugin() {
  kinonav::registerPipelinePlanners();  // the module's own registry offers the refine planners too
  const kinonav::TebRefineVariant variant =
      kinonav::tebRefineVariant(KINONAV_TEB_REFINE_GEOMETRIC ? kinonav::PlannerKind::Geometric : kinonav::PlannerKind::Control);
  kinonav::plugin::PlannerPluginInfo info;
  info.name = variant.name;
  info.version = "1.0.0";
  info.kind = variant.kind;
  info.description = variant.description;
  info.parameters = {
      {"inner", "registry name of the planner to refine (its parameters follow as inner.NAME)", ""},
      {"robot", "robot YAML file (limits, footprint) the trajectory is refined for", ""},
      {"limit_tolerance", "largest relative excess of a robot limit the refined path may have", "0.:1e-6:0.1"},
      {"segment_duration", "control paths: duration of each constant acceleration [s]", "0.01:0.01:1."},
      {"tracking_tolerance", "control paths: largest distance from the refined trajectory [m]", "0.:0.01:1."},
      {"model", "TEB model: auto, omni or diff", ""},
      {"<TebConfig field>", "every TEB parameter by its name (dt_ref, weight_obstacle, time_budget, ...)", ""},
  };
  info.allocate = [variant](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
    return std::make_shared<kinonav::TebRefinePlanner>(si, variant.default_inner, variant.name);
  };
  info.requirement = kinonav::TebRefinePlanner::requirement;
  return info;
}

}  // namespace

KINONAV_PLANNER_PLUGIN(tebRefinePlugin)
