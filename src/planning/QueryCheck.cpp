#include "kinonav/planning/QueryCheck.h"

#include "kinonav/common/InputError.h"

#include <cmath>
#include <sstream>

namespace kinonav {

std::string numberText(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

void checkQuery(const OccupancyGrid& grid, double sx, double sy, double gx, double gy, double goalTolerance,
                const std::string& source) {
  const auto inside = [&](double x, double y) {
    return std::isfinite(x) && std::isfinite(y) && grid.containsPoint(x, y);
  };
  const std::string extent = "[" + numberText(grid.originX()) + ", " + numberText(grid.originX() + grid.widthMeters()) +
                             "] x [" + numberText(grid.originY()) + ", " +
                             numberText(grid.originY() + grid.heightMeters()) + "]";
  if (!inside(sx, sy))
    throw InputError(source, "start", "(" + numberText(sx) + ", " + numberText(sy) + ") is outside the map " + extent);
  if (!inside(gx, gy))
    throw InputError(source, "goal", "(" + numberText(gx) + ", " + numberText(gy) + ") is outside the map " + extent);
  if (!(goalTolerance > 0.0) || !std::isfinite(goalTolerance))
    throw InputError(source, "goal tolerance", "must be > 0, got " + numberText(goalTolerance));
}

}  // namespace kinonav
