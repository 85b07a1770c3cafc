#include "kinonav/map/Costmap.h"

#include "kinonav/common/InputError.h"

#include <atomic>
#include <cmath>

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
double exactCellDistance(double stored, double resolution) {
  const double cells = stored / resolution;
  if (!(cells < 1024.0)) return stored;
  return std::sqrt(std::round(cells * cells)) * resolution;
}

}  // namespace

Costmap::Costmap(const OccupancyGrid& grid, const RobotModel& robot, CostmapParams params)
    : id_(nextCostmapId()), grid_(grid), params_((validate(params), params)) {
  field_ = DistanceField(grid_, DistanceFieldOptions{params_.unknown_is_obstacle, true, params_.distance_horizon});
  l1_ = params_.inscribed_radius >= 0.0 ? params_.inscribed_radius : robot.inscribedRadius();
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
      cells_(previous.cells_) {
  field_.update(grid_, changed_);  // checks the geometry and that the horizon is finite
  for (const CellBox& box : changed_) computeCells(field_.affectedBy(box));
}

std::uint8_t Costmap::cellValue(CellState state, double storedDistance) const {
  // A tolerance far below a cell, so an l1 computed with rounding (0.09999...) still covers
  // the cells exactly l1 away.
  const double eps = 1e-6 * grid_.resolution();
  const double d = exactCellDistance(storedDistance, grid_.resolution());
  if (state == CellState::Occupied) return costs::kLethal;
  if (state == CellState::Unknown) return params_.unknown_is_obstacle ? costs::kLethal : costs::kUnknown;
  if (d <= l1_ + eps) return costs::kInscribed;
  // Nav2's inflation: (253 - 1) * exp(-lambda_c (l - l1)), truncated.
  if (d <= params_.inflation_radius + eps)
    return static_cast<std::uint8_t>((costs::kInscribed - 1) * std::exp(-params_.cost_scaling_factor * (d - l1_)));
  return costs::kFree;
}

void Costmap::computeCells(const CellBox& box) {
  for (int cy = box.y0; cy <= box.y1; ++cy)
    for (int cx = box.x0; cx <= box.x1; ++cx)
      cells_[static_cast<std::size_t>(cy) * grid_.width() + cx] = cellValue(grid_.at(cx, cy), field_.cellDistance(cx, cy));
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
