#include "kinonav/navigation/CostmapUpdater.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace kinonav {

CostmapUpdater::CostmapUpdater(OccupancyGrid known, RobotModel robot, CostmapUpdaterParams params)
    : persistent_(std::move(known)), robot_(std::move(robot)), params_(params) {
  const double half = 0.5 * persistent_.resolution();
  if (!(params_.clear_margin >= 0.0)) params_.clear_margin = half;
  if (!(params_.mark_depth >= 0.0)) params_.mark_depth = half;
  costmap();  // validates the costmap parameters now, not at the first scan
}

void CostmapUpdater::forEachCellOnSegment(const OccupancyGrid& grid, const Eigen::Vector2d& a,
                                          const Eigen::Vector2d& b, const std::function<void(int, int)>& visit) {
  const double res = grid.resolution();
  const double gx = (a.x() - grid.originX()) / res, gy = (a.y() - grid.originY()) / res;
  int cx = static_cast<int>(std::floor(gx)), cy = static_cast<int>(std::floor(gy));
  visit(cx, cy);
  const Eigen::Vector2d d = b - a;
  const double length = d.norm();
  if (!(length > 0.0)) return;
  const Eigen::Vector2d dir = d / length;
  const double inf = std::numeric_limits<double>::infinity();
  const int stepX = dir.x() > 0.0 ? 1 : (dir.x() < 0.0 ? -1 : 0);
  const int stepY = dir.y() > 0.0 ? 1 : (dir.y() < 0.0 ? -1 : 0);
  double tMaxX = stepX > 0 ? (cx + 1 - gx) * res / dir.x() : (stepX < 0 ? (gx - cx) * res / -dir.x() : inf);
  double tMaxY = stepY > 0 ? (cy + 1 - gy) * res / dir.y() : (stepY < 0 ? (gy - cy) * res / -dir.y() : inf);
  const double tDeltaX = stepX != 0 ? res / std::fabs(dir.x()) : inf;
  const double tDeltaY = stepY != 0 ? res / std::fabs(dir.y()) : inf;
  while (true) {
    if (tMaxX < tMaxY) {
      if (tMaxX >= length) return;
      cx += stepX;
      tMaxX += tDeltaX;
    } else {
      if (tMaxY >= length) return;
      cy += stepY;
      tMaxY += tDeltaY;
    }
    visit(cx, cy);
  }
}

void CostmapUpdater::integrate(const LaserScan& scan) {
  OccupancyGrid& g = persistent_;
  const auto clear = [&g](int cx, int cy) {
    if (g.inside(cx, cy)) g.set(cx, cy, CellState::Free);
  };
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double reach = scan.source[i] == LaserScan::kNoReturn ? scan.ranges[i] : scan.ranges[i] - params_.clear_margin;
    if (reach > 0.0) forEachCellOnSegment(g, scan.origin, scan.origin + reach * scan.beamDirection(i), clear);
  }
  moving_.clear();
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    if (scan.source[i] == LaserScan::kNoReturn) continue;
    const Eigen::Vector2d p = scan.origin + (scan.ranges[i] + params_.mark_depth) * scan.beamDirection(i);
    int cx = 0, cy = 0;
    if (!g.worldToCell(p.x(), p.y(), cx, cy)) continue;
    if (scan.source[i] == LaserScan::kStatic) g.set(cx, cy, CellState::Occupied);
    else moving_.emplace_back(cx, cy);
  }
  stale_ = true;
}

void CostmapUpdater::clearFootprint(const std::vector<Eigen::Vector2d>& footprint) {
  if (footprint.empty()) return;
  Eigen::Vector2d lo = footprint.front(), hi = footprint.front();
  for (const auto& v : footprint) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  OccupancyGrid& g = persistent_;
  const double res = g.resolution();
  int x0, y0, x1, y1;
  g.worldToCell(lo.x(), lo.y(), x0, y0);
  g.worldToCell(hi.x(), hi.y(), x1, y1);
  auto overlaps = [&](int cx, int cy) {
    const Eigen::Vector2d cLo(g.originX() + cx * res, g.originY() + cy * res);
    return geometry::polygonBoxDistance(footprint, cLo, cLo + Eigen::Vector2d::Constant(res)) <= 0.0;
  };
  for (int cy = std::max(0, y0); cy <= std::min(g.height() - 1, y1); ++cy)
    for (int cx = std::max(0, x0); cx <= std::min(g.width() - 1, x1); ++cx)
      if (g.at(cx, cy) != CellState::Free && overlaps(cx, cy)) {
        g.set(cx, cy, CellState::Free);
        stale_ = true;
      }
  const std::size_t before = moving_.size();
  moving_.erase(std::remove_if(moving_.begin(), moving_.end(), [&](const auto& c) { return overlaps(c.first, c.second); }),
                moving_.end());
  if (moving_.size() != before) stale_ = true;
}

OccupancyGrid CostmapUpdater::belief() const {
  OccupancyGrid b = persistent_;
  for (const auto& [cx, cy] : moving_) b.set(cx, cy, CellState::Occupied);
  return b;
}

std::shared_ptr<const Costmap> CostmapUpdater::costmap() {
  if (stale_) {
    const auto t0 = std::chrono::steady_clock::now();
    costmap_ = std::make_shared<const Costmap>(belief(), robot_, params_.costmap);
    lastRebuildSeconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ++rebuilds_;
    stale_ = false;
  }
  return costmap_;
}

}  // namespace kinonav
