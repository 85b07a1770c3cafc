#pragma once
// Shared pieces of the kinonav Python module: one bind function per area (one source file each)
// and the conversions between the library's types and NumPy / Python objects.

#include "kinonav/map/Costmap.h"
#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <map>
#include <memory>
#include <string>
#include <vector>

namespace kinonav::python {

namespace py = pybind11;

/// The NumPy dtype of TrajectorySample (fields t, x, y, yaw, vx, vy, wz, ax, ay); once, before any array.
void registerTrajectoryDtype();
void bindMaps(py::module_& m);
void bindRobot(py::module_& m);
void bindPlanning(py::module_& m);
void bindOptimization(py::module_& m);
void bindSimulation(py::module_& m);
void bindBench(py::module_& m);
void bindPlugins(py::module_& m);

/// A loaded map; its costmaps share the grid.
struct Map {
  std::shared_ptr<const OccupancyGrid> grid;
};

/// The costmap of a map for a robot (eqs. 15-16: l1, l2, lambda_c), shared with the plans made on it.
struct CostmapHandle {
  std::shared_ptr<const Costmap> costmap;
};

/// A trajectory as a NumPy structured array (fields t, x, y, yaw, vx, vy, wz, ax, ay: float64),
/// a view of \p trajectory's samples kept alive by \p owner.
py::array trajectoryView(const Trajectory& trajectory, py::handle owner);
/// A copy of a structured array with those fields (any order, any extra fields ignored), or of an
/// (N, 9) float array in that column order; ValueError naming \p what otherwise.
Trajectory trajectoryFromArray(const py::object& array, const std::string& what);

/// The costmap to plan on: a Costmap object as is, or a Map's costmap for \p robot (default parameters).
std::shared_ptr<const Costmap> costmapFor(const py::object& mapOrCostmap, const RobotModel& robot);

/// Parameters as the registry and TEB take them: {"key": value} with value str(), bools as 1/0.
std::map<std::string, std::string> parameterStrings(const py::dict& params);

/// json.loads(text).
py::object parseJson(const std::string& text);

}  // namespace kinonav::python
