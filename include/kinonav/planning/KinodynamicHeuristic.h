#pragma once
/// \file
/// Kinodynamic A*'s heuristic (paper §III-B, eq. 9-12) as one piece, built once per solve: the OBVP
/// cost to the goal state minimised over durations T >= T_min (the isotropic model's bound), T_min
/// from the velocity limits, and the two obstacle-aware bounds both models share: the minimum travel
/// time along a coarse grid (GeodesicDistance) and the time-plus-soft-cost bound of eq. 13, 18.
/// The search weighs the value (lambda) and decides what an infinite value means (no way there).
/// The grids' storage is kept across solves (see buildGeodesic): a solve of the same map restarts
/// them instead of allocating and filling them again.

#include "kinonav/planning/GeodesicDistance.h"
#include "kinonav/planning/GoalAdapter.h"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace kinonav {

class Costmap;

/// What the heuristic needs to know of the problem's limits (n position axes).
struct HeuristicLimits {
  unsigned int n = 0;
  double rho = 1.0;                 ///< time weight of eq. 5
  std::vector<double> speedCap;     ///< per-axis speed bound (0 = none on that axis)
  double maxSpeed = 0.0;            ///< bound on |v| over the position axes (0 = none)
  double speedCapNorm = 0.0;        ///< the speed bound of the region bound and the geodesic's default
};

/// The obstacle-aware bounds' grid: the checker's costmap and hard threshold, the goal and a start hint.
struct GeodesicProblem {
  const Costmap* costmap = nullptr;
  std::uint8_t costThreshold = 0;
  double cellSize = 0.25;           ///< obstacle_heuristic_resolution [m]
  double goalX = 0.0, goalY = 0.0;
  double startX = 0.0, startY = 0.0;
  /// Speed converting the geodesic length to time (> 0).
  double speed = 0.0;
  /// rho_c of the soft-cost bound; negative = no soft-cost bound.
  double rhoC = -1.0;
  /// Least time per metre along the grid's axis and diagonal steps, and the grid ratio of
  /// GeodesicCostRate, of the search's velocity set (VelocityGauge); axisTime = 0: the speed bound
  /// (1 / speed per metre in every direction, ratio 1.0824).
  double axisTime = 0.0, diagonalTime = 0.0, gridRatio = kGridRatio8;
  /// Subtracted from both bounds [s of travel]: the stretch near the goal that a shot covers at
  /// speeds outside the velocity set.
  double slackTime = 0.0;
};

class KinodynamicHeuristic {
public:
  static constexpr double kUnreachable = std::numeric_limits<double>::infinity();

  /// Starts a solve: the limits, no obstacle-aware bounds (the grids built before are kept for reuse).
  void reset(HeuristicLimits limits);
  /// Builds the obstacle-aware bounds (lazy grid searches from the goal towards the start); false
  /// (and none) when the goal's coarse cell is not free. A grid of the same costmap (the same
  /// object and id()), threshold, cell size and cost rate as one built before is restarted from the
  /// goal (GeodesicDistance::setGoal: the same values as a new grid) instead of allocated again;
  /// the grids of the last kKeptCellSizes cell sizes are kept (the anytime search uses two).
  bool buildGeodesic(const GeodesicProblem& problem);
  bool hasGeodesic() const { return geodesic_ != nullptr; }
  /// The minimum-time grid (omni guidance walks down it); nullptr without one.
  GeodesicDistance* geodesic() { return geodesic_; }
  /// Grids (GeodesicDistance) allocated by this heuristic so far: a build that restarts kept grids
  /// adds none (diagnostics and tests).
  std::size_t gridsAllocated() const { return gridsAllocated_; }
  static constexpr std::size_t kKeptCellSizes = 2;

  /// Obstacle-aware lower bound on the travel time from (x, y) [s]: 0 without the grid,
  /// kUnreachable where no grid path leads to the goal.
  double minimumTime(double x, double y);
  /// Lower bound on rho T + rho_c integral F ds (eq. 13, 18) from (x, y): 0 without the soft-cost
  /// grid, kUnreachable where no grid path leads to the goal. Effort is >= 0, so this alone bounds
  /// the completion's cost too.
  double timeAndSoftCost(double x, double y);
  /// Adds a third grid on the same cells (after buildGeodesic with rhoC > 0; false, and none,
  /// otherwise or when it is there already): path cost rho_c F_min per metre, no time.
  bool buildSoftAlone();
  /// Lower bound on rho_c integral F ds alone from (x, y) (0 without buildSoftAlone's grid,
  /// kUnreachable where no grid path leads to the goal): a bound on the soft part of the cost that
  /// a bound on the effort and time part (OmniHeuristic) may be added to, the two being separate
  /// terms of the cost (eq. 19).
  double softCost(double x, double y);

  /// T_min to \p goal from state \p x ([p; v]): no feasible trajectory is faster than the velocity
  /// limits allow, nor than \p minimumTime.
  double minimumDuration(const double* x, const double* goal, double minimumTime) const;
  /// J* of eq. 9-11: the least OBVP cost over the targets for T >= T_min (free end velocity where
  /// the target allows it).
  double obvpBound(const double* x, const std::vector<GoalTarget>& targets, double minimumTime) const;
  /// A region without goal states: rho times its distance over the speed bound (eq. 5), else 0.
  double regionBound(const GoalAdapter& goal, const double* x) const;

private:
  /// The grids of one coarse-cell size on one costmap: their CoarseCells and one grid per role.
  enum Role { kTime, kTimeAndSoft, kSoftAlone, kRoles };
  struct GridSet {
    const Costmap* costmap = nullptr;
    std::uint64_t costmapId = 0;
    std::uint8_t threshold = 0;
    double cellSize = 0.0;
    std::shared_ptr<CoarseCells> cells;
    std::array<std::unique_ptr<GeodesicDistance>, kRoles> grids;
    std::uint64_t lastUse = 0;
  };
  /// The kept set of \p p's costmap, threshold and cell size (made, replacing the least recently
  /// used one, when there is none).
  GridSet& gridSet(const GeodesicProblem& p);
  /// \p set's grid of \p role at \p rate (allocated unless kept at that rate), restarted from the
  /// goal of problem_; nullptr when the goal's coarse cell is not free.
  GeodesicDistance* restart(GridSet& set, Role role, const GeodesicCostRate& rate);

  HeuristicLimits limits_;
  double geodesicSpeed_ = 0.0;
  double slackTime_ = 0.0;
  double slackCost_ = 0.0;  ///< rho * slackTime_
  GeodesicProblem problem_;  ///< of the grids built
  // The grids of this solve (in active_), nullptr when not built.
  GeodesicDistance* geodesic_ = nullptr;
  /// Same grid, path cost rho / v_max + rho_c F per metre.
  GeodesicDistance* softGeodesic_ = nullptr;
  /// Same grid, rho_c F per metre (no time).
  GeodesicDistance* softAloneGeodesic_ = nullptr;
  GridSet* active_ = nullptr;
  std::vector<std::unique_ptr<GridSet>> kept_;  ///< at most kKeptCellSizes
  std::uint64_t uses_ = 0;
  std::size_t gridsAllocated_ = 0;
};

}  // namespace kinonav
