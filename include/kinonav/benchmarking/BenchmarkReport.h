#pragma once
/// \file
/// The output folder of a benchmark: its logs (`<out>/logs/*.log`, from one run or several shards)
/// merged into one Planner Arena database `<out>/<name>.db` with plots and the summary tables
/// `<out>/summary.md` and `<out>/summary.json`.

#include "kinonav/benchmarking/BenchmarkExperiment.h"

#include <string>
#include <vector>

namespace kinonav {

struct BenchmarkReportOptions {
  bool plots = true;    ///< PNG plots and the converter's PDF
  std::string command;  ///< the command line, quoted in summary.md
};

struct BenchmarkReportResult {
  std::string database, summary_markdown, summary_json;
  std::vector<std::string> plots;
  std::vector<std::string> logs;        ///< logs merged
  std::vector<long> missing_problems;   ///< problems without every log of theirs
  std::vector<std::string> warnings;    ///< plotting problems (the database and summary still exist)
};

/// `<out>/logs`.
std::string benchmarkLogDirectory(const std::string& outDir);

/// Merges the logs the experiment expects (every problem x planner group, see benchmarkLogName)
/// that exist in benchmarkLogDirectory(outDir) into one database and writes plots and summaries;
/// problems with missing logs are listed (in the result and in summary.md). Throws InputError when
/// no log exists, std::runtime_error when the converter fails.
BenchmarkReportResult writeBenchmarkReport(const BenchmarkExperiment& experiment, const std::string& outDir,
                                           const BenchmarkReportOptions& options = {});

}  // namespace kinonav
