#pragma once
/// \file
/// The custom run properties every planner's run gets in the benchmark logs (and so as columns of
/// the Planner Arena database): the TrajectoryMetrics of its solution, measured the same way for
/// control and geometric planners.

#include "kinonav/planning/TrajectoryMetrics.h"

#include <map>
#include <string>
#include <vector>

namespace kinonav {

/// One custom run property: its column name and OMPL log type (REAL, INTEGER, BOOLEAN).
struct RunPropertySpec {
  const char* name;
  const char* type;
  const char* meaning;
};

/// The custom properties, in log order: duration, effort, soft_cost, kinodynamic_cost, path_length,
/// min_clearance, max_speed, max_acceleration, speed_violation, acceleration_violation,
/// collision_free, within_limits, valid.
const std::vector<RunPropertySpec>& customRunProperties();

/// Relative tolerance on the limits for `within_limits` (floating-point noise of exact limits).
constexpr double kLimitTolerance = 1e-6;

/// Writes the properties of \p metrics into \p run (keys "name TYPE"); with no metrics (the run has
/// no exact solution) the measures are "nan" (NULL in the database) and within_limits / valid 0.
/// valid = solved exactly, collision-free and within the limits.
void recordRunMetrics(std::map<std::string, std::string>& run, const TrajectoryMetrics* metrics);

}  // namespace kinonav
