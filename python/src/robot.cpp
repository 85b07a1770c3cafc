// kinonav.load_robot and kinonav.Robot: the robot file's limits and footprint.

#include "Bindings.h"

#include <pybind11/stl.h>

namespace kinonav::python {

void bindRobot(py::module_& m) {
  py::class_<RobotModel>(m, "Robot", "A robot file's limits [m/s, rad/s, m/s^2, rad/s^2] and footprint [m].")
      .def_readonly("name", &RobotModel::name)
      .def_readonly("source", &RobotModel::source)
      .def_readonly("max_vel_x", &RobotModel::max_vel_x)
      .def_readonly("max_vel_x_backwards", &RobotModel::max_vel_x_backwards)
      .def_readonly("max_vel_y", &RobotModel::max_vel_y)
      .def_readonly("max_vel_theta", &RobotModel::max_vel_theta)
      .def_readonly("max_vel_trans", &RobotModel::max_vel_trans)
      .def_readonly("acc_lim_x", &RobotModel::acc_lim_x)
      .def_readonly("acc_lim_y", &RobotModel::acc_lim_y)
      .def_readonly("acc_lim_theta", &RobotModel::acc_lim_theta)
      .def_readonly("footprint_radius", &RobotModel::footprint_radius)
      .def_property_readonly("footprint",
                             [](const RobotModel& r) {
                               py::array_t<double> a({static_cast<py::ssize_t>(r.footprint.size()), py::ssize_t{2}});
                               auto v = a.mutable_unchecked<2>();
                               for (std::size_t i = 0; i < r.footprint.size(); ++i)
                                 v(i, 0) = r.footprint[i].x(), v(i, 1) = r.footprint[i].y();
                               return a;
                             },
                             "footprint polygon as an (N, 2) array in the body frame (empty: circle or point)")
      .def_property_readonly("is_omnidirectional", &RobotModel::isOmnidirectional)
      .def_property_readonly("max_speed", &RobotModel::maxSpeed)
      .def_property_readonly("inscribed_radius", &RobotModel::inscribedRadius)
      .def_property_readonly("circumscribed_radius", &RobotModel::circumscribedRadius)
      .def(
          "footprint_at",
          [](const RobotModel& r, double x, double y, double yaw) {
            const auto polygon = r.footprintAt(x, y, yaw);
            py::array_t<double> a({static_cast<py::ssize_t>(polygon.size()), py::ssize_t{2}});
            auto v = a.mutable_unchecked<2>();
            for (std::size_t i = 0; i < polygon.size(); ++i) v(i, 0) = polygon[i].x(), v(i, 1) = polygon[i].y();
            return a;
          },
          py::arg("x"), py::arg("y"), py::arg("yaw"), "the footprint polygon at a pose, world frame, as (N, 2)")
      .def("__repr__", [](const RobotModel& r) { return "<kinonav.Robot '" + r.name + "' from " + r.source + ">"; });

  m.def("load_robot", &RobotModel::fromYaml, py::arg("path"),
        "Reads a robot file (YAML: limits, footprint); InputError naming file, field and value.");
}

}  // namespace kinonav::python
