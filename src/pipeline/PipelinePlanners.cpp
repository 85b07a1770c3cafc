#include "kinonav/pipeline/PipelinePlanners.h"

#include "kinonav/pipeline/TebRefinePlanner.h"
#include "kinonav/planning/PlannerRegistry.h"

#include <memory>
#include <vector>

namespace kinonav {

void registerPipelinePlanners() {
  PlannerRegistry::addBuiltinRegistrar("pipeline", [] {
    // Plan with an inner planner, then refine with TEB: one entry per kind of problem.
    std::vector<PlannerEntry> entries;
    for (const PlannerKind kind : {PlannerKind::Control, PlannerKind::Geometric}) {
      const TebRefineVariant v = tebRefineVariant(kind);
      PlannerEntry e;
      e.name = v.name;
      e.kind = kind;
      e.description = v.description;
      e.allocate = [v](const ompl::base::SpaceInformationPtr& si) -> ompl::base::PlannerPtr {
        return std::make_shared<TebRefinePlanner>(si, v.default_inner, v.name);
      };
      e.requirement = TebRefinePlanner::requirement;
      entries.push_back(std::move(e));
    }
    return entries;
  });
}

}  // namespace kinonav
