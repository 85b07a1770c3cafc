// kinonav.load_plugin and kinonav.planners: planner plugin modules and the registry's planners.

#include "Bindings.h"

#include "kinonav/planning/PlannerRegistry.h"

#include <pybind11/stl.h>

namespace kinonav::python {

void bindPlugins(py::module_& m) {
  m.def(
      "load_plugin", [](const std::string& pathOrName) { return PlannerRegistry::instance().loadPlugin(pathOrName); },
      py::arg("path_or_name"),
      "Loads a planner plugin module (a path, or a bare name searched in KINONAV_PLUGIN_PATH and the install "
      "plugin directory) into the registry; returns the planner's name.");
  m.def(
      "add_plugin_directory", [](const std::string& dir) { PlannerRegistry::instance().addPluginDirectory(dir); },
      py::arg("dir"), "Adds a directory to the plugin search path for bare names.");
  m.def(
      "planners",
      []() {
        py::list out;
        const PlannerRegistry& registry = PlannerRegistry::instance();
        for (const std::string& name : registry.names()) {
          const PlannerEntry e = registry.entry(name);
          py::dict d;
          d["name"] = e.name, d["kind"] = toString(e.kind), d["description"] = e.description;
          d["origin"] = e.origin, d["version"] = e.version;
          out.append(d);
        }
        return out;
      },
      "The registry's planners: dicts with name, kind ('geometric'/'control'), description, origin, version.");
}

}  // namespace kinonav::python
