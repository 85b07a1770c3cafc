#pragma once
/// \file
/// The viewer's data for a benchmark (`kinonav bench`), read from its Planner Arena database: per
/// problem and planner every run's planning time, success, validity and cost columns (the viewer
/// draws them as box plots), the anytime planners' cost-over-time progress where the database has
/// it, and each problem's map with its start, its goal and each planner's solutions (from the
/// "<log>.paths.json" files the runner writes beside its logs, when \p logDir has them). Planners that never solved a problem show
/// as 0 % with no cost, not as a gap.

#include "kinonav/benchmarking/BenchmarkExperiment.h"

#include <string>

namespace kinonav {

/// {"kind": "benchmark", "title", "name", "planners", "maps": [map, ...], "problems": [{"index",
///  "map", "map_index", "start", "goal", "runs": {planner: [{"time", "solved", "valid", "duration",
///  "effort", "kinodynamic_cost", "path_length", "min_clearance"}, ...]}, "progress": {planner:
///  [[[t, cost], ...] per run]}, "solutions": {planner: [{"x", "y"} or null per run]}}], "host",
///  "cpu", "date", "version"} as JSON text. Throws std::runtime_error naming \p dbPath when it is
/// not a kinonav benchmark database, or naming a paths file that is not valid JSON.
std::string benchmarkViewJson(const BenchmarkExperiment& experiment, const std::string& dbPath,
                              const std::string& logDir = "");

}  // namespace kinonav
