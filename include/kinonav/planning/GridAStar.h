#pragma once
/// \file
/// Traditional 8-connected grid A* as an OMPL geometric planner (the baseline the paper compares with).

#include "kinonav/map/Costmap.h"
#include "kinonav/planning/RadixHeap.h"

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace kinonav {

/// 8-connected grid A* on an SE(2) or R² (RealVectorStateSpace of dimension 2) geometric
/// SpaceInformation, producing an `ompl::geometric::PathGeometric` through cell centres.
///
/// - **Grid.** With a Costmap (setCostmap()) the grid is the costmap's: a cell is traversable when
///   its cost is below 253 (inscribed; 255 "unknown" counts as traversable because the costmap only
///   produces it when unknown space is allowed). Without a costmap the grid covers the state space's
///   x/y bounds with square cells of side `resolution`, and a cell is traversable when the state at
///   its centre satisfies the bounds and the SpaceInformation's validity checker (any checker works;
///   results are cached per cell until clear()). For SE(2) the checked states carry the start's yaw:
///   the path keeps the start heading (an omnidirectional robot can) and only the last state has the
///   goal's yaw.
/// - **Moves.** 8 neighbours, diagonal steps cost √2·resolution, orthogonal ones resolution; a
///   diagonal move needs both orthogonal neighbours traversable (no corner cutting), so the segment
///   between two cell centres stays inside traversable cells. Optionally (`check_motions`) every move
///   is also checked with the SpaceInformation's motion validator.
/// - **Cost.** step length × (1 + cost_weight · c / 252) with c the Nav2 cost of the cell entered
///   (capped at 252); c = 0 without a costmap. Octile distance heuristic (admissible for any
///   cost_weight ≥ 0, because the factor is ≥ 1).
/// - **Start and goal** are snapped to the cells containing them; their cells count as traversable
///   (the states themselves are valid). The path is start, the cell centres, goal (a centre is left
///   out when it equals the start/goal state or, for the start/goal cell, when it is not traversable).
///   Goals given as GoalState/GoalStates use the octile heuristic towards their cells; any other goal
///   is searched Dijkstra-style until a cell centre satisfies it.
/// - **Search.** A radix heap on f (RadixHeap.h: the octile heuristic is consistent, so popped f
///   never decreases) with lazy deletion (an improved node is pushed again and stale entries are
///   skipped when popped). One byte per cell holds open / closed and the move the cell was entered
///   by (dense in cache, and only the rows a search touched are reset by the next one); g lives in
///   an array mapped zeroed from the system (huge pages where the system has them), so only the
///   pages a search touches cost anything.
///   Neighbours are index offsets, with bounds checks only on the grid's border. Ties on f (f
///   within 2^-36 of each other, relatively: below g's own rounding noise) pop newest first. The
///   termination condition is polled every 256 expansions; on timeout or when the goal is
///   unreachable the path to the closed cell nearest the goal is reported as an approximate solution.
///
/// Parameters (ParamSet): `cost_weight` (≥ 0, default 0), `resolution` (metres per cell when no costmap
/// is set; 0 = the problem context's costmap resolution, else the state space's longest valid segment length), `check_motions` (bool, default 0).
/// Planner data: the solution path's states and edges, property `expansions INTEGER`.
class GridAStar : public ompl::base::Planner {
public:
  explicit GridAStar(const ompl::base::SpaceInformationPtr& si);
  ~GridAStar() override;

  /// True when \p si's state space is SE(2) or a 2-D RealVectorStateSpace and \p si is not a control
  /// SpaceInformation; otherwise false with the reason in \p why (if given).
  static bool supports(const ompl::base::SpaceInformationPtr& si, std::string* why = nullptr);

  /// Plans on this costmap's cells (the fast path: no validity checker calls for cells). nullptr =
  /// use the validity checker over the state space's bounds. Unless called, setup() takes the grid
  /// from a kinonav problem's context (ProblemContext): the costmap's cells for the robot centre in
  /// the plane at cost threshold 253, else cells of the costmap's resolution (unless `resolution` is set).
  void setCostmap(std::shared_ptr<const Costmap> costmap);
  /// The costmap set, else the one the problem context gives (see setCostmap()).
  std::shared_ptr<const Costmap> getCostmap() const;

  /// Weight w of the cell cost: step cost × (1 + w·cost/252). Throws std::invalid_argument when w < 0.
  void setCostWeight(double w);
  double getCostWeight() const { return costWeight_; }
  /// Cell side [m] used without a costmap; 0 = longest valid segment length. Throws when < 0.
  void setResolution(double r);
  /// The resolution set, else the problem context's when it plans on cells checked by the validity
  /// checker, else 0.
  double getResolution() const;
  /// Also check every move with the motion validator (slower; default off).
  void setCheckMotions(bool check) { checkMotions_ = check; }
  bool getCheckMotions() const { return checkMotions_; }

  /// Nodes expanded (popped and closed) by the last solve().
  std::uint64_t expansions() const { return expansions_; }
  /// Grid size used by the last solve()/setup().
  int gridWidth() const { return width_; }
  int gridHeight() const { return height_; }
  double cellSize() const { return cellSize_; }

  void setup() override;
  void clear() override;
  using ompl::base::Planner::solve;  // keep solve(double seconds) visible
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Unmaps one of the search's arrays (mapped zeroed from the system).
  struct MappedDeleter {
    std::size_t bytes;  // the mapping's length
    void operator()(void* p) const;
  };

private:
  /// Open-list entry under key f. A cell's first pop carries its least g (its h is fixed, so the
  /// least key is the least g); later entries of the cell find it closed and are skipped.
  struct Node {
    std::int32_t cell;
  };
  enum CellFlag : std::uint8_t { kUnknown = 0, kFree = 1, kBlocked = 2 };

  void configureGrid();
  void prepareSearchArrays();
  bool cellOf(const ompl::base::State* s, int& cx, int& cy) const;
  void setCellCentre(ompl::base::State* s, int cx, int cy) const;
  /// The cell's own traversability: the costmap's value, or the validity checker's (cached in flags_).
  bool cellTraversable(std::int32_t cell);
  /// The grid a kinonav problem's context gives: its costmap for the fast path (then \p resolution
  /// 0), else nullptr and the costmap's resolution in \p resolution (0 without a context).
  std::shared_ptr<const Costmap> contextGrid(double& resolution) const;
  double cellCostFactor(std::int32_t cell) const;
  double heuristic(int cx, int cy) const;
  ompl::base::State* centreState(int cx, int cy);

  std::shared_ptr<const Costmap> costmap_;
  bool costmapChosen_ = false;  ///< setCostmap() was called: the problem context does not decide the grid
  double costWeight_ = 0.0;
  double resolution_ = 0.0;
  bool checkMotions_ = false;

  // Grid geometry (set by configureGrid()).
  bool isSE2_ = false;
  int width_ = 0;
  int height_ = 0;
  double cellSize_ = 0.0;
  double originX_ = 0.0;
  double originY_ = 0.0;
  double checkYaw_ = 0.0;

  /// Per-cell search state, one byte: kUnvisited / kOpen / kClosed in the low 2 bits, the move the
  /// cell was entered by (index into the 8 moves, kNoParent for a start) above them.
  std::unique_ptr<std::uint8_t[], MappedDeleter> state_;
  std::unique_ptr<double[], MappedDeleter> g_;  // valid where state_ is open or closed
  std::size_t cellCount_ = 0;
  std::size_t touched_[2] = {0, 0};  // cells [begin, end) holding what the last search set in state_: reset by the next
  std::vector<std::uint8_t> flags_;  // CellFlag cache for the validity checker path
  RadixHeap<Node> open_;  // f never decreases along a pop sequence: the octile heuristic is consistent
  std::vector<std::pair<int, int>> goalCells_;  // enumerable goals' cells (heuristic targets)
  std::vector<std::int32_t> endpointCells_;      // start and goal cells: traversable by fiat
  std::vector<ompl::base::State*> starts_;       // copies: pis_ hands each start out only once
  std::vector<ompl::base::State*> goals_;

  ompl::base::State* scratch_ = nullptr;
  ompl::base::State* scratch2_ = nullptr;
  std::uint64_t expansions_ = 0;
  std::shared_ptr<ompl::geometric::PathGeometric> lastPath_;  // owns the planner data's states
  bool lastExact_ = false;
};

}  // namespace kinonav
