#include "kinonav/planning/SearchCorridor.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

void SearchCorridor::clear() {
  nx_ = ny_ = marked_ = 0;
  mask_.clear();
}

void SearchCorridor::build(const std::vector<double>& xy, double radius, double cell, double xLow, double yLow,
                           double xHigh, double yHigh) {
  if (!(cell > 0.0)) throw std::invalid_argument("SearchCorridor: cell size must be > 0");
  if (!(radius >= 0.0)) throw std::invalid_argument("SearchCorridor: radius must be >= 0");
  if (xy.size() < 2 || xy.size() % 2 != 0) throw std::invalid_argument("SearchCorridor: the path needs (x, y) points");
  clear();
  cell_ = cell;
  x0_ = xLow;
  y0_ = yLow;
  // floor + 1: the region's upper edges are inside it too.
  nx_ = static_cast<std::size_t>(std::floor(std::max(0.0, xHigh - xLow) / cell)) + 1;
  ny_ = static_cast<std::size_t>(std::floor(std::max(0.0, yHigh - yLow) / cell)) + 1;
  mask_.assign(nx_ * ny_, 0);
  const std::size_t points = xy.size() / 2;
  // Each segment (a point alone when the path has one) marks the cells of its bounding box grown
  // by the radius whose centres are within the radius of it.
  const auto index = [this](double v, double origin, std::size_t count) {
    const double k = std::floor((v - origin) / cell_);
    return static_cast<std::size_t>(std::clamp(k, 0.0, static_cast<double>(count - 1)));
  };
  const double r2 = radius * radius;
  for (std::size_t s = 0; s + 1 < std::max<std::size_t>(points, 2); ++s) {
    const double ax = xy[2 * s], ay = xy[2 * s + 1];
    const double bx = points > 1 ? xy[2 * s + 2] : ax, by = points > 1 ? xy[2 * s + 3] : ay;
    const double dx = bx - ax, dy = by - ay, len2 = dx * dx + dy * dy;
    const std::size_t i0 = index(std::min(ax, bx) - radius, x0_, nx_), i1 = index(std::max(ax, bx) + radius, x0_, nx_);
    const std::size_t j0 = index(std::min(ay, by) - radius, y0_, ny_), j1 = index(std::max(ay, by) + radius, y0_, ny_);
    for (std::size_t j = j0; j <= j1; ++j) {
      const double cy = y0_ + (j + 0.5) * cell_;
      for (std::size_t i = i0; i <= i1; ++i) {
        std::uint8_t& m = mask_[j * nx_ + i];
        if (m != 0) continue;
        const double cx = x0_ + (i + 0.5) * cell_;
        // Distance from the cell centre to the segment.
        const double t = len2 > 0.0 ? std::clamp(((cx - ax) * dx + (cy - ay) * dy) / len2, 0.0, 1.0) : 0.0;
        const double ex = ax + t * dx - cx, ey = ay + t * dy - cy;
        if (ex * ex + ey * ey <= r2) {
          m = 1;
          ++marked_;
        }
      }
    }
  }
}

}  // namespace kinonav
