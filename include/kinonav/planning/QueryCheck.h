#pragma once
/// \file
/// The checks every planning setup makes on a query before it touches OMPL: start and goal inside
/// the map, a positive goal tolerance. One place, so that every setup words its errors alike.

#include "kinonav/map/OccupancyGrid.h"

#include <string>

namespace kinonav {

/// \p v as short text for messages ("0.1", "1e-05", "inf").
std::string numberText(double v);

/// Throws InputError naming \p source and the field ("start", "goal", "goal tolerance") when the
/// start or goal is not a finite point inside \p grid's extent (the message gives the point and the
/// extent) or \p goalTolerance is not a finite number > 0.
void checkQuery(const OccupancyGrid& grid, double sx, double sy, double gx, double gy, double goalTolerance,
                const std::string& source);

}  // namespace kinonav
