#pragma once
/// \file
/// Summary tables of a benchmark (`summary.md` and `summary.json` in the output folder): per
/// planner success, planning time, kinodynamic cost, effort and executed duration over all
/// problems and per problem, and the comparison with a reference planner (how long other planners
/// need to reach a comparable cost).

#include "kinonav/benchmarking/BenchmarkConfig.h"
#include "kinonav/benchmarking/BenchmarkResults.h"

#include <string>
#include <vector>

namespace kinonav {

/// Median of \p values (NaN when empty; NaNs are ignored).
double median(std::vector<double> values);
/// Percentile \p p in [0, 100] with linear interpolation between order statistics (numpy's
/// default); NaN when empty.
double percentile(std::vector<double> values, double p);

/// Statistics of one planner over a set of runs. Time statistics cover every run (a failed run
/// counts with the time it used); the solution measures cover the solved (exact) runs.
struct PlannerStatistics {
  std::string planner;
  std::size_t runs = 0, solved = 0, valid = 0;
  double time_median = 0.0, time_p95 = 0.0;
  double cost_median = 0.0, effort_median = 0.0, duration_median = 0.0, length_median = 0.0;
  double clearance_median = 0.0;
  double solvedPercent() const { return runs ? 100.0 * static_cast<double>(solved) / static_cast<double>(runs) : 0.0; }
  double validPercent() const { return runs ? 100.0 * static_cast<double>(valid) / static_cast<double>(runs) : 0.0; }
};

/// Statistics of \p planner's runs, of one problem when \p problem >= 0.
PlannerStatistics plannerStatistics(const BenchmarkResults& results, const std::string& planner, long problem = -1);

/// For one problem and one planner family (the configurations of one registry planner, by time
/// limit): the first configuration whose median cost is at most the tolerance above the
/// reference's (or below it), with at least half of its runs valid.
struct ComparableCost {
  long problem = -1;
  std::string family;            ///< registry planner name
  std::string reached_by;        ///< label of the first configuration within the tolerance ("" = none)
  double time_limit = 0.0;       ///< its time limit [s]
  double median_time = 0.0;      ///< its median planning time [s]
  double cost_ratio = 0.0;       ///< its median cost / the reference's (the best ratio when none reached)
  double speedup = 0.0;          ///< median_time / the reference's median time
  std::string best;              ///< label of the configuration with the best ratio (when none reached)
  double largest_time_limit = 0.0;
};

/// The comparison of every family with the configured reference, per problem (empty without a
/// reference or when the reference solved nothing).
std::vector<ComparableCost> comparableCosts(const BenchmarkResults& results, const BenchmarkConfig& config);

/// What summary.md says about how it was made.
struct SummaryContext {
  std::string command;                ///< the command line that produced the results
  std::vector<long> missing_problems;  ///< problems without logs (shards not merged yet)
};

/// summary.md: planner table, per-problem tables, the reference comparison.
std::string benchmarkSummaryMarkdown(const BenchmarkResults& results, const BenchmarkConfig& config,
                                     const SummaryContext& context);
/// summary.json: the same numbers for machines.
std::string benchmarkSummaryJson(const BenchmarkResults& results, const BenchmarkConfig& config,
                                 const SummaryContext& context);

}  // namespace kinonav
