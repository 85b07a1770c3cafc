// kinonav.benchmark: a benchmark file through OMPL's benchmark harness (as `kinonav bench`): logs,
// the Planner Arena database, summaries, and per-planner statistics as a dict.

#include "Bindings.h"

#include "kinonav/benchmarking/BenchmarkConfig.h"
#include "kinonav/benchmarking/BenchmarkExperiment.h"
#include "kinonav/benchmarking/BenchmarkReport.h"
#include "kinonav/benchmarking/BenchmarkResults.h"
#include "kinonav/benchmarking/BenchmarkRunner.h"
#include "kinonav/benchmarking/BenchmarkSummary.h"
#include "kinonav/common/InputError.h"

#include <pybind11/stl.h>

namespace kinonav::python {

void bindBench(py::module_& m) {
  m.def(
      "benchmark",
      [](const std::string& file, const std::string& out, std::optional<int> runs, std::optional<double> timeLimit,
         bool plots) {
        const std::string source = "kinonav.benchmark";
        BenchmarkConfig config = BenchmarkConfig::fromYaml(file);
        if (runs) {
          if (*runs < 1) throw InputError(source, "runs", "must be >= 1, got " + std::to_string(*runs));
          config.overrideRuns(*runs);
        }
        if (timeLimit) {
          if (!(*timeLimit > 0.0)) throw InputError(source, "time_limit", "must be > 0, got " + std::to_string(*timeLimit));
          config.overrideTimeLimit(*timeLimit);
        }
        BenchmarkRunResult run;
        BenchmarkReportResult report;
        BenchmarkResults results;
        std::vector<PlannerStatistics> statistics;
        {
          py::gil_scoped_release release;
          const BenchmarkExperiment experiment(std::move(config));
          BenchmarkRunOptions options;
          options.log_dir = benchmarkLogDirectory(out);
          run = runBenchmark(experiment, options);
          BenchmarkReportOptions reportOptions;
          reportOptions.plots = plots;
          reportOptions.command = "kinonav.benchmark('" + file + "', '" + out + "')";
          report = writeBenchmarkReport(experiment, out, reportOptions);
          results = readBenchmarkDatabase(report.database);
          for (const BenchmarkPlanner& p : experiment.config().planners) {
            const PlannerStatistics s = plannerStatistics(results, p.name);
            if (s.runs > 0) statistics.push_back(s);
          }
        }
        py::dict planners;
        for (const PlannerStatistics& s : statistics) {
          py::dict d;
          d["runs"] = s.runs, d["solved"] = s.solved, d["valid"] = s.valid;
          d["solved_percent"] = s.solvedPercent(), d["valid_percent"] = s.validPercent();
          d["time_median"] = s.time_median, d["time_p95"] = s.time_p95, d["cost_median"] = s.cost_median;
          d["effort_median"] = s.effort_median, d["duration_median"] = s.duration_median;
          d["length_median"] = s.length_median, d["clearance_median"] = s.clearance_median;
          planners[py::str(s.planner)] = d;
        }
        py::dict d;
        d["problems"] = run.problems, d["runs"] = run.runs, d["seconds"] = run.seconds, d["logs"] = run.logs;
        d["database"] = report.database, d["summary_markdown"] = report.summary_markdown;
        d["summary_json"] = report.summary_json, d["plots"] = report.plots, d["warnings"] = report.warnings;
        d["planners"] = planners;
        return d;
      },
      py::arg("file"), py::arg("out"), py::kw_only(), py::arg("runs") = py::none(), py::arg("time_limit") = py::none(),
      py::arg("plots") = false,
      R"(Runs a benchmark file (YAML) as `kinonav bench FILE --out OUT` does: OMPL logs in OUT/logs, the
Planner Arena database, summary.md/.json (and plots with plots=True). runs and time_limit override
the file's. Returns a dict: problems, runs, seconds, logs, database, summary_markdown,
summary_json, plots, warnings and planners {name: {runs, solved, valid, solved_percent,
valid_percent, time_median, time_p95, cost_median, effort_median, duration_median,
length_median, clearance_median}}. The GIL is released while benchmarking.)");
}

}  // namespace kinonav::python
