#pragma once
/// \file
/// Inflated costmap with Nav2 cell values and the paper's soft collision cost F(s) (eq. 15-16).

#include "kinonav/map/DistanceField.h"
#include "kinonav/map/OccupancyGrid.h"
#include "kinonav/robot/RobotModel.h"

#include <cstdint>
#include <limits>
#include <vector>

namespace kinonav {

/// Nav2 cell values.
namespace costs {
constexpr std::uint8_t kFree = 0;
constexpr std::uint8_t kMaxInflated = 252;
constexpr std::uint8_t kInscribed = 253;
constexpr std::uint8_t kLethal = 254;
constexpr std::uint8_t kUnknown = 255;
}  // namespace costs

struct CostmapParams {
  double inflation_radius = 0.8;     ///< l2 [m]: beyond it the cost is 0 (eq. 15)
  double cost_scaling_factor = 3.0;  ///< lambda_c [1/m]: decay rate of C(l) (eq. 16)
  double c_max = 1.0;                ///< C_max: soft cost inside the inscribed radius (eq. 15)
  /// l1 [m]; negative = the robot's inscribed radius.
  double inscribed_radius = -1.0;
  bool unknown_is_obstacle = true;   ///< unknown cells are lethal for planning (else free)
  /// [m] distance() reads at most this (the field stores min(l, horizon)); must exceed l2. Finite,
  /// it lets a costmap built from its predecessor recompute only the cells near what changed.
  double distance_horizon = std::numeric_limits<double>::infinity();
};

class Costmap {
public:
  Costmap() = default;
  /// Builds the distance field and the cell costs. l1 comes from \p robot unless params override it.
  Costmap(const OccupancyGrid& grid, const RobotModel& robot, CostmapParams params = {});
  /// The costmap of \p grid, computed from \p previous (same geometry and parameters, a finite
  /// distance_horizon) whose grid differs from \p grid only inside \p changed: only the cells within
  /// the horizon of a change are recomputed, and every value equals a fresh build's.
  Costmap(const Costmap& previous, OccupancyGrid grid, std::vector<CellBox> changed);
  /// The same costmap as Costmap(previous, grid, changed), in the storage of \p spare, the costmap
  /// \p previous was computed from (previous.baseId() == spare.id(), else std::invalid_argument):
  /// spare is first brought to previous's values where they differ, instead of copying all cells.
  /// \p spare is left empty.
  Costmap(Costmap&& spare, const Costmap& previous, OccupancyGrid grid, std::vector<CellBox> changed);

  /// Identity of this costmap, and of the one it was computed from with changedSinceBase() (0 when
  /// built from scratch): lets a consumer that holds data for the base update it the same way.
  std::uint64_t id() const { return id_; }
  std::uint64_t baseId() const { return baseId_; }
  const std::vector<CellBox>& changedSinceBase() const { return changed_; }

  const OccupancyGrid& grid() const { return grid_; }
  const DistanceField& distanceField() const { return field_; }
  const CostmapParams& params() const { return params_; }
  double resolution() const { return grid_.resolution(); }
  double l1() const { return l1_; }
  double l2() const { return params_.inflation_radius; }

  /// Nav2 value of cell (cx, cy): 254 lethal, 253 inscribed (distance <= l1), 252*exp(-lambda_c (l - l1))
  /// decaying to 0 at l2, 255 unknown when unknown is not an obstacle; outside the map 254.
  std::uint8_t cellCost(int cx, int cy) const;
  /// All cell values, row-major (index cy * width + cx): for searches that read every cell they visit.
  const std::uint8_t* cells() const { return cells_.data(); }
  /// Nav2 value at world point (x, y); out-of-map is lethal.
  std::uint8_t cost(double x, double y) const;
  /// Metres from (x, y) to the nearest obstacle (bilinear in the distance field); 0 outside.
  double distance(double x, double y) const;
  /// Soft cost F(s) of eq. 15-16 from distance(x, y): C_max inside l1, C_max exp(-lambda_c (l - l1))
  /// between l1 and l2, 0 beyond l2.
  double softCost(double x, double y) const;
  /// F(l) for a given distance l (eq. 15-16).
  double softCostAtDistance(double l) const;
  /// Nav2 value of a cell that is not an obstacle, at exact distance \p d from the nearest one.
  std::uint8_t freeCellValue(double d) const;
  /// True when (x, y) is inside the map and its cell is below lethal (the centre may be there).
  bool isTraversable(double x, double y) const { return cost(x, y) < costs::kLethal; }

private:
  /// Nav2 value of one cell from its state and its distance to the nearest obstacle.
  std::uint8_t cellValue(CellState state, float storedDistance) const;
  void computeCells(const CellBox& box);
  /// The update from previous (whose values this one holds) to grid_ with changed_.
  void updateFrom(const Costmap& previous);

  std::uint64_t id_ = 0;
  std::uint64_t baseId_ = 0;
  std::vector<CellBox> changed_;
  std::vector<CellBox> differFromBase_;  ///< hold every cell whose state, distance or value differs from the base's
  OccupancyGrid grid_;
  DistanceField field_;
  CostmapParams params_;
  double l1_ = 0.0;
  /// freeCellValue(sqrt(k) resolution) for the squared cell distances k up to just beyond l2.
  std::vector<std::uint8_t> freeValueBySquaredCells_;
  std::vector<std::uint8_t> cells_;
};

}  // namespace kinonav
