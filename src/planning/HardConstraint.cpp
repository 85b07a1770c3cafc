#include "kinonav/planning/HardConstraint.h"

#include "kinonav/common/InputError.h"

#include <cmath>

namespace kinonav {

HardConstraint hardConstraintFromString(const std::string& text, const std::string& source, const std::string& field) {
  if (text == "inscribed") return HardConstraint::Inscribed;
  if (text == "circumscribed") return HardConstraint::Circumscribed;
  if (text == "footprint") return HardConstraint::Footprint;
  throw InputError(source, field, "expected 'footprint', 'circumscribed' or 'inscribed', got '" + text + "'");
}

const char* toString(HardConstraint constraint) {
  switch (constraint) {
    case HardConstraint::Inscribed: return "inscribed";
    case HardConstraint::Circumscribed: return "circumscribed";
    case HardConstraint::Footprint: return "footprint";
  }
  return "?";
}

std::uint8_t centreCostThreshold(HardConstraint constraint, const Costmap& costmap, const RobotModel& robot,
                                 double margin) {
  if (constraint != HardConstraint::Circumscribed) return costs::kInscribed;
  // Distances in the costmap are between cell centres; an obstacle cell's square reaches half a
  // diagonal beyond its centre.
  const double d = robot.circumscribedRadius() + costmap.resolution() * std::sqrt(0.5) + margin;
  if (d <= costmap.l1()) return costs::kInscribed;
  if (d >= costmap.l2())
    throw InputError("costmap", "inflation_radius",
                     "must exceed the circumscribed radius plus half a cell diagonal plus the margin (" + std::to_string(d) +
                         " m) for the 'circumscribed' hard constraint, got " + std::to_string(costmap.l2()));
  // The costmap's own value at that distance (Nav2's inflation, eq. 12 with lambda_c).
  const std::uint8_t c = costmap.freeCellValue(d);
  if (c < 1)
    throw InputError("costmap", "cost_scaling_factor",
                     "decays to 0 before the circumscribed radius; lower it or use the 'inscribed' hard constraint");
  return c;
}

}  // namespace kinonav
