// Conversions shared by the bindings: trajectories <-> NumPy structured arrays, parameters, JSON.

#include "Bindings.h"

#include "kinonav/common/InputError.h"

#include <pybind11/stl.h>

#include <array>

namespace kinonav::python {
namespace {

constexpr std::array<const char*, 9> kFields = {"t", "x", "y", "yaw", "vx", "vy", "wz", "ax", "ay"};

}  // namespace

void registerTrajectoryDtype() { PYBIND11_NUMPY_DTYPE(TrajectorySample, t, x, y, yaw, vx, vy, wz, ax, ay); }

py::array trajectoryView(const Trajectory& trajectory, py::handle owner) {
  const auto& samples = trajectory.samples();
  // No copy: the array points into the samples and keeps their owner alive; read-only, since the
  // owner's reports were measured on these values.
  py::array_t<TrajectorySample> view(
      {static_cast<py::ssize_t>(samples.size())}, {static_cast<py::ssize_t>(sizeof(TrajectorySample))},
      samples.empty() ? nullptr : samples.data(), owner);
  view.attr("setflags")(py::arg("write") = false);
  return std::move(view);
}

Trajectory trajectoryFromArray(const py::object& object, const std::string& what) {
  const py::module_ np = py::module_::import("numpy");
  const py::array array = np.attr("asarray")(object);
  const py::object names = array.dtype().attr("names");
  std::vector<TrajectorySample> samples;
  if (!names.is_none()) {
    if (array.ndim() != 1) throw InputError(what, "", "expected a one-dimensional structured array");
    std::array<py::array_t<double>, 9> columns;
    for (std::size_t k = 0; k < kFields.size(); ++k) {
      if (!py::bool_(names.attr("__contains__")(kFields[k])))
        throw InputError(what, kFields[k], "missing (fields t, x, y, yaw, vx, vy, wz, ax, ay are needed)");
      columns[k] = py::array_t<double, py::array::forcecast>(array[py::str(kFields[k])]);
    }
    const py::ssize_t n = array.shape(0);
    samples.resize(static_cast<std::size_t>(n));
    for (std::size_t k = 0; k < kFields.size(); ++k) {
      const auto c = columns[k].unchecked<1>();
      for (py::ssize_t i = 0; i < n; ++i) {
        TrajectorySample& s = samples[static_cast<std::size_t>(i)];
        double* fields[9] = {&s.t, &s.x, &s.y, &s.yaw, &s.vx, &s.vy, &s.wz, &s.ax, &s.ay};
        *fields[k] = c(i);
      }
    }
  } else {
    const auto table = py::array_t<double, py::array::forcecast | py::array::c_style>(array);
    if (table.ndim() != 2 || table.shape(1) != 9)
      throw InputError(what, "", "expected a structured array or an (N, 9) array of t, x, y, yaw, vx, vy, wz, ax, ay");
    const auto c = table.unchecked<2>();
    for (py::ssize_t i = 0; i < table.shape(0); ++i)
      samples.push_back({c(i, 0), c(i, 1), c(i, 2), c(i, 3), c(i, 4), c(i, 5), c(i, 6), c(i, 7), c(i, 8)});
  }
  return Trajectory(std::move(samples));
}

std::shared_ptr<const Costmap> costmapFor(const py::object& mapOrCostmap, const RobotModel& robot) {
  if (py::isinstance<CostmapHandle>(mapOrCostmap)) return mapOrCostmap.cast<const CostmapHandle&>().costmap;
  if (py::isinstance<Map>(mapOrCostmap)) {
    const auto grid = mapOrCostmap.cast<const Map&>().grid;
    py::gil_scoped_release release;
    return std::make_shared<const Costmap>(*grid, robot, CostmapParams{});
  }
  throw py::type_error("expected a kinonav.Map or kinonav.Costmap, got " +
                       py::str(py::type::handle_of(mapOrCostmap)).cast<std::string>());
}

std::map<std::string, std::string> parameterStrings(const py::dict& params) {
  std::map<std::string, std::string> out;
  for (const auto& [key, value] : params) {
    const std::string name = py::str(key);
    if (py::isinstance<py::bool_>(value)) out[name] = value.cast<bool>() ? "1" : "0";
    else out[name] = py::str(value);
  }
  return out;
}

py::object parseJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

}  // namespace kinonav::python
