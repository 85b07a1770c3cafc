#pragma once
/// \file
/// The pipeline layer's planners in the PlannerRegistry: `teb_refine` and `geometric_teb_refine`
/// (TebRefinePlanner, one entry per kind of problem).

namespace kinonav {

/// Adds `teb_refine` and `geometric_teb_refine` to the registry's built-ins
/// (PlannerRegistry::addBuiltinRegistrar: PlannerRegistry::instance() and every registry made with
/// built-ins afterwards). Idempotent and thread-safe; every user of the refine planner by name calls it
/// (the CLI, planQuery(), benchmarking, navigation, the Python module, the teb_refine plugins), since
/// a static initialiser in a static library may be dropped by the linker.
void registerPipelinePlanners();

}  // namespace kinonav
