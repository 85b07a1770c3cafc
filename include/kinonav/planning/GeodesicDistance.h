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
/// time-plus-soft-cost part rho T + rho_c integral F ds of the front end's cost (eq. 13, 18).

#include "kinonav/map/Costmap.h"

#include <algorithm>
#include <cstdint>
#include <limits>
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
  /// by it. 1.0824 = 1 / cos 22.5 deg for a direction-independent rate; 1 when the rates are an
  /// octagonal gauge's (which the 8-connected grid measures exactly).
  double grid_ratio = 1.0824;
};

class GeodesicDistance {
public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Coarse cells of about \p cellSize metres (a whole number of costmap cells). A coarse cell is
  /// free when ANY costmap cell in it has a cost below \p costThreshold (optimistic: a passage the
  /// robot centre can use is never closed; its freeness is looked up when first needed).
  /// Throws std::invalid_argument unless cellSize > 0, per_metre > 0 and soft_per_metre >= 0.
  GeodesicDistance(const Costmap& costmap, std::uint8_t costThreshold, double cellSize, GeodesicCostRate rate = {});

  /// Restarts from a goal at (gx, gy); the search heads for (hintX, hintY) first (the start).
  /// Returns false when the goal's coarse cell is not free (then every distance is kUnreachable).
  bool setGoal(double gx, double gy, double hintX, double hintY);

  /// Cost of the cheapest grid path from the centre of the coarse cell holding (x, y) to the goal's
  /// (with the default rate: its length [m]); exact for the 8-connected grid (steps of one cell or a
  /// cell diagonal, each costing its length times the mean rate of its two cells). kUnreachable when
  /// (x, y) is outside the map, in a non-free coarse cell, or not connected to the goal.
  double distance(double x, double y);

  /// distance() made a lower bound of the cost of any continuous path from (x, y) itself: divided
  /// by grid_ratio (1.0824 by default: how much longer an 8-connected path can be than a straight
  /// one) and less the cost of a cell diagonal at maxRate() (the start is not at its cell's
  /// centre); kUnreachable as there.
  double lowerBound(double x, double y);

  double cellSize() const { return cell_; }
  /// The largest rate any cell can have (per_metre + soft_per_metre * C_max): bounds the cost of
  /// the part of a path inside one cell, for callers that correct for the cell-centre start.
  double maxRate() const {
    return std::max(rate_.per_metre, rate_.diagonal_per_metre) + rate_.soft_per_metre * costmap_->params().c_max;
  }
  /// Coarse cells expanded since setGoal() (work done).
  std::size_t expansions() const { return expansions_; }

private:
  enum : std::uint8_t { kUnknown = 0, kFree = 1, kBlocked = 2 };
  struct Entry;
  static bool worse(const Entry& a, const Entry& b);
  bool freeCell(int index);
  void expandUntilClosed(int target);
  double heuristicTo(int index) const;
  double cellRate(int index) const;

  const Costmap* costmap_;
  std::uint8_t threshold_;
  int factor_ = 1;       ///< costmap cells per coarse cell side
  double cell_ = 0.0;    ///< coarse cell size [m]
  int width_ = 0, height_ = 0;
  GeodesicCostRate rate_;
  std::vector<std::uint8_t> occupancy_;  ///< per coarse cell: unknown / free / blocked (lazily filled)
  std::vector<double> rate_of_;           ///< per free coarse cell: its soft cost per metre (set with occupancy_)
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
