// kinonav bench: runs a benchmark experiment (YAML) through OMPL's benchmark harness, writes OMPL
// logs, one Planner Arena database, plots and summary tables. The work is done by the
// benchmarking layer; this file parses options and shows progress.

#include "CommandLine.h"

#include "kinonav/benchmarking/BenchmarkConfig.h"
#include "kinonav/benchmarking/BenchmarkExperiment.h"
#include "kinonav/benchmarking/BenchmarkReport.h"
#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/benchmarking/BenchmarkRunner.h"
#include "kinonav/benchmarking/BenchmarkSummary.h"
#include "kinonav/benchmarking/BenchmarkView.h"
#include "kinonav/benchmarking/Shard.h"
#include "kinonav/render/ViewerPage.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace kinonav::cli {
namespace {

constexpr const char* kDefaultBenchmark = "benchmarks/smoke.yaml";

std::string clock(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) seconds = 0.0;
  const long s = std::lround(seconds);
  char b[32];
  if (s >= 3600) std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  else std::snprintf(b, sizeof b, "%ld:%02ld", s / 60, s % 60);
  return b;
}

std::string quoteArgs(const std::vector<std::string>& args) {
  std::string s = "kinonav bench";
  for (const auto& a : args) s += " " + (a.find(' ') == std::string::npos ? a : "'" + a + "'");
  return s;
}

void printPlannerTable(const std::string& dbPath, const BenchmarkConfig& config) {
  const BenchmarkResults results = readBenchmarkDatabase(dbPath);
  std::printf("%-28s %6s %7s %7s %12s %12s %12s\n", "planner", "runs", "solved", "valid", "time med (s)",
              "cost (med)", "T (s, med)");
  for (const BenchmarkPlanner& p : config.planners) {
    const PlannerStatistics s = plannerStatistics(results, p.name);
    if (s.runs == 0) continue;
    std::printf("%-28s %6zu %6.0f%% %6.0f%% %12.3f %12.3f %12.3f\n", p.name.c_str(), s.runs, s.solvedPercent(),
                s.validPercent(), s.time_median, s.cost_median, s.duration_median);
  }
}

int runBench(const std::vector<std::string>& args) {
  CommandLine cl("bench", "kinonav bench [FILE.yaml] [--out DIR] [--shard I/N] [--runs K] [--time-limit S] [--merge]",
                 "Runs the benchmark experiment FILE.yaml (default benchmarks/smoke.yaml) with OMPL's benchmark\n"
                 "harness: every planner on every start/goal problem, each solution measured the same way\n"
                 "(executed duration, effort, kinodynamic cost, clearance, limits, collisions). Writes OMPL logs\n"
                 "to DIR/logs, merges them into one Planner Arena database DIR/<name>.db (ompl_benchmark_statistics)\n"
                 "with plots, the tables DIR/summary.md and DIR/summary.json and the viewer page DIR/view.html.\n"
                 "With --shard I/N only the problems whose index is I modulo N run (0 <= I < N) and only their logs\n"
                 "are written; merge all shards' logs afterwards with --merge (see docs/benchmarking.md).",
                 {{"out", "DIR", "output folder (default benchmark-results/<name>)"},
                  {"shard", "I/N", "run shard I of N of the problems; no database until --merge"},
                  {"runs", "K", "runs per planner and problem (overrides the file and every planner's own)"},
                  {"time-limit", "S", "time limit per run in seconds (overrides the file and every planner's own)"},
                  {"merge", "", "do not run: merge the logs in DIR/logs into the database and summaries"},
                  {"no-plots", "", "skip the PNG and PDF plots"},
                  {"no-html", "", "do not write DIR/view.html (the viewer page)"},
                  {"quiet", "", "no progress display even on a terminal"}},
                 "FILE.yaml");
  if (!cl.parse(args)) return kExitOk;
  if (cl.positional().size() > 1) cl.fail("expected one benchmark file, got " + std::to_string(cl.positional().size()));
  const std::string file = cl.positional().empty() ? dataPath(kDefaultBenchmark) : cl.positional().front();

  BenchmarkConfig config = BenchmarkConfig::fromYaml(file);
  if (cl.has("runs")) {
    const int runs = cl.integer("runs", 1);
    if (runs < 1) cl.fail("option '--runs' must be >= 1, got " + std::to_string(runs));
    config.overrideRuns(runs);
  }
  if (cl.has("time-limit")) config.overrideTimeLimit(cl.positiveNumber("time-limit", 1.0));
  const Shard shard = cl.has("shard") ? Shard::parse(cl.value("shard")) : Shard{};
  if (cl.has("merge") && cl.has("shard")) cl.fail("options '--merge' and '--shard' exclude each other");
  const std::string out = cl.valueOr("out", (std::filesystem::path("benchmark-results") / config.name).string());

  const BenchmarkExperiment experiment(std::move(config));
  const BenchmarkConfig& c = experiment.config();
  const bool terminal = ::isatty(2) && !cl.has("quiet");

  if (!cl.has("merge")) {
    BenchmarkRunOptions options;
    options.log_dir = benchmarkLogDirectory(out);
    options.shard = shard;
    if (terminal)
      options.progress = [](const BenchmarkProgress& p) {
        if (p.run_finished) return;
        std::fprintf(stderr, "\r\033[Kproblem %zu of %zu (#%zu)  %s run %d/%d  |  %zu/%zu runs, %s elapsed, ETA %s",
                     p.problem_position, p.problem_count, p.problem_index, p.planner.c_str(), p.run, p.runs,
                     p.runs_done, p.runs_total, clock(p.elapsed).c_str(), clock(p.eta).c_str());
        std::fflush(stderr);
      };
    const BenchmarkRunResult r = runBenchmark(experiment, options);
    if (terminal) std::fprintf(stderr, "\r\033[K");
    std::printf("%s: %zu problems%s, %zu runs in %s; %zu logs in %s\n", c.name.c_str(), r.problems,
                shard.isWhole() ? "" : (" (shard " + shard.toString() + ")").c_str(), r.runs, clock(r.seconds).c_str(),
                r.logs.size(), options.log_dir.c_str());
    if (!shard.isWhole()) {
      std::printf("merge all shards' logs with: kinonav bench %s --out %s --merge\n", file.c_str(), out.c_str());
      return kExitOk;
    }
  }

  BenchmarkReportOptions report;
  report.plots = !cl.has("no-plots");
  report.command = quoteArgs(args);
  const BenchmarkReportResult r = writeBenchmarkReport(experiment, out, report);
  for (const auto& w : r.warnings) std::fprintf(stderr, "kinonav bench: warning: %s\n", w.c_str());
  if (!r.missing_problems.empty())
    std::fprintf(stderr, "kinonav bench: warning: %zu of %zu problems have no (complete) logs yet\n",
                 r.missing_problems.size(), experiment.problems().size());
  if (!cl.has("no-html"))
    writeViewerPage(out + "/view.html", benchmarkViewJson(experiment, r.database, benchmarkLogDirectory(out)), "benchmark " + c.name);
  printPlannerTable(r.database, c);
  std::printf("database %s (%zu logs), summary %s", r.database.c_str(), r.logs.size(), r.summary_markdown.c_str());
  if (!r.plots.empty()) std::printf(", %zu plots", r.plots.size());
  if (!cl.has("no-html")) std::printf(", viewer %s/view.html", out.c_str());
  std::printf("\n");
  return kExitOk;
}

const CommandRegistrar registrar("bench", "benchmark planners on maps (OMPL logs, Planner Arena database, tables)",
                                 runBench);

}  // namespace
}  // namespace kinonav::cli
