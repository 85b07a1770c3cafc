#include "kinonav/map/GridGeometry.h"

#include "kinonav/common/InputLimits.h"
#include "kinonav/common/NumberText.h"

#include <cmath>

namespace kinonav {

namespace {

std::string show(double v) { return shortestDecimal(v); }

}  // namespace

std::optional<GridGeometryProblem> checkResolution(double resolution) {
  using L = GridGeometryLimits;
  if (!std::isfinite(resolution) || resolution < L::kMinResolution || resolution > L::kMaxResolution)
    return GridGeometryProblem{"resolution", "must be a finite number of metres per cell in [" + show(L::kMinResolution) +
                                                 ", " + show(L::kMaxResolution) + "], got " + show(resolution)};
  return std::nullopt;
}

std::optional<GridGeometryProblem> checkOrigin(double originX, double originY) {
  using L = GridGeometryLimits;
  for (const double v : {originX, originY})
    if (!std::isfinite(v) || std::fabs(v) > L::kMaxAbsOrigin)
      return GridGeometryProblem{"origin", "x and y must be finite and within ±" + show(L::kMaxAbsOrigin) +
                                               " m, got [" + show(originX) + ", " + show(originY) + "]"};
  return std::nullopt;
}

std::optional<GridGeometryProblem> checkWorldPoint(double x, double y) {
  using L = GridGeometryLimits;
  if (!std::isfinite(x) || !std::isfinite(y) || std::fabs(x) > L::kMaxAbsCoordinate || std::fabs(y) > L::kMaxAbsCoordinate)
    return GridGeometryProblem{"point", "x and y must be finite and within ±" + show(L::kMaxAbsCoordinate) + " m, got [" +
                                            show(x) + ", " + show(y) + "]"};
  return std::nullopt;
}

std::optional<GridGeometryProblem> checkWorldLength(double length) {
  using L = GridGeometryLimits;
  if (!std::isfinite(length) || !(length > 0.0) || length > L::kMaxExtent)
    return GridGeometryProblem{"length", "must be a finite length in (0, " + show(L::kMaxExtent) + "] m, got " +
                                             show(length)};
  return std::nullopt;
}

std::optional<GridGeometryProblem> checkGridGeometry(int width, int height, double resolution, double originX,
                                                     double originY) {
  using L = GridGeometryLimits;
  if (auto p = checkResolution(resolution)) return p;
  if (auto p = checkOrigin(originX, originY)) return p;
  if (width <= 0 || height <= 0)
    return GridGeometryProblem{width <= 0 ? "width" : "height",
                               "must be > 0 cells, got " + std::to_string(width) + " x " + std::to_string(height)};
  for (const auto& [field, cells] : {std::pair<const char*, int>{"width", width}, {"height", height}}) {
    const double metres = cells * resolution;
    if (metres > L::kMaxExtent)
      return GridGeometryProblem{field, std::to_string(cells) + " cells at " + show(resolution) + " m/cell is " +
                                            show(metres) + " m, more than the " + show(L::kMaxExtent) +
                                            " m supported"};
  }
  if (const std::string problem = mapCellBudgetProblem(static_cast<std::uint64_t>(width),
                                                       static_cast<std::uint64_t>(height), "grid");
      !problem.empty())
    return GridGeometryProblem{"width", problem};
  return std::nullopt;
}

}  // namespace kinonav
