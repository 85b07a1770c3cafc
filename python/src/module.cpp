// The kinonav extension module (imported as kinonav._kinonav; kinonav/__init__.py re-exports it).
// The library's InputError and NoSolutionError become Python exceptions with the same message.

#include "Bindings.h"

#include "kinonav/common/InputError.h"
#include "kinonav/pipeline/PipelinePlanners.h"

#include <ompl/util/Console.h>

PYBIND11_MODULE(_kinonav, m) {
  namespace py = pybind11;
  using namespace kinonav::python;
  kinonav::registerPipelinePlanners();  // teb_refine, geometric_teb_refine by name
  m.doc() = "kinonav: kinodynamic planning, TEB refinement, closed-loop simulation and benchmarks (C++ library)";
  // Bad input (file, field, value): a ValueError; no solution: a RuntimeError.
  static py::exception<kinonav::InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<kinonav::NoSolutionError> noSolutionError(m, "NoSolutionError", PyExc_RuntimeError);
  inputError.attr("__module__") = "kinonav";
  noSolutionError.attr("__module__") = "kinonav";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const kinonav::InputError& e) {
      inputError(e.what());
    } catch (const kinonav::NoSolutionError& e) {
      noSolutionError(e.what());
    }
  });
  // As the CLI: OMPL's warnings and errors only, unless the caller asks (set_log_level).
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  m.def(
      "set_log_level",
      [](const std::string& level) {
        if (level == "debug") ompl::msg::setLogLevel(ompl::msg::LOG_DEBUG);
        else if (level == "info") ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
        else if (level == "warn") ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        else if (level == "error") ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
        else if (level == "none") ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        else throw kinonav::InputError("set_log_level", "level", "expected debug, info, warn, error or none, got '" + level + "'");
      },
      py::arg("level"), "OMPL's log level: debug, info, warn (default), error or none.");

  registerTrajectoryDtype();
  bindRobot(m);
  bindMaps(m);
  bindPlanning(m);
  bindOptimization(m);
  bindSimulation(m);
  bindBench(m);
  bindPlugins(m);
}
