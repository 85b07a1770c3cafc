#pragma once
/// \file
/// A costmap as the viewer draws it: the grid geometry and its Nav2 cell costs run-length encoded
/// row by row from the bottom row (cy = 0) up, as the JSON object
///   {"width", "height", "resolution", "origin": [x, y], "rle": [cost, count, cost, count, ...]}
/// Inflated costs (1..252) are rounded down to multiples of 16 (at least 1) to keep the runs long;
/// free (0), inscribed (253), lethal (254) and unknown (255) are exact.

#include "kinonav/map/Costmap.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kinonav {

/// The cost the viewer stores for Nav2 cost \p cost.
std::uint8_t viewerCostLevel(std::uint8_t cost);

/// Run-length pairs (value, count) of \p values in order.
std::vector<int> runLengthEncode(const std::vector<std::uint8_t>& values);

/// The JSON object above for \p costmap.
std::string viewerMapJson(const Costmap& costmap);

}  // namespace kinonav
