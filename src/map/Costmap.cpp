#include "kinonav/map/Costmap.h"

#include "kinonav/common/InputError.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <stdexcept>

namespace kinonav {

namespace {
void validate(const CostmapParams& p) {
  const char* source = "costmap parameters";
  if (!std::isfinite(p.inflation_radius) || p.inflation_radius < 0.0)
    throw InputError(source, "inflation_radius", "must be a finite number >= 0, got " + std::to_string(p.inflation_radius));
  if (!std::isfinite(p.cost_scaling_factor) || p.cost_scaling_factor < 0.0)
    throw InputError(source, "cost_scaling_factor",
                     "must be a finite number >= 0, got " + std::to_string(p.cost_scaling_factor));
  if (!std::isfinite(p.c_max) || !(p.c_max > 0.0))
    throw InputError(source, "c_max", "must be a finite number > 0, got " + std::to_string(p.c_max));
  if (!std::isfinite(p.inscribed_radius))
    throw InputError(source, "inscribed_radius", "must be finite, got " + std::to_string(p.inscribed_radius));
  if (!(p.distance_horizon > p.inflation_radius))
    throw InputError(source, "distance_horizon",
                     "must be greater than inflation_radius (" + std::to_string(p.inflation_radius) + "), got " +
                         std::to_string(p.distance_horizon));
}

std::uint64_t nextCostmapId() {
  static std::atomic<std::uint64_t> counter{0};
  return ++counter;
}
// The field stores sqrt(k)·resolution as float, k the squared distance in cells (an integer).
// Near obstacles (k < 2^20, far beyond any inflation radius) the float's 24 bits pin k down, so
// rounding recovers it and the costs below use the exact double distance sqrt(k)·resolution,
// as Nav2's inflation layer does; costs do not flip at truncation boundaries through float error.
// Returns -1 beyond that range (the stored value is then used as it is).
long long squaredCells(float stored, double resolution) {
  const double cells = stored / resolution;
  if (!(cells < 1024.0)) return -1;
  return static_cast<long long>(cells * cells + 0.5);  // round(): cells * cells >= 0, close to an integer
}

}  // namespace

Costmap::Costmap(const OccupancyGrid& grid, const RobotModel& robot, CostmapParams params)
    : id_(nextCostmapId()), grid_(grid), params_((validate(params), params)) {
  field_ = DistanceField(grid_, DistanceFieldOptions{params_.unknown_is_obstacle, true, params_.distance_horizon});
  l1_ = params_.inscribed_radius >= 0.0 ? params_.inscribed_radius : robot.inscribedRadius();
  const double reach = (params_.inflation_radius + 1e-6 * grid_.resolution()) / grid_.resolution();
  const std::size_t tableSize = static_cast<std::size_t>(std::min(reach * reach, double(1 << 20))) + 2;
  freeValueBySquaredCells_.resize(tableSize);
  for (std::size_t k = 0; k < tableSize; ++k)
    freeValueBySquaredCells_[k] = freeCellValue(std::sqrt(static_cast<double>(k)) * grid_.resolution());
  cells_.resize(static_cast<std::size_t>(grid_.width()) * grid_.height());
  computeCells(CellBox{0, 0, grid_.width() - 1, grid_.height() - 1});
}

Costmap::Costmap(const Costmap& previous, OccupancyGrid grid, std::vector<CellBox> changed)
    : id_(nextCostmapId()),
      baseId_(previous.id_),
      changed_(std::move(changed)),
      grid_(std::move(grid)),
      field_(previous.field_),
      params_(previous.params_),
      l1_(previous.l1_),
      freeValueBySquaredCells_(previous.freeValueBySquaredCells_),
      cells_(previous.cells_) {
  updateFrom(previous);
}

Costmap::Costmap(Costmap&& spare, const Costmap& previous, OccupancyGrid grid, std::vector<CellBox> changed)
    : id_(nextCostmapId()),
      baseId_(previous.id_),
      changed_(std::move(changed)),
      grid_(std::move(grid)),
      field_(std::move(spare.field_)),
      params_(previous.params_),
      l1_(previous.l1_),
      freeValueBySquaredCells_(previous.freeValueBySquaredCells_),
      cells_(std::move(spare.cells_)) {
  if (previous.baseId_ != spare.id_ || cells_.size() != previous.cells_.size())
    throw std::invalid_argument("Costmap: the spare costmap is not the one the previous costmap was computed from");
  const int w = grid_.width();
  for (const CellBox& box : previous.differFromBase_) {
    field_.assign(previous.field_, box);
    for (int cy = box.y0; cy <= box.y1; ++cy)
      std::copy(&previous.cells_[static_cast<std::size_t>(cy) * w + box.x0],
                &previous.cells_[static_cast<std::size_t>(cy) * w + box.x1] + 1, &cells_[static_cast<std::size_t>(cy) * w + box.x0]);
  }
  updateFrom(previous);
}

void Costmap::updateFrom(const Costmap& previous) {
  // The cells whose distance changed (checks the geometry and that the horizon is finite) ...
  differFromBase_ = field_.update(grid_, changed_);
  for (const CellBox& box : differFromBase_) computeCells(box);
  // ... and those whose state changed at the same distance (unknown <-> occupied, unknown <-> free).
  for (const CellBox& box : changed_) {
    const CellBox b = box.clipped(grid_.width(), grid_.height());
    differFromBase_.push_back(b);
    for (int cy = b.y0; cy <= b.y1; ++cy)
      for (int cx = b.x0; cx <= b.x1; ++cx)
        if (grid_.at(cx, cy) != previous.grid_.at(cx, cy)) computeCells(CellBox{cx, cy, cx, cy});
  }
  mergeWhereCheaper(differFromBase_, 0);
}

std::uint8_t Costmap::freeCellValue(double d) const {
  // A tolerance far below a cell, so an l1 computed with rounding (0.09999...) still covers
  // the cells exactly l1 away.
  const double eps = 1e-6 * grid_.resolution();
  if (d <= l1_ + eps) return costs::kInscribed;
  // Nav2's inflation: (253 - 1) * exp(-lambda_c (l - l1)), truncated.
  if (d <= params_.inflation_radius + eps)
    return static_cast<std::uint8_t>((costs::kInscribed - 1) * std::exp(-params_.cost_scaling_factor * (d - l1_)));
  return costs::kFree;
}

std::uint8_t Costmap::cellValue(CellState state, float storedDistance) const {
  if (state == CellState::Occupied) return costs::kLethal;
  if (state == CellState::Unknown) return params_.unknown_is_obstacle ? costs::kLethal : costs::kUnknown;
  const long long k = squaredCells(storedDistance, grid_.resolution());
  if (k < 0) return freeCellValue(storedDistance);
  if (static_cast<std::size_t>(k) < freeValueBySquaredCells_.size()) return freeValueBySquaredCells_[k];
  return freeCellValue(std::sqrt(static_cast<double>(k)) * grid_.resolution());
}

void Costmap::computeCells(const CellBox& box) {
  for (int cy = box.y0; cy <= box.y1; ++cy)
    for (int cx = box.x0; cx <= box.x1; ++cx)
      cells_[static_cast<std::size_t>(cy) * grid_.width() + cx] =
          cellValue(grid_.at(cx, cy), static_cast<float>(field_.cellDistance(cx, cy)));
}

std::uint8_t Costmap::cellCost(int cx, int cy) const {
  if (!grid_.inside(cx, cy)) return costs::kLethal;
  return cells_[static_cast<std::size_t>(cy) * grid_.width() + cx];
}

std::uint8_t Costmap::cost(double x, double y) const {
  int cx = 0, cy = 0;
  if (!grid_.worldToCell(x, y, cx, cy)) return costs::kLethal;
  return cellCost(cx, cy);
}

double Costmap::distance(double x, double y) const { return field_.interpolate(x, y); }

double Costmap::softCostAtDistance(double l) const {
  // eq. 15-16: F = C_max for l < l1; C_max exp(-lambda_c (l - l1)) for l1 <= l < l2; 0 for l >= l2.
  if (l >= params_.inflation_radius) return 0.0;
  if (l < l1_) return params_.c_max;
  return params_.c_max * std::exp(-params_.cost_scaling_factor * (l - l1_));
}

double Costmap::softCost(double x, double y) const {
  if (!grid_.containsPoint(x, y)) return params_.c_max;
  return softCostAtDistance(distance(x, y));
}

}  // namespace kinonav
