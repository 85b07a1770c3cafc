#include "kinonav/navigation/SimWorld.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace kinonav {

SimWorld::SimWorld(OccupancyGrid known, UnknownTruth unknownCells)
    : known_(std::move(known)), truth_(known_), unknownTruth_(unknownCells) {
  const CellState resolved = unknownCells == UnknownTruth::Occupied ? CellState::Occupied : CellState::Free;
  for (int cy = 0; cy < truth_.height(); ++cy)
    for (int cx = 0; cx < truth_.width(); ++cx)
      if (truth_.at(cx, cy) == CellState::Unknown) truth_.set(cx, cy, resolved);
}

void SimWorld::paint(const Shape& shape, CellState state) {
  Eigen::Vector2d lo, hi;
  shape.bounds(lo, hi);
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  truth_.worldToCell(lo.x(), lo.y(), x0, y0);
  truth_.worldToCell(hi.x(), hi.y(), x1, y1);
  for (int cy = std::max(0, y0); cy <= std::min(truth_.height() - 1, y1); ++cy)
    for (int cx = std::max(0, x0); cx <= std::min(truth_.width() - 1, x1); ++cx)
      if (shape.contains(truth_.cellCenter(cx, cy))) truth_.set(cx, cy, state);
}

void SimWorld::addObstacle(const Shape& shape) {
  paint(shape, CellState::Occupied);
  added_.push_back(shape);
}

void SimWorld::removeRegion(const Shape& shape) {
  paint(shape, CellState::Free);
  removed_.push_back(shape);
}

void SimWorld::addMovingObstacle(MovingObstacle obstacle) { moving_.push_back(std::move(obstacle)); }

namespace {
void polygonBounds(const std::vector<Eigen::Vector2d>& poly, Eigen::Vector2d& lo, Eigen::Vector2d& hi) {
  lo = hi = poly.front();
  for (const auto& v : poly) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
}
}  // namespace

double SimWorld::staticClearance(const std::vector<Eigen::Vector2d>& footprint, double maxDistance) const {
  Eigen::Vector2d lo, hi;
  polygonBounds(footprint, lo, hi);
  const double res = truth_.resolution();
  // Cells are visited by index, so cells outside the grid (which count as occupied) are included.
  const int x0 = static_cast<int>(std::floor((lo.x() - maxDistance - truth_.originX()) / res));
  const int y0 = static_cast<int>(std::floor((lo.y() - maxDistance - truth_.originY()) / res));
  const int x1 = static_cast<int>(std::floor((hi.x() + maxDistance - truth_.originX()) / res));
  const int y1 = static_cast<int>(std::floor((hi.y() + maxDistance - truth_.originY()) / res));
  const Eigen::Vector2d mid = 0.5 * (lo + hi);
  const double halfExtent = 0.5 * (hi - lo).norm();
  const double halfCell = res * std::sqrt(0.5);
  double best = maxDistance;
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      if (truth_.at(cx, cy) != CellState::Occupied) continue;
      const Eigen::Vector2d cLo(truth_.originX() + cx * res, truth_.originY() + cy * res);
      const Eigen::Vector2d centre = cLo + Eigen::Vector2d::Constant(0.5 * res);
      // Lower bound from the bounding circles: skip cells that cannot beat the current best.
      if ((centre - mid).norm() - halfExtent - halfCell > best) continue;
      best = std::min(best, geometry::polygonBoxDistance(footprint, cLo, cLo + Eigen::Vector2d::Constant(res)));
      if (best <= 0.0) return 0.0;
    }
  return best;
}

bool SimWorld::footprintCollides(const std::vector<Eigen::Vector2d>& footprint, double t) const {
  if (footprint.empty()) return false;
  for (const auto& m : moving_)
    if (m.shapeAt(t).intersects(footprint)) return true;
  Eigen::Vector2d lo, hi;
  polygonBounds(footprint, lo, hi);
  const double res = truth_.resolution();
  const int x0 = static_cast<int>(std::floor((lo.x() - truth_.originX()) / res));
  const int y0 = static_cast<int>(std::floor((lo.y() - truth_.originY()) / res));
  const int x1 = static_cast<int>(std::floor((hi.x() - truth_.originX()) / res));
  const int y1 = static_cast<int>(std::floor((hi.y() - truth_.originY()) / res));
  for (int cy = y0; cy <= y1; ++cy)
    for (int cx = x0; cx <= x1; ++cx) {
      if (truth_.at(cx, cy) != CellState::Occupied) continue;
      const Eigen::Vector2d cLo(truth_.originX() + cx * res, truth_.originY() + cy * res);
      if (geometry::polygonBoxDistance(footprint, cLo, cLo + Eigen::Vector2d::Constant(res)) <= 0.0) return true;
    }
  return false;
}

double SimWorld::clearance(const std::vector<Eigen::Vector2d>& footprint, double t, double maxDistance) const {
  if (footprint.empty()) return maxDistance;
  if (footprintCollides(footprint, t)) return 0.0;
  double best = staticClearance(footprint, maxDistance);
  for (const auto& m : moving_) best = std::min(best, m.shapeAt(t).distanceTo(footprint));
  return std::max(0.0, best);
}

}  // namespace kinonav
