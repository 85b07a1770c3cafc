#pragma once
/// \file
/// OMPL benchmark logs into one Planner Arena SQLite database (OMPL's own converter,
/// ompl_benchmark_statistics from the ompl-demos package), and PNG plots from that database.

#include <string>
#include <vector>

namespace kinonav {

struct PlannerArenaOptions {
  bool pdf_plots = true;  ///< also the converter's PDF of every attribute (-p, needs matplotlib)
  std::string converter = "ompl_benchmark_statistics";
};

/// Converts \p logs into ONE database at \p dbPath (replacing it; written whole or not at all) with
/// the converter, and with pdf_plots its plots to \p dbPath with the extension ".pdf". Throws
/// std::runtime_error with the converter's output when it fails, std::invalid_argument when \p logs
/// is empty or \p dbPath does not end in ".db".
void buildPlannerArenaDatabase(const std::vector<std::string>& logs, const std::string& dbPath,
                               const PlannerArenaOptions& options = {});

/// Plots per planner from a Planner Arena database with python3 and matplotlib: planning time,
/// kinodynamic cost, effort, executed duration (box plots over the solved runs) and success (bars
/// of solved and valid runs), as "<prefix>_time.png", "_kinodynamic_cost.png", "_effort.png",
/// "_duration.png" and "_success.png". Returns the files written; throws std::runtime_error with
/// python's output when plotting fails.
std::vector<std::string> plotBenchmarkDatabase(const std::string& dbPath, const std::string& prefix);

}  // namespace kinonav
