// kinonav.load_map, kinonav.Map and kinonav.Costmap: grids as NumPy arrays, and the costmap
// (eqs. 15-16) and distance field queried over arrays of points.

#include "Bindings.h"

#include "kinonav/common/InputError.h"
#include "kinonav/map/MapIO.h"

#include <pybind11/stl.h>

#include <functional>

namespace kinonav::python {
namespace {

/// Points as a C-contiguous (..., 2) float64 array; ValueError otherwise.
py::array_t<double, py::array::c_style | py::array::forcecast> pointArray(const py::object& points) {
  auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(points);
  if (!a || a.ndim() < 1 || a.shape(a.ndim() - 1) != 2)
    throw InputError("points", "", "expected an array of shape (..., 2) of x, y [m]");
  return a;
}

/// f at every point of \p points (shape (..., 2)), as an array of shape (...), GIL released.
template <typename T>
py::array_t<T> overPoints(const py::object& points, const std::function<T(double, double)>& f) {
  const auto a = pointArray(points);
  std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim() - 1);
  py::array_t<T> out(shape);
  const py::ssize_t n = a.size() / 2;
  const double* p = a.data();
  T* o = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = f(p[2 * i], p[2 * i + 1]);
  }
  return out;
}

/// The grid's cells as a (height, width) array: row cy, column cx; row 0 is the map's bottom (origin side).
py::array cellsView(const Map& map, py::handle owner) {
  const OccupancyGrid& g = *map.grid;
  py::array_t<std::uint8_t> view({static_cast<py::ssize_t>(g.height()), static_cast<py::ssize_t>(g.width())},
                                 reinterpret_cast<const std::uint8_t*>(g.cells().data()), owner);
  view.attr("setflags")(py::arg("write") = false);
  return std::move(view);
}

py::tuple extent(const OccupancyGrid& g) {
  return py::make_tuple(g.originX(), g.originX() + g.widthMeters(), g.originY(), g.originY() + g.heightMeters());
}

}  // namespace

void bindMaps(py::module_& m) {
  m.attr("FREE") = static_cast<int>(CellState::Free);
  m.attr("OCCUPIED") = static_cast<int>(CellState::Occupied);
  m.attr("UNKNOWN") = static_cast<int>(CellState::Unknown);
  m.attr("COST_INSCRIBED") = static_cast<int>(costs::kInscribed);
  m.attr("COST_LETHAL") = static_cast<int>(costs::kLethal);
  m.attr("COST_UNKNOWN") = static_cast<int>(costs::kUnknown);

  py::class_<Map>(m, "Map", "An occupancy grid (ROS map_server YAML or MovingAI .map).")
      .def_property_readonly("width", [](const Map& s) { return s.grid->width(); })
      .def_property_readonly("height", [](const Map& s) { return s.grid->height(); })
      .def_property_readonly("resolution", [](const Map& s) { return s.grid->resolution(); }, "cell size [m]")
      .def_property_readonly("origin", [](const Map& s) { return py::make_tuple(s.grid->originX(), s.grid->originY()); },
                             "world position of the lower-left corner of cell (0, 0) [m]")
      .def_property_readonly("extent", [](const Map& s) { return extent(*s.grid); },
                             "(xmin, xmax, ymin, ymax) [m], for matplotlib's imshow(origin='lower')")
      .def_property_readonly("source", [](const Map& s) { return s.grid->source; })
      .def_property_readonly(
          "cells", [](py::object self) { return cellsView(self.cast<const Map&>(), self); },
          "(height, width) uint8 view: FREE, OCCUPIED, UNKNOWN; row 0 is the bottom (y = origin)")
      .def(
          "costmap",
          [](const Map& s, const RobotModel& robot, double inflationRadius, double costScalingFactor, double cMax,
             double inscribedRadius, bool unknownIsObstacle) {
            CostmapParams params;
            params.inflation_radius = inflationRadius;
            params.cost_scaling_factor = costScalingFactor;
            params.c_max = cMax;
            params.inscribed_radius = inscribedRadius;
            params.unknown_is_obstacle = unknownIsObstacle;
            py::gil_scoped_release release;
            return CostmapHandle{std::make_shared<const Costmap>(*s.grid, robot, params)};
          },
          py::arg("robot"), py::arg("inflation_radius") = CostmapParams{}.inflation_radius,
          py::arg("cost_scaling_factor") = CostmapParams{}.cost_scaling_factor, py::arg("c_max") = CostmapParams{}.c_max,
          py::arg("inscribed_radius") = CostmapParams{}.inscribed_radius,
          py::arg("unknown_is_obstacle") = CostmapParams{}.unknown_is_obstacle,
          "The costmap for a robot: l2 = inflation_radius, lambda_c = cost_scaling_factor (eqs. 15-16); "
          "inscribed_radius < 0: the robot's.")
      .def("__repr__", [](const Map& s) {
        return "<kinonav.Map " + std::to_string(s.grid->width()) + "x" + std::to_string(s.grid->height()) + " from " +
               s.grid->source + ">";
      });

  py::class_<CostmapHandle>(m, "Costmap", "A map's costmap for a robot and its Euclidean distance field.")
      .def_property_readonly("l1", [](const CostmapHandle& c) { return c.costmap->l1(); }, "inscribed radius l1 [m]")
      .def_property_readonly("l2", [](const CostmapHandle& c) { return c.costmap->l2(); }, "inflation radius l2 [m]")
      .def_property_readonly("resolution", [](const CostmapHandle& c) { return c.costmap->resolution(); })
      .def_property_readonly("extent", [](const CostmapHandle& c) { return extent(c.costmap->grid()); })
      .def_property_readonly(
          "cells",
          [](const CostmapHandle& c) {
            const OccupancyGrid& g = c.costmap->grid();
            py::array_t<std::uint8_t> a({static_cast<py::ssize_t>(g.height()), static_cast<py::ssize_t>(g.width())});
            auto v = a.mutable_unchecked<2>();
            for (int cy = 0; cy < g.height(); ++cy)
              for (int cx = 0; cx < g.width(); ++cx) v(cy, cx) = c.costmap->cellCost(cx, cy);
            return a;
          },
          "(height, width) uint8 cell costs 0..252 inflated, 253 inscribed, 254 lethal, 255 unknown (a copy)")
      .def(
          "cost",
          [](const CostmapHandle& c, const py::object& points) {
            const auto costmap = c.costmap;
            return overPoints<std::uint8_t>(points, [&](double x, double y) { return costmap->cost(x, y); });
          },
          py::arg("points"), "cell cost (uint8) at each point of an (..., 2) array")
      .def(
          "distance",
          [](const CostmapHandle& c, const py::object& points) {
            const auto costmap = c.costmap;
            return overPoints<double>(points, [&](double x, double y) { return costmap->distance(x, y); });
          },
          py::arg("points"), "distance to the nearest obstacle [m] at each point (the cell's distance field value)")
      .def(
          "soft_cost",
          [](const CostmapHandle& c, const py::object& points) {
            const auto costmap = c.costmap;
            return overPoints<double>(points, [&](double x, double y) { return costmap->softCost(x, y); });
          },
          py::arg("points"), "soft collision cost C(l) of eq. 15 at each point")
      .def(
          "interpolated_distance",
          [](const CostmapHandle& c, const py::object& points) {
            const auto costmap = c.costmap;
            return overPoints<double>(points,
                                      [&](double x, double y) { return costmap->distanceField().interpolate(x, y); });
          },
          py::arg("points"), "bilinearly interpolated distance field [m] at each point")
      .def(
          "distance_gradient",
          [](const CostmapHandle& c, const py::object& points) {
            const auto a = pointArray(points);
            std::vector<py::ssize_t> shape(a.shape(), a.shape() + a.ndim());
            py::array_t<double> out(shape);
            const py::ssize_t n = a.size() / 2;
            const double* p = a.data();
            double* o = out.mutable_data();
            {
              py::gil_scoped_release release;
              for (py::ssize_t i = 0; i < n; ++i) {
                Eigen::Vector2d g;
                c.costmap->distanceField().interpolate(p[2 * i], p[2 * i + 1], &g);
                o[2 * i] = g.x(), o[2 * i + 1] = g.y();
              }
            }
            return out;
          },
          py::arg("points"), "gradient of the interpolated distance field at each point, shape (..., 2)");

  m.def(
      "load_map",
      [](const std::string& path, double movingAiResolution) {
        py::gil_scoped_release release;
        return Map{std::make_shared<const OccupancyGrid>(loadMap(path, movingAiResolution))};
      },
      py::arg("path"), py::arg("movingai_resolution") = 1.0,
      "Reads a ROS map_server YAML (with its PGM/PNG) or a MovingAI .map (cells of movingai_resolution m).");
}

}  // namespace kinonav::python
