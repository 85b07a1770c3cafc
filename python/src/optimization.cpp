// kinonav.refine: the TEB post-optimizer (paper §IV) on a given trajectory, omni or diff-drive,
// with via points; the refined trajectory as a structured array and the report as plan.json's "teb" dict.

#include "Bindings.h"

#include "kinonav/common/InputError.h"
#include "kinonav/optimization/TebOptimizer.h"
#include "kinonav/pipeline/PlanQuery.h"

#include <pybind11/stl.h>

namespace kinonav::python {

TebConfig tebConfigFrom(const std::string& model, const py::dict& params, const std::string& source);

namespace {

struct Refinement {
  Trajectory band;       ///< one sample per band pose
  Trajectory trajectory;  ///< resampled every dt
  TebReport report;
};

std::optional<PlanarVelocity> velocity(const py::object& v, const char* field) {
  if (v.is_none()) return std::nullopt;
  const auto values = v.cast<std::vector<double>>();
  if (values.size() != 3) throw InputError("kinonav.refine", field, "expected (vx, vy, wz) in the world frame");
  return PlanarVelocity{values[0], values[1], values[2]};
}

}  // namespace

void bindOptimization(py::module_& m) {
  py::class_<Refinement>(m, "Refinement", "The outcome of kinonav.refine.")
      .def_property_readonly(
          "trajectory", [](py::object self) { return trajectoryView(self.cast<const Refinement&>().trajectory, self); },
          "the refined trajectory resampled every dt (structured array)")
      .def_property_readonly(
          "band", [](py::object self) { return trajectoryView(self.cast<const Refinement&>().band, self); },
          "one sample per band pose (structured array)")
      .def_property_readonly("report", [](const Refinement& r) { return parseJson(tebReportJson(r.report)); },
                             "plan.json's 'teb' section as a dict");

  m.def(
      "refine",
      [](const py::object& map, const RobotModel& robot, const py::object& trajectory, const std::string& model,
         const py::dict& params, const py::object& via, std::optional<double> startYaw, std::optional<double> goalYaw,
         const py::object& startVelocity, const py::object& goalVelocity, double dt) {
        if (!(dt > 0.0)) throw InputError("kinonav.refine", "dt", "must be > 0, got " + std::to_string(dt));
        const Trajectory initial = trajectoryFromArray(trajectory, "kinonav.refine: trajectory");
        if (initial.size() < 2) throw InputError("kinonav.refine", "trajectory", "needs at least two samples");
        const TebConfig config = tebConfigFrom(model, params, "kinonav.refine: params");
        TebTask task;
        if (!via.is_none())
          for (const py::handle item : via) {
            const auto v = item.cast<std::vector<double>>();
            if (v.size() < 2 || v.size() > 4)
              throw InputError("kinonav.refine", "via", "each via point is (x, y[, yaw[, dwell]])");
            ViaPoint p;
            p.x = v[0], p.y = v[1];
            if (v.size() >= 3) p.yaw = v[2];
            if (v.size() == 4) p.dwell = v[3];
            task.via_points.push_back(p);
          }
        task.start_yaw = startYaw;
        task.goal_yaw = goalYaw;
        task.start_velocity = velocity(startVelocity, "start_velocity");
        task.goal_velocity = velocity(goalVelocity, "goal_velocity");
        const auto costmap = costmapFor(map, robot);
        Refinement r;
        {
          py::gil_scoped_release release;
          TebOptimizer optimizer(robot, config);
          optimizer.setCostmap(*costmap);
          r.band = optimizer.optimize(initial, task);
          r.trajectory = optimizer.resampled(dt);
          r.report = optimizer.report();
        }
        return r;
      },
      py::arg("map"), py::arg("robot"), py::arg("trajectory"), py::kw_only(), py::arg("model") = "auto",
      py::arg("params") = py::dict(), py::arg("via") = py::none(), py::arg("start_yaw") = py::none(),
      py::arg("goal_yaw") = py::none(), py::arg("start_velocity") = py::none(),
      py::arg("goal_velocity") = py::make_tuple(0.0, 0.0, 0.0), py::arg("dt") = 0.05,
      R"(Refines a trajectory (structured array, e.g. Plan.trajectory) with the Timed Elastic Band on a
Map's costmap for the robot (or a Costmap): model auto|omni|diff, TEB parameters by name, via
points (x, y[, yaw[, dwell]]), start/goal yaw and world-frame velocities (vx, vy, wz; start
default: the trajectory's first sample, goal default: at rest). GIL released while optimizing.)");
}

}  // namespace kinonav::python
