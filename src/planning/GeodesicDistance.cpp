#include "kinonav/planning/GeodesicDistance.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace kinonav {

namespace {
constexpr double kSqrt2 = 1.4142135623730951;
}  // namespace

bool GeodesicDistance::worse(const Entry& a, const Entry& b) { return a.f > b.f || (a.f == b.f && a.g < b.g); }

GeodesicDistance::GeodesicDistance(const Costmap& costmap, std::uint8_t costThreshold, double cellSize, GeodesicCostRate rate)
    : GeodesicDistance(std::make_shared<CoarseCells>(costmap, costThreshold, cellSize), rate) {}

GeodesicDistance::GeodesicDistance(std::shared_ptr<CoarseCells> cells, GeodesicCostRate rate)
    : cells_(std::move(cells)), rate_(rate) {
  if (!cells_) throw std::invalid_argument("GeodesicDistance: no coarse cells");
  if (!(rate.per_metre >= 0.0) || !std::isfinite(rate.per_metre) || !(rate.soft_per_metre >= 0.0) ||
      !(rate.per_metre > 0.0 || rate.soft_per_metre > 0.0) ||
      !std::isfinite(rate.soft_per_metre) || !(rate.diagonal_per_metre >= 0.0) ||
      !std::isfinite(rate.diagonal_per_metre) || !(rate.grid_ratio >= 1.0) || !std::isfinite(rate.grid_ratio))
    throw std::invalid_argument(
        "GeodesicDistance: cost rate needs per_metre >= 0, soft_per_metre >= 0 (not both 0), diagonal_per_metre "
        ">= 0 and grid_ratio >= 1");
  costmap_ = &cells_->costmap();
  diagonalExtra_ = rate.diagonal_per_metre > 0.0 ? rate.diagonal_per_metre - rate.per_metre : 0.0;
  factor_ = cells_->factor();
  cell_ = cells_->cellSize();
  width_ = cells_->width();
  height_ = cells_->height();
  const std::size_t count = static_cast<std::size_t>(width_) * height_;
  rate_of_.assign(count, rate.per_metre);
  if (rate.soft_per_metre > 0.0) rateSet_.assign(count, 0);
  g_.assign(count, kUnreachable);
  closed_.assign(count, 0);
}

bool GeodesicDistance::freeCell(int index) {
  if (!cells_->free(index)) return false;
  if (!rateSet_.empty() && !rateSet_[static_cast<std::size_t>(index)]) {
    rateSet_[static_cast<std::size_t>(index)] = 1;
    // min F over the cell = F(largest distance in it): Costmap::distance() interpolates
    // bilinearly between cell-centre distances, so inside this coarse cell it never exceeds the
    // largest centre distance of its fine cells and their one-cell ring (F falls with distance).
    const int cx = index % width_, cy = index / width_;
    const DistanceField& field = costmap_->distanceField();
    double lMax = 0.0;
    for (int y = std::max(0, cy * factor_ - 1); y <= std::min(field.height() - 1, (cy + 1) * factor_); ++y)
      for (int x = std::max(0, cx * factor_ - 1); x <= std::min(field.width() - 1, (cx + 1) * factor_); ++x)
        lMax = std::max(lMax, field.cellDistance(x, y));
    const double fMin = costmap_->softCostAtDistance(lMax);
    rate_of_[static_cast<std::size_t>(index)] = rate_.per_metre + rate_.soft_per_metre * fMin;
  }
  return true;
}

double GeodesicDistance::heuristicTo(int index) const {
  // Octile distance to the hint cell at the smallest rates: consistent on the 8-connected grid.
  const double dx = std::abs(index % width_ - hintX_), dy = std::abs(index / width_ - hintY_);
  const double lo = std::min(dx, dy), hi = std::max(dx, dy);
  if (diagonalExtra_ == 0.0) return rate_.per_metre * cell_ * (hi + (kSqrt2 - 1.0) * lo);
  // Per cell: an axis step costs at least a, a diagonal step at least d. Octile when a <= d <= 2 a
  // (the cheapest way is then diagonals, then axis steps); otherwise the straight distance at the
  // least rate per metre of either step (consistent too: no step is cheaper per metre).
  const double a = rate_.per_metre, d = kSqrt2 * (rate_.per_metre + diagonalExtra_);
  if (d >= a && d <= 2.0 * a) return cell_ * (a * (hi - lo) + d * lo);
  return cell_ * std::min(a, d / kSqrt2) * std::hypot(dx, dy);
}

bool GeodesicDistance::setGoal(double gx, double gy, double hintX, double hintY) {
  for (std::uint32_t i : touched_) {
    g_[i] = kUnreachable;
    closed_[i] = 0;
  }
  touched_.clear();
  open_.clear();
  expansions_ = 0;
  goal_ = -1;
  const auto& grid = costmap_->grid();
  int cx = 0, cy = 0;
  if (!grid.worldToCell(gx, gy, cx, cy)) return false;
  const int goal = (cy / factor_) * width_ + cx / factor_;
  int hx = 0, hy = 0;
  grid.worldToCell(hintX, hintY, hx, hy);
  hintX_ = std::clamp(hx / factor_, 0, width_ - 1);
  hintY_ = std::clamp(hy / factor_, 0, height_ - 1);
  if (!freeCell(goal)) return false;
  goal_ = goal;
  g_[static_cast<std::size_t>(goal)] = 0.0;
  touched_.push_back(static_cast<std::uint32_t>(goal));
  open_.push_back({heuristicTo(goal), 0.0, goal});
  return true;
}

void GeodesicDistance::expandUntilClosed(int target) {
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  static const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open_.empty() && !closed_[static_cast<std::size_t>(target)]) {
    std::pop_heap(open_.begin(), open_.end(), worse);
    const Entry e = open_.back();
    open_.pop_back();
    const auto ci = static_cast<std::size_t>(e.cell);
    if (closed_[ci] || e.g > g_[ci]) continue;  // stale entry
    closed_[ci] = 1;
    ++expansions_;
    const int x = e.cell % width_, y = e.cell / width_;
    for (int k = 0; k < 8; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
      const int n = ny * width_ + nx;
      const auto ni = static_cast<std::size_t>(n);
      if (closed_[ni] || !freeCell(n)) continue;
      double g = 0.0;
      if (k < 4) {
        // Half the step in each cell.
        if (!cells_->axisOpen(x, y, nx, ny)) continue;
        g = e.g + cell_ * 0.5 * (cellRate(e.cell) + cellRate(n));
      } else {
        // (Diagonal steps at their own time rate: per_metre + diagonalExtra_.)
        if (!cells_->diagonalOpen(x, y, dx[k], dy[k])) continue;
        g = e.g + kSqrt2 * cell_ * 0.5 * (cellRate(e.cell) + cellRate(n) + 2.0 * diagonalExtra_);
      }
      if (g < g_[ni]) {
        if (g_[ni] == kUnreachable) touched_.push_back(static_cast<std::uint32_t>(n));
        g_[ni] = g;
        open_.push_back({g + heuristicTo(n), g, n});
        std::push_heap(open_.begin(), open_.end(), worse);
      }
    }
  }
}

double GeodesicDistance::distance(double x, double y) {
  if (goal_ < 0) return kUnreachable;
  int cx = 0, cy = 0;
  if (!costmap_->grid().worldToCell(x, y, cx, cy)) return kUnreachable;
  const int cell = (cy / factor_) * width_ + cx / factor_;
  const auto ci = static_cast<std::size_t>(cell);
  if (!closed_[ci]) {
    if (!freeCell(cell)) return kUnreachable;
    expandUntilClosed(cell);
  }
  return closed_[ci] ? g_[ci] : kUnreachable;
}

double GeodesicDistance::lowerBound(double x, double y) {
  const double c = distance(x, y);
  if (c == kUnreachable) return kUnreachable;
  return std::max(0.0, c / rate_.grid_ratio - kSqrt2 * cell_ * maxRate());
}

}  // namespace kinonav
