#include "kinonav/benchmarking/BenchmarkReport.h"

#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/benchmarking/BenchmarkRunner.h"
#include "kinonav/benchmarking/BenchmarkSummary.h"
#include "kinonav/benchmarking/PlannerArenaDatabase.h"
#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/InputError.h"

#include <filesystem>
#include <stdexcept>

namespace kinonav {

namespace fs = std::filesystem;

std::string benchmarkLogDirectory(const std::string& outDir) { return (fs::path(outDir) / "logs").string(); }

BenchmarkReportResult writeBenchmarkReport(const BenchmarkExperiment& experiment, const std::string& outDir,
                                           const BenchmarkReportOptions& options) {
  const BenchmarkConfig& config = experiment.config();
  const std::string logDir = benchmarkLogDirectory(outDir);
  const std::vector<PlannerGroup> groups = plannerGroups(config);
  BenchmarkReportResult result;
  for (const BenchmarkProblem& p : experiment.problems()) {
    bool complete = true;
    for (const PlannerGroup& g : groups) {
      const fs::path log = fs::path(logDir) / benchmarkLogName(config.name, p.index, g.index);
      if (fs::exists(log)) result.logs.push_back(log.string());
      else complete = false;
    }
    if (!complete) result.missing_problems.push_back(static_cast<long>(p.index));
  }
  if (result.logs.empty())
    throw InputError(logDir, "", "no benchmark logs of '" + config.name + "' (run the benchmark first)");

  ensureDirectory(outDir);
  result.database = (fs::path(outDir) / (config.name + ".db")).string();
  PlannerArenaOptions arena;
  arena.pdf_plots = options.plots;
  try {
    buildPlannerArenaDatabase(result.logs, result.database, arena);
  } catch (const std::runtime_error& e) {
    if (!arena.pdf_plots) throw;
    // The database matters more than the PDF: retry without plots.
    result.warnings.push_back(std::string("PDF plots failed, database built without them: ") + e.what());
    arena.pdf_plots = false;
    buildPlannerArenaDatabase(result.logs, result.database, arena);
  }
  if (arena.pdf_plots) {
    fs::path pdf(result.database);
    pdf.replace_extension(".pdf");
    if (fs::exists(pdf)) result.plots.push_back(pdf.string());
  }

  const BenchmarkResults results = readBenchmarkDatabase(result.database);
  SummaryContext context;
  context.command = options.command;
  context.missing_problems = result.missing_problems;
  result.summary_markdown = (fs::path(outDir) / "summary.md").string();
  result.summary_json = (fs::path(outDir) / "summary.json").string();
  writeFileAtomically(result.summary_markdown, benchmarkSummaryMarkdown(results, config, context));
  writeFileAtomically(result.summary_json, benchmarkSummaryJson(results, config, context));

  if (options.plots) {
    try {
      const auto pngs = plotBenchmarkDatabase(result.database, (fs::path(outDir) / config.name).string());
      result.plots.insert(result.plots.end(), pngs.begin(), pngs.end());
    } catch (const std::runtime_error& e) {
      result.warnings.push_back(std::string("PNG plots failed: ") + e.what());
    }
  }
  return result;
}

}  // namespace kinonav
