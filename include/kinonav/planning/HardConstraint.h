#pragma once
/// \file
/// The front end's hard constraint (paper sec. III-C: every sample's cell cost below the lethal
/// one), in the three forms the planners are run with.

#include "kinonav/map/Costmap.h"
#include "kinonav/robot/RobotModel.h"

#include <cstdint>
#include <string>

namespace kinonav {

enum class HardConstraint {
  /// The centre's cell below 253: the footprint's inscribed disc clear (the paper's; Nav2's). The
  /// footprint's corners are kept off obstacles only by the soft cost rho_c.
  Inscribed,
  /// The centre farther than the circumscribed radius plus half a cell diagonal plus the margin
  /// from every obstacle cell's centre: the footprint clear at any heading.
  Circumscribed,
  /// The centre below 253 and the footprint at the planned yaw clear by the margin (exact, FCL);
  /// needs a planner that plans the yaw (Kinodynamic A*'s omni model).
  Footprint,
};

/// "inscribed", "circumscribed" or "footprint"; anything else is an InputError naming
/// \p source and \p field.
HardConstraint hardConstraintFromString(const std::string& text, const std::string& source, const std::string& field);
const char* toString(HardConstraint constraint);

/// The centre's cost threshold of \p constraint on \p costmap (a state is valid when its cell's
/// cost is below it): 253 for Inscribed and Footprint; for Circumscribed the costmap's cost at
/// the distance above (an InputError naming the costmap field when its inflation cannot express it).
std::uint8_t centreCostThreshold(HardConstraint constraint, const Costmap& costmap, const RobotModel& robot,
                                 double margin);

}  // namespace kinonav
