#pragma once
/// \file
/// Shortest 8-connected grid path to a goal through free space, computed lazily: a reverse
/// resumable A* (Silver 2005) from the goal towards a hint position, resumed whenever a cell that
/// is not yet closed is asked for. Kinodynamic A* uses it as the obstacle-aware part of its
/// heuristic (the "holonomic with obstacles" heuristic of Hybrid A*), on coarse cells.
///
/// A path's cost is its length weighted by a per-metre rate a + b F, where F is a lower bound of
/// the soft collision cost F(s) (eq. 15-16) over the coarse cell: with a = 1, b = 0 (the default)
/// the result is the grid distance in metres; with a = rho / v_max, b = rho_c it bounds the
/// time-plus-soft-cost part rho T + rho_c integral F ds of the front end's cost (eq. 13, 18); with
/// a = 0, b = rho_c the soft cost rho_c integral F ds alone.
///
/// Which steps the grid has (the centre's free space is the union of the free costmap cells, the
/// fine cells; a coarse cell is free when any fine cell in it is):
/// - an axis step between two coarse cells where a free fine cell on one side of their shared edge
///   touches (by a side or a corner) a free fine cell on the other side: where the centre can
///   cross that edge;
/// - a diagonal step A -> D where the centre can get from A to D through one of the two side cells
///   B, C (both axis steps A-B, B-D or A-C, C-D exist) or across the corner point itself (the fine
///   cells of A and D at the corner are free).
/// Why lowerBound() stays below the cost of every path the centre can take. Follow such a path P
/// through the coarse cells it visits: consecutive ones share an edge it crosses or a corner it
/// passes, so each change is an axis step or a corner-crossing diagonal of the grid (all its cells
/// free); the rules above only remove steps that no such P takes. Where P runs from a cell to a
/// diagonal neighbour through a side cell, it crosses both edges that open the diagonal, so the
/// shortcuts of the grid-ratio argument are there too: a grid path through P's cells costs at
/// most about grid_ratio times P (1 / cos 22.5 deg, the straight line's worst case, kGridRatio8),
/// and the centres lie within half a cell diagonal of P's ends (the end correction of
/// lowerBound()). That is an argument, not a proof: through a narrow door the grid path must pass
/// the door cell's centre, and from cell centres on the test's random cluttered maps it measured
/// up to 0.23 % above grid_ratio times the exact shortest path, which the end correction covers
/// there. Per-metre rates are the cells' least, half of a step in each of its cells. The tests
/// check the bound against exact shortest paths (visibility graphs over the fine cells' corners).
/// No (2, 1) steps: a 16-connected grid is at most 1.0275 times a straight line in free space,
/// but through clutter its centre-to-centre paths measured up to 1.067 times the exact shortest
/// path (the corridors force 8-connected moves), so dividing by 1.0275 would not be a bound.

#include "kinonav/map/Costmap.h"
#include "kinonav/planning/CoarseCells.h"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace kinonav {

/// Cost per metre of path in a coarse cell: per_metre + soft_per_metre * min F over the cell, with
/// per_metre replaced by diagonal_per_metre on diagonal steps when that is > 0 (a direction-dependent
/// time per metre: the octagonal speed gauge of a velocity lattice, VelocityGauge).
struct GeodesicCostRate {
  double per_metre = 1.0;
  double soft_per_metre = 0.0;
  double diagonal_per_metre = 0.0;  ///< 0 = per_metre
  /// How much more a grid path can cost than a continuous one at these rates: lowerBound() divides
  /// by it. kGridRatio8 for a direction-independent rate; 1 when the rates are an octagonal
  /// gauge's (which the 8-connected grid measures exactly).
  double grid_ratio = 1.0824;
};

inline bool operator==(const GeodesicCostRate& a, const GeodesicCostRate& b) {
  return a.per_metre == b.per_metre && a.soft_per_metre == b.soft_per_metre &&
         a.diagonal_per_metre == b.diagonal_per_metre && a.grid_ratio == b.grid_ratio;
}

/// grid_ratio of the 8-connected grid for a direction-independent rate: the worst length of a grid
/// path between two cell centres over their straight distance, 1 / cos 22.5 deg.
inline constexpr double kGridRatio8 = 1.0824;

class GeodesicDistance {
public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Coarse cells of about \p cellSize metres (a whole number of costmap cells). A coarse cell is
  /// free when ANY costmap cell in it has a cost below \p costThreshold, and neighbours as in the
  /// file comment (optimistic: a passage the robot centre can use is never closed; freeness and
  /// steps are looked up when first needed). Throws std::invalid_argument unless cellSize > 0,
  /// per_metre >= 0, soft_per_metre >= 0 (not both 0; per_metre 0 = the soft cost alone) and
  /// grid_ratio >= 1.
  GeodesicDistance(const Costmap& costmap, std::uint8_t costThreshold, double cellSize, GeodesicCostRate rate = {});
  /// The same on coarse cells shared with other grids (cells() of another one: the same costmap,
  /// threshold and cell size, their look-ups done once).
  GeodesicDistance(std::shared_ptr<CoarseCells> cells, GeodesicCostRate rate = {});

  /// Restarts from a goal at (gx, gy); the search heads for (hintX, hintY) first (the start).
  /// Returns false when the goal's coarse cell is not free (then every distance is kUnreachable).
  bool setGoal(double gx, double gy, double hintX, double hintY);

  /// Cost of the cheapest grid path from the centre of the coarse cell holding (x, y) to the goal's
  /// (with the default rate: its length [m]); exact for the grid of the file comment (steps of one
  /// cell or a cell diagonal, each costing its length times the mean rate of its two cells).
  /// kUnreachable when
  /// (x, y) is outside the map, in a non-free coarse cell, or not connected to the goal.
  double distance(double x, double y);

  /// distance() made a lower bound of the cost of any continuous path from (x, y) itself: divided
  /// by grid_ratio (1.0824 by default: how much longer an 8-connected path can be than a straight
  /// one) and less the cost of a cell diagonal at maxRate() (the start is not at its cell's
  /// centre); kUnreachable as there.
  double lowerBound(double x, double y);

  double cellSize() const { return cell_; }
  const std::shared_ptr<CoarseCells>& cells() const { return cells_; }
  const GeodesicCostRate& rate() const { return rate_; }
  /// The largest rate any cell can have (per_metre + soft_per_metre * C_max): bounds the cost of
  /// the part of a path inside one cell, for callers that correct for the cell-centre start.
  double maxRate() const {
    return std::max(rate_.per_metre, rate_.diagonal_per_metre) + rate_.soft_per_metre * costmap_->params().c_max;
  }
  /// Coarse cells expanded since setGoal() (work done).
  std::size_t expansions() const { return expansions_; }

private:
  struct Entry;
  static bool worse(const Entry& a, const Entry& b);
  /// cells_->free(index), and the cell's rate set when first seen free.
  bool freeCell(int index);
  void expandUntilClosed(int target);
  double heuristicTo(int index) const;
  double cellRate(int index) const { return rate_of_[static_cast<std::size_t>(index)]; }

  std::shared_ptr<CoarseCells> cells_;
  const Costmap* costmap_;
  int factor_ = 1;       ///< costmap cells per coarse cell side
  double cell_ = 0.0;    ///< coarse cell size [m]
  int width_ = 0, height_ = 0;
  GeodesicCostRate rate_;
  /// Per coarse cell: its cost per metre (per_metre until the cell is seen free, then with its soft
  /// cost; rateSet_ marks those seen when soft_per_metre > 0).
  std::vector<double> rate_of_;
  std::vector<std::uint8_t> rateSet_;
  double diagonalExtra_ = 0.0;  ///< diagonal_per_metre - per_metre (0: one rate for every step)
  // Search state (reset by setGoal in time proportional to what was touched).
  std::vector<double> g_;
  std::vector<std::uint8_t> closed_;
  std::vector<std::uint32_t> touched_;
  struct Entry {
    double f;
    double g;
    int cell;
  };
  std::vector<Entry> open_;
  int goal_ = -1;
  int hintX_ = 0, hintY_ = 0;
  std::size_t expansions_ = 0;
};

}  // namespace kinonav
