#include "kinonav/benchmarking/RunMetrics.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace kinonav {

namespace {

std::string real(double v) {
  if (!std::isfinite(v)) return "nan";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string key(const RunPropertySpec& p) { return std::string(p.name) + " " + p.type; }

}  // namespace

const std::vector<RunPropertySpec>& customRunProperties() {
  static const std::vector<RunPropertySpec> specs = {
      {"duration", "REAL", "executed duration T of the timed solution [s]"},
      {"effort", "REAL", "effort J = integral |a|^2 dt (eq. 4)"},
      {"soft_cost", "REAL", "soft collision cost J_c = integral F(p) |v| dt (eq. 13, 18)"},
      {"kinodynamic_cost", "REAL", "J + rho T + rho_c J_c"},
      {"path_length", "REAL", "length of the timed solution [m]"},
      {"min_clearance", "REAL", "least distance to an obstacle along the solution [m]"},
      {"max_speed", "REAL", "largest |v| [m/s]"},
      {"max_acceleration", "REAL", "largest per-axis |a| [m/s^2]"},
      {"speed_violation", "REAL", "max(0, max_speed - max_vel_x) [m/s]"},
      {"acceleration_violation", "REAL", "max(0, max_acceleration - acc_lim_x) [m/s^2]"},
      {"collision_free", "BOOLEAN", "no checked pose collides (centre or footprint, as configured)"},
      {"within_limits", "BOOLEAN", "no speed or acceleration violation beyond rounding"},
      {"valid", "BOOLEAN", "exact solution, collision-free and within the limits"},
  };
  return specs;
}

void recordRunMetrics(std::map<std::string, std::string>& run, const TrajectoryMetrics* m) {
  const auto& specs = customRunProperties();
  const auto set = [&](std::size_t i, const std::string& value) { run[key(specs[i])] = value; };
  if (m == nullptr) {
    for (std::size_t i = 0; i < specs.size(); ++i) set(i, "nan");
    set(11, "0");
    set(12, "0");
    return;
  }
  set(0, real(m->duration));
  set(1, real(m->effort));
  set(2, real(m->soft_cost));
  set(3, real(m->kinodynamic_cost));
  set(4, real(m->length));
  set(5, real(m->min_clearance));
  set(6, real(m->max_speed));
  set(7, real(m->max_acceleration));
  set(8, real(m->speed_violation));
  set(9, real(m->acceleration_violation));
  set(10, m->collision_free ? "1" : "0");
  // Violations are absolute; the tolerance is relative to the measured maxima.
  const bool withinLimits = m->speed_violation <= kLimitTolerance * std::max(1.0, m->max_speed) &&
                            m->acceleration_violation <= kLimitTolerance * std::max(1.0, m->max_acceleration);
  set(11, withinLimits ? "1" : "0");
  set(12, m->collision_free && withinLimits ? "1" : "0");
}

}  // namespace kinonav
