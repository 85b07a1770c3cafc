// kinonav.plan and kinonav.Plan: one planning query with any registry planner (the library's
// planQuery, as `kinonav plan` runs it), its trajectory as a NumPy structured array and plan.json's dict.

#include "Bindings.h"

#include "kinonav/common/InputError.h"
#include "kinonav/optimization/TebConfig.h"
#include "kinonav/pipeline/PlanQuery.h"

#include <pybind11/stl.h>

#include <array>

namespace kinonav::python {
namespace {

struct Plan {
  PlanOutcome outcome;
};

std::vector<double> numbers(const py::object& sequence, const char* field) {
  try {
    return sequence.cast<std::vector<double>>();
  } catch (const py::cast_error&) {
    throw InputError("kinonav.plan", field, "expected a sequence of numbers, got " + py::repr(sequence).cast<std::string>());
  }
}

/// Via points: (x, y[, yaw[, dwell]]) each.
std::vector<ViaPoint> viaPoints(const py::object& via) {
  std::vector<ViaPoint> out;
  if (via.is_none()) return out;
  for (const py::handle item : via) {
    const std::vector<double> v = numbers(py::reinterpret_borrow<py::object>(item), "via");
    if (v.size() < 2 || v.size() > 4)
      throw InputError("kinonav.plan", "via", "each via point is (x, y[, yaw[, dwell]]), got " +
                                                   py::repr(item).cast<std::string>());
    ViaPoint p;
    p.x = v[0], p.y = v[1];
    if (v.size() >= 3) p.yaw = v[2];
    if (v.size() == 4) p.dwell = v[3];
    if (p.dwell < 0.0) throw InputError("kinonav.plan", "via", "dwell must be >= 0, got " + std::to_string(p.dwell));
    out.push_back(p);
  }
  return out;
}

}  // namespace

/// TEB configuration from a model name (auto, omni, diff) and parameters; InputError naming \p source.
TebConfig tebConfigFrom(const std::string& model, const py::dict& params, const std::string& source) {
  TebConfig config;
  config.set("model", model, source);
  for (const auto& [key, value] : parameterStrings(params)) config.set(key, value, source);
  config.validate(source);
  return config;
}

void bindPlanning(py::module_& m) {
  py::class_<Plan>(m, "Plan", "The outcome of kinonav.plan: trajectory (structured array) and report (plan.json).")
      .def_property_readonly(
          "trajectory", [](py::object self) { return trajectoryView(self.cast<const Plan&>().outcome.report.trajectory, self); },
          "structured array (t, x, y, yaw, vx, vy, wz, ax, ay): trajectory.csv's samples, a read-only view")
      .def_property_readonly("report", [](const Plan& p) { return parseJson(planJson(p.outcome)); },
                             "plan.json's content as a dict")
      .def_property_readonly(
          "front_end",
          [](py::object self) -> py::object {
            const Plan& p = self.cast<const Plan&>();
            if (!p.outcome.teb) return py::none();
            return trajectoryView(p.outcome.front_end, self);
          },
          "with optimize='teb': the front end's trajectory before refinement (else None)")
      .def_property_readonly("tree",
                             [](const Plan& p) {
                               std::vector<std::array<double, 4>> segments;
                               for (const auto& line : p.outcome.report.tree)
                                 for (std::size_t i = 1; i < line.size(); ++i)
                                   segments.push_back({line[i - 1].x(), line[i - 1].y(), line[i].x(), line[i].y()});
                               py::array_t<double> a({static_cast<py::ssize_t>(segments.size()), py::ssize_t{4}});
                               auto v = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < segments.size(); ++i)
                                 for (int k = 0; k < 4; ++k) v(i, k) = segments[i][k];
                               return a;
                             },
                             "the search tree's edges as an (N, 4) array of x0, y0, x1, y1 [m]")
      .def_property_readonly("status", [](const Plan& p) { return p.outcome.report.status; })
      .def(
          "write_csv", [](const Plan& p, const std::string& path) { p.outcome.report.trajectory.writeCsv(path); },
          py::arg("path"), "writes the trajectory as trajectory.csv (same format as the CLI)")
      .def(
          "write_json",
          [](const Plan& p, const std::string& path) {
            py::module_::import("pathlib").attr("Path")(path).attr("write_text")(planJson(p.outcome) + "\n");
          },
          py::arg("path"), "writes plan.json (same format as the CLI)");

  m.def(
      "plan",
      [](const py::object& map, const RobotModel& robot, const py::object& start, const py::object& goal,
         const std::string& planner, const py::dict& params, double timeLimit, double goalTolerance, double rho,
         double rhoC, const std::optional<std::string>& model, const std::string& space, const py::object& via,
         const std::optional<std::string>& optimize, const std::string& tebModel, const py::dict& tebParams,
         const std::string& hardConstraint, double hardMargin) {
        PlanQuery q;
        q.source = "kinonav.plan";
        q.start = numbers(start, "start");
        q.goal = numbers(goal, "goal");
        q.planner = planner;
        q.params = parameterStrings(params);
        q.time_limit = timeLimit;
        q.goal_tolerance = goalTolerance;
        q.rho = rho;
        q.rho_c = rhoC;
        if (model) q.model = planningModelFromString(*model, q.source, "model");
        if (space == "se2") q.space = GeometricSpace::SE2;
        else if (space != "plane")
          throw InputError(q.source, "space", "expected 'plane' or 'se2', got '" + space + "'");
        q.hard_constraint = hardConstraintFromString(hardConstraint, q.source, "hard_constraint");
        q.hard_margin = hardMargin;
        q.via = viaPoints(via);
        if (optimize && *optimize == "teb") q.teb = tebConfigFrom(tebModel, tebParams, "kinonav.plan: teb_params");
        else if (optimize && *optimize != "none")
          throw InputError(q.source, "optimize", "unknown back end '" + *optimize + "' (available: none, teb)");
        if (!q.teb && !via.is_none() && !q.via.empty())
          throw InputError(q.source, "via", "needs optimize='teb'");
        const auto costmap = costmapFor(map, robot);
        Plan plan;
        {
          py::gil_scoped_release release;
          plan.outcome = planQuery(costmap, robot, std::move(q));
        }
        return plan;
      },
      py::arg("map"), py::arg("robot"), py::kw_only(), py::arg("start"), py::arg("goal"),
      py::arg("planner") = "kinodynamic_astar", py::arg("params") = py::dict(), py::arg("time_limit") = 5.0,
      py::arg("goal_tolerance") = 0.1, py::arg("rho") = 1.0, py::arg("rho_c") = 5.0, py::arg("model") = py::none(),
      py::arg("space") = "plane", py::arg("via") = py::none(), py::arg("optimize") = py::none(),
      py::arg("teb_model") = "auto", py::arg("teb_params") = py::dict(), py::arg("hard_constraint") = "inscribed",
      py::arg("hard_margin") = 0.05,
      R"(Plans from start (x, y[, yaw[, vx, vy]]) to goal (x, y[, yaw]), reached at rest, on a Map (its
costmap for the robot) or a Costmap, with a registry planner by name and its parameters, as
`kinonav plan` does. model: 'omni' or 'isotropic' (control planners); space: 'plane' or 'se2'
(geometric planners); hard_constraint: 'inscribed' (the paper's), 'circumscribed' or 'footprint'
(clear by hard_margin [m] at the planned yaw); optimize='teb' refines with TEB (teb_model auto|omni|diff, teb_params, via
points (x, y[, yaw[, dwell]])). The GIL is released while planning. Raises InputError for bad
input, NoSolutionError when no path is found; an approximate path has report['status'] == 'approximate'.)");
}

}  // namespace kinonav::python
