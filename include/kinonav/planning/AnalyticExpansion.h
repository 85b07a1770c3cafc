#pragma once
/// \file
/// Kinodynamic A*'s analytic expansion (Nav2 Smac's AnalyticExpansion): from a state near the goal,
/// the shots that end on it, each executed as constant-control pieces that are checked like
/// primitives. The search decides where to shoot from and turns the segments into nodes.
///
/// Isotropic model: within shot_distance of a goal state, the OBVP cubic (eq. 9-11) to it
/// (DoubleIntegratorShot); a region without goal states is aimed at its nearest state at rest
/// (GoalAdapter::project). Omni model, per goal state: within line_shot_distance and in sight
/// along a free straight line, the turn-while-walking shot (OmniArcShot, at the first of its
/// turning speeds whose pieces are valid; with arc_shots) and the turn-walk-turn shot (OmniLineShot,
/// keeping the speed, then from a stop), both kept for the search to choose the cheaper; within shot_distance the cubic OmniShot, tried for 1, 1.4 and 2 times the OBVP's
/// duration, and when none reaches the goal, in two stages: to the goal position at rest, then a
/// turn on the spot.

#include "kinonav/planning/GoalAdapter.h"
#include "kinonav/planning/OmniHeuristic.h"

#include <cstddef>
#include <functional>
#include <limits>
#include <vector>

namespace kinonav {

class OmniMotion;
struct OmniPiece;

/// What the shots need from the search: its motion check and goal test.
struct ShotChecker {
  /// Checks the constant control \p u from \p from over \p duration as a primitive: fills \p end
  /// and the motion's cost (eq. 8, plus rho_c times eq. 17-19 with a soft cost).
  std::function<bool(const double* from, const double* u, double duration, double* end, double& cost)> motion;
  /// Goal distance of a state; \p satisfied = it satisfies the problem's goal.
  std::function<double(const double* x, bool& satisfied)> goalDistance;
  /// The state is inside the position bounds and valid (a projected region target).
  std::function<bool(const double* x)> validState;
  /// Every point of the straight segment from \p from's position to (x, y) is valid (omni).
  std::function<bool(const double* from, double x, double y)> lineOfSight;
};

/// The limits and reach of the shots.
struct ShotLimits {
  unsigned int n = 0;                ///< position dimensions (3 for the omni model: x, y, yaw)
  double rho = 1.0;                  ///< time weight rho of the OBVP
  double tau = 0.5;                  ///< primitive duration tau as searched
  double stepSize = 0.0;             ///< propagation step (0 = pieces of any length)
  std::vector<double> uLow, uHigh;   ///< control box (isotropic cubic)
  double shotDistance = 0.0;         ///< cubic shots within this position distance of a goal state
  double lineShotDistance = 0.0;     ///< omni: turn-walk-turn shots within this distance, in sight
  bool arcShots = false;             ///< omni: turn-while-walking shots (OmniArcShot) there too
  double omniPiece = 0.0;            ///< omni: piece duration of the cubic (about tau / 4, whole steps)
};

/// A candidate segment from the shot's start to the goal: its checked pieces, in order.
struct ShotSegment {
  std::vector<double> pieces;     ///< per piece: end state (2n), control (n), cost
  std::vector<double> durations;  ///< per piece
  double goalDistance = 0.0;      ///< goal distance of the last piece's end
};

/// The shots from one state.
struct ShotResult {
  std::vector<ShotSegment> segments;  ///< the shots that reached the goal, in the order tried
  std::size_t tried = 0;              ///< shots attempted
  std::size_t overBudget = 0;         ///< omni: planned shots dropped by the cost budget before any check
  bool goalInSight = false;           ///< omni: a goal state within line_shot_distance is in sight
};

class AnalyticExpansion {
public:
  /// The isotropic model's shots to \p targets (valid goal states) or, without targets, to the
  /// region \p goal.
  void reset(ShotChecker checker, ShotLimits limits, const GoalAdapter& goal, std::vector<GoalTarget> targets);
  /// The omni model's shots to \p targets.
  void resetOmni(ShotChecker checker, ShotLimits limits, const OmniMotion& motion, const OmniHeuristic& heuristic,
                 std::vector<OmniTarget> targets);

  /// Every shot from \p from ([p; v]) within reach, checked. Omni: a turn-walk-turn or
  /// turn-while-walking plan whose effort and time alone (eq. 8, the soft cost >= 0 left out)
  /// reach \p costBudget is dropped before its pieces are checked (it could not end cheaper), and
  /// ends its kind of shot as a valid one does (the slower turning speeds of the arc shot and the
  /// braked turn-walk-turn are for where the first plan is not valid).
  ShotResult shoot(const double* from, double costBudget = std::numeric_limits<double>::infinity()) const;
  /// Effort and time (eq. 8 without the soft cost) of \p plan from \p from, integrated piece by
  /// piece as the checker does; stops adding once it exceeds \p stopAbove.
  double planEffortTime(const double* from, const std::vector<OmniPiece>& plan,
                        double stopAbove = std::numeric_limits<double>::infinity()) const;

  /// Checks \p plan's pieces in turn from \p from (omni): each piece's end state (6 values) and
  /// cost; false at the first piece that is not valid (or for an empty plan).
  bool checkPieces(const double* from, const std::vector<OmniPiece>& plan, std::vector<double>& ends,
                   std::vector<double>& costs) const;
  /// The piece step of turn-walk-turn motions: the propagation step, else tau / 4.
  double lineShotStep() const;

private:
  void shootIsotropic(const double* from, ShotResult& result) const;
  /// The OBVP cubic from \p from to \p target (isotropic).
  void shootAt(const double* from, const GoalTarget& target, ShotResult& result) const;
  void shootOmni(const double* from, double costBudget, ShotResult& result) const;
  /// The turn-walk-turn shot from \p from to \p target (OmniLineShot); true when one was added.
  bool lineShot(const double* from, const OmniTarget& target, double costBudget, ShotResult& result) const;
  /// The turn-while-walking shot from \p from to \p target (OmniArcShot); true when one was added.
  bool arcShot(const double* from, const OmniTarget& target, double costBudget, ShotResult& result) const;
  /// \p plan's effort and time reach \p costBudget (counted in \p result).
  bool overBudget(const double* from, const std::vector<OmniPiece>& plan, double costBudget, ShotResult& result) const;
  /// Checks \p plan from \p from and adds it as a segment when its end satisfies the goal.
  bool addPlan(const double* from, const std::vector<OmniPiece>& plan, ShotResult& result) const;

  ShotChecker checker_;
  ShotLimits limits_;
  const GoalAdapter* goal_ = nullptr;
  std::vector<GoalTarget> targets_;
  const OmniMotion* omni_ = nullptr;  ///< the omni model, else nullptr
  const OmniHeuristic* omniHeuristic_ = nullptr;
  std::vector<OmniTarget> omniTargets_;
};

}  // namespace kinonav
