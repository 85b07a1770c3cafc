// kinonav.simulate and kinonav.Run: a scenario in closed loop (global replanning, local TEB, lidar,
// simulated quadruped) in virtual time, run.json's content and the executed states.

#include "Bindings.h"

#include "kinonav/common/AtomicFile.h"
#include "kinonav/common/FileSystem.h"
#include "kinonav/common/InputError.h"
#include "kinonav/navigation/RunJson.h"
#include "kinonav/navigation/RunPictures.h"
#include "kinonav/navigation/ScenarioRunner.h"

#include <pybind11/stl.h>

#include <filesystem>

namespace kinonav::python {
namespace {

struct Run {
  ScenarioRun run;
  std::string scenario_path;
};

}  // namespace

void bindSimulation(py::module_& m) {
  py::class_<Run>(m, "Run", "The outcome of kinonav.simulate.")
      .def_property_readonly("report", [](const Run& r) { return parseJson(runJson(r.run, r.scenario_path)); },
                             "run.json's content as a dict")
      .def_property_readonly(
          "executed", [](py::object self) { return trajectoryView(self.cast<const Run&>().run.report.executed, self); },
          "the executed state at every command tick (structured array, run.csv's samples)")
      .def_property_readonly(
          "plans",
          [](py::object self) {
            py::list plans;
            for (const Trajectory& plan : self.cast<const Run&>().run.plans)
              if (!plan.empty()) plans.append(trajectoryView(plan, self));
            return plans;
          },
          "every adopted global plan (structured arrays)")
      .def_property_readonly("success", [](const Run& r) { return r.run.report.success; })
      .def(
          "write",
          [](const Run& r, const std::string& dir, bool pictures) {
            py::gil_scoped_release release;
            ensureDirectory(dir);
            writeFileAtomically(dir + "/run.json", runJson(r.run, r.scenario_path) + "\n");
            r.run.report.executed.writeCsv(dir + "/run.csv");
            if (pictures) {
              RunPictureInput input;
              input.world = &r.run.world;
              input.robot = &r.run.robot;
              input.report = &r.run.report;
              input.plans = &r.run.plans;
              input.goals = r.run.scenario.goals;
              input.start = r.run.scenario.start;
              const SimulationReport& report = r.run.report;
              input.title = std::filesystem::path(r.scenario_path).filename().string() + ": " + r.run.global_planner +
                            " + " + r.run.local_planner +
                            (report.success ? "" : report.arrived ? " (collision)" : " (not arrived)");
              writeRunPictures(input, dir);
            }
          },
          py::arg("dir"), py::arg("pictures") = true,
          "writes run.json and run.csv into dir (and run.png/.svg and the animation with pictures=True), as `kinonav simulate`");

  m.def(
      "simulate",
      [](const std::string& scenarioPath, const std::optional<std::string>& planner,
         const std::optional<std::string>& localPlanner, const std::optional<std::string>& robot,
         std::optional<double> timeLimit, std::optional<long long> seed, double framePeriod) {
        const std::string source = "kinonav.simulate";
        if (framePeriod < 0.0)
          throw InputError(source, "frame_period", "must be >= 0, got " + std::to_string(framePeriod));
        auto result = std::make_unique<Run>();
        result->scenario_path = scenarioPath;
        py::gil_scoped_release release;
        Scenario scenario = Scenario::fromYaml(scenarioPath);
        if (planner) scenario.planner.name = *planner;
        if (localPlanner) {
          if (*localPlanner != "teb" && *localPlanner != "none")
            throw InputError(source, "local_planner", "expected 'teb' or 'none', got '" + *localPlanner + "'");
          scenario.local.kind = *localPlanner;
        }
        if (robot) {
          if (!isRegularFile(*robot)) throw InputError(source, "robot", "no such file '" + *robot + "'");
          scenario.robot_path = *robot;
        }
        if (timeLimit) {
          if (!(*timeLimit > 0.0)) throw InputError(source, "time_limit", "must be > 0, got " + std::to_string(*timeLimit));
          scenario.time_limit = *timeLimit;
        }
        if (seed) {
          if (*seed < 0) throw InputError(source, "seed", "must be >= 0, got " + std::to_string(*seed));
          scenario.seed = static_cast<std::uint64_t>(*seed);
        }
        ScenarioRunOptions options;
        options.frame_period = framePeriod;
        result->run = runScenario(scenario, options);
        return result;
      },
      py::arg("scenario"), py::kw_only(), py::arg("planner") = py::none(), py::arg("local_planner") = py::none(),
      py::arg("robot") = py::none(), py::arg("time_limit") = py::none(), py::arg("seed") = py::none(),
      py::arg("frame_period") = 0.0,
      R"(Runs a scenario file in closed loop in virtual time, as `kinonav simulate` does (overrides as its
options: planner, local_planner 'teb'|'none', robot file, time_limit [s], seed). frame_period > 0
records animation frames for Run.write. The GIL is released while simulating.)");
}

}  // namespace kinonav::python
