#include "kinonav/optimization/TebReport.h"

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace kinonav {

double TebReport::worstRelativeExcess() const {
  double worst = 0.0;
  for (const LimitCheck& l : limits) worst = std::max(worst, l.relativeExcess());
  return worst;
}

const LimitCheck* TebReport::limit(const std::string& name) const {
  for (const LimitCheck& l : limits)
    if (l.name == name) return &l;
  return nullptr;
}

std::string TebReport::summary() const {
  std::ostringstream os;
  os << std::fixed << std::setprecision(3);
  os << "TEB (" << toString(model) << "): " << poses << " poses, duration " << duration << " s (initial band "
     << initial_duration << " s";
  if (input_duration > 0.0) os << ", input " << input_duration << " s";
  os << ")\n";
  os << "  cost " << initial_cost << " -> " << final_cost << (fell_back_for_collision ? " (kept the initial band: the optimum overlapped an obstacle)"
                                                 : fell_back_to_initial ? " (kept the initial band)" : "")
     << ", " << outer_iterations << " rounds"
     << (repair_rounds > 0 ? " (" + std::to_string(repair_rounds) + " collision repair)" : std::string()) << ", "
     << solver_iterations << " solver iterations, "
     << solve_time * 1e3 << " ms" << (time_budget_hit ? " (time budget hit)" : "");
  if (stretched_intervals > 0) os << ", " << stretched_intervals << " intervals stretched to the limits";
  os << "\n";
  os << "  limits:";
  for (const LimitCheck& l : limits) {
    os << " " << l.name << " " << l.peak << "/" << l.limit;
    if (l.excess() > 0.0) os << " (+" << std::setprecision(1) << 100.0 * l.relativeExcess() << "%)" << std::setprecision(3);
  }
  os << "\n";
  if (clearance.checked) {
    os << "  footprint: " << (clearance.collisionFree() ? "collision-free" : "IN COLLISION") << ", min clearance ";
    if (clearance.min_clearance >= clearance.cap) os << ">= ";
    os << clearance.min_clearance << " m at t=" << clearance.at_time << " s";
    if (!clearance.collisionFree()) os << ", " << clearance.colliding_samples << "/" << clearance.samples << " samples overlap";
    os << "\n";
  }
  if (!leg_headings.empty()) {
    os << "  headings per leg:";
    for (const auto& h : leg_headings) os << " " << h;
    os << "\n";
  }
  return os.str();
}

}  // namespace kinonav
