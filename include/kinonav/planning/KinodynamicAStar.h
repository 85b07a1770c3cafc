#pragma once
/// \file
/// Kinodynamic A* (paper §III) as an OMPL control planner: search over constant-acceleration motion
/// primitives of a double integrator with the OBVP heuristic (eq. 9-12), hard collision checks and
/// the soft collision cost of eq. 13-19, closing with an analytic OBVP "shot" to the goal.

#include "kinonav/planning/AnalyticExpansion.h"
#include "kinonav/planning/CellIndex.h"
#include "kinonav/planning/CentrePath.h"
#include "kinonav/planning/GeodesicDistance.h"
#include "kinonav/planning/GoalAdapter.h"
#include "kinonav/planning/KinodynamicHeuristic.h"
#include "kinonav/planning/OmniHeuristic.h"
#include "kinonav/planning/SearchCorridor.h"
#include "kinonav/planning/VelocityGauge.h"

#include <ompl/base/Planner.h>
#include <ompl/control/SpaceInformation.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <unordered_set>
#include <vector>

namespace kinonav {

class DoubleIntegratorValidityChecker;

class KinodynamicObjective;
class OmniMotion;

/// Why the last solve() stopped.
enum class SearchTermination {
  NotRun,
  Solved,                ///< reached the goal (a goal node was expanded or a shot was taken)
  OpenListExhausted,     ///< every reachable cell expanded: the goal is unreachable at this resolution
  ExpansionLimit,        ///< max_expansions reached
  TerminationCondition,  ///< the planner termination condition fired (time limit)
  InvalidStart,          ///< no start state is valid (collision or outside the position bounds)
  InvalidGoal            ///< every goal state is in collision or outside the position bounds
};
const char* toString(SearchTermination t);

/// Counters of the last solve().
struct SearchStatistics {
  std::size_t expansions = 0;       ///< nodes taken from the open list and expanded
  std::size_t generated = 0;        ///< nodes created (primitives that passed every check)
  std::size_t decreaseKeys = 0;     ///< open cells whose node was replaced by a cheaper one
  std::size_t shotsTried = 0;       ///< analytic expansions attempted
  std::size_t shotsValid = 0;       ///< ... that passed every check
  std::size_t shotsOverBudget = 0;  ///< ... dropped before their checks: their cost reaches the incumbent (anytime, omni)
  std::size_t validityChecks = 0;   ///< calls to the state validity checker
  double bestGoalDistance = 0.0;    ///< goal distance of the returned path's end
  double solutionCost = 0.0;        ///< g of the returned path's end
  std::size_t improvements = 0;     ///< anytime: solutions reported after the first
  std::size_t reexpansions = 0;     ///< expansions of a cell expanded before (anytime)
  double finalLambda = 0.0;         ///< lambda of the last search iteration (anytime: the last one begun)
};

/// One solution an anytime solve() reported (see KinodynamicAStar::setAnytime).
struct AnytimeSolution {
  double cost = 0.0;           ///< g of the path's end
  double lambda = 0.0;         ///< heuristic weight of the iteration that found it
  std::size_t expansions = 0;  ///< expansions so far (all iterations)
  double seconds = 0.0;        ///< wall time since solve() began
  bool corridor = false;       ///< found by a corridor round (anytime_corridor_radius)
};

/// One iteration (round) of an anytime solve() (the first is the one-shot search's).
struct AnytimeRound {
  double lambda = 0.0;
  std::size_t open = 0;          ///< nodes in the open list and INCONS when the round began
  std::size_t expansions = 0;    ///< expansions in this round
  std::size_t reexpansions = 0;  ///< ... of cells expanded before (this round or an earlier one)
  double startCost = 0.0;        ///< best solution's cost when the round began (inf in the first)
  double endCost = 0.0;          ///< ... when it ended
  double seconds = 0.0;          ///< wall time of the round
  bool finished = false;         ///< ended because no open node could improve the solution at lambda
  bool corridor = false;         ///< a corridor round: open nodes near the incumbent only (anytime_corridor_radius)
};

/// Kinodynamic A* for an ompl::control::SpaceInformation whose state space is a
/// RealVectorStateSpace of dimension 2n (n positions, then n velocities) and whose control space
/// is a RealVectorControlSpace of dimension n (accelerations), for any n >= 1.
///
/// Motion primitives: (2 mu + 1)^n constant accelerations spread over the control bounds (mu steps
/// on each side of 0), each held for tau (eq. 6). At the first expansion from a moving start with a
/// start acceleration set (setStartAcceleration), the current acceleration is kept for several
/// durations (tau/4 ... 2 tau) and only lattice accelerations within max_start_acceleration_jump of
/// it are tried, so a replanned trajectory joins the executed one without an acceleration jump; if
/// none of those survives, all primitives are tried.
///
/// Feasibility of a primitive: velocity inside the state space's velocity bounds per axis and
/// inside max_speed in norm (when set) over the whole duration (velocity is affine in t, so both
/// are checked exactly at the ends; a start above a limit may only move back towards it); position
/// inside the state space's position bounds and si->isValid() at samples no more than
/// collision_resolution apart along the motion (the condition after eq. 14). The planner owns the
/// velocity limits: the validity checker sees each sample with its velocity clamped into them, so
/// a checker that also tests the bounds (as kinonav's does) does not reject a start that is
/// slightly too fast, or the primitives that slow it down.
///
/// Propagation: in closed form when the SpaceInformation's propagator is a
/// kinonav::DoubleIntegratorPropagator, else through the user's propagator (si's StatePropagator
/// called in steps of at most collision_resolution / v_cap, where v_cap is max_speed or the norm of
/// the velocity bounds; the velocity rules are then checked at those steps).
///
/// Cost g: with a KinodynamicObjective, its primitiveCost() (eq. 8 + rho_c * eq. 18-19) and its
/// rho, rho_c (the planner's rho / rho_c parameters are then ignored); otherwise effort + time,
/// (|u|^2 + rho) tau per primitive.
///
/// Heuristic h = lambda_heuristic * J*, where J* is the OBVP cost (eq. 9-11) to the goal state
/// minimised over durations T >= T_min, T_min = max(max_i |dp_i| / v_max_i, |dp| / max_speed).
/// J*(T) is the least effort + rho T of ANY trajectory of duration T to the goal (no obstacles, no
/// limits), and every feasible trajectory takes at least T_min under the velocity limits, so
/// h <= the cost of every feasible completion: with lambda_heuristic = 1 it is admissible for the
/// collision-free problem, and also with rho_c > 0 because the soft term only adds (F >= 0). It is
/// also consistent (a primitive followed by any completion is itself a completion), so with
/// lambda = 1 nodes leave the open list in non-decreasing f. With a goal tolerance the search stops
/// within the tolerance of the goal, where h (aimed at the goal state itself) may exceed the
/// remaining cost by at most the cost of that last stretch.
///
/// Obstacle-aware minimum duration (obstacle_heuristic, on by default; 2-D problems whose checker
/// is kinonav's DoubleIntegratorValidityChecker): a lazily computed 8-connected grid distance d to
/// the goal over coarse cells that contain any free costmap cell (GeodesicDistance) raises T_min to
/// (d / 1.0824 - sqrt(2) s) / v_max (s the coarse cell size; 1.0824 bounds how much longer an
/// 8-connected path is than a straight one), and nodes with no grid path to the goal are dropped.
/// Rooms and dead ends then stop attracting the search. That bound is admissible only up to the
/// grid's discretisation (a continuous path that hugs cell corners can be shorter than the grid
/// allows), so the strict statement above holds with obstacle_heuristic = false.
///
/// Soft-cost bound (soft_cost_heuristic, on by default; with the obstacle-aware heuristic and a
/// KinodynamicObjective with rho_c > 0 whose costmap is the checker's): a second lazy grid search
/// whose path cost per metre is rho / v_max + rho_c F_min, F_min the least soft cost F (eq. 15-16)
/// anywhere in the coarse cell, bounds rho T + rho_c integral F ds (eq. 13, 18) of every completion;
/// h = lambda * max(J*, that bound corrected for the grid as above). Without it the soft cost of
/// corridors and doors narrower than 2 l2 is invisible to h, and with rho_c = 5 the search spends
/// most of its expansions rediscovering it.
///
/// Lattice speed bound (velocity_gauge_heuristic; default -1 = in anytime mode only, 1 = always,
/// 0 = never): when every velocity the search can hold lies on one lattice (the isotropic closed-form
/// primitives of one duration, starts whose velocity is a whole number of steps u tau, no
/// start-acceleration primitives from a moving start), the two grids charge each step the least
/// time of any motion with those velocities (VelocityGauge: for jueying_mini 1 / 0.75 s/m along the
/// axes and 1 / 0.707 s/m along the diagonals, which the 8-connected grid measures exactly, so the
/// time part is not divided by 1.0824), less shot_distance times the gap between the gauge's slowest
/// heading and the speed bound (a shot leaves the lattice). Up to the same grid discretisation as
/// above it bounds every completion on the search's lattice (not every continuous trajectory). On
/// the real-map queries it raises h at the start by about 8 % and lowers the lambda = 1 search's
/// expansions by 10-40 % (benchmarks/results/kinodynamic_astar.md).
///
/// Search: one node per cell of (position cells of size `resolution`, velocity cells of size
/// velocity_resolution unless that is 0); a cell is closed once expanded; a cheaper arrival in an open cell replaces
/// its node and is pushed again (the stale heap entry is skipped when popped). The goal test uses
/// the problem's goal (GoalRegion distance <= goal_tolerance when that parameter is > 0, else the
/// goal's own isSatisfied). Within shot_distance of a goal state the OBVP cubic to it is tried; it
/// is executed as constant-acceleration pieces (each cubic segment of at most tau/2 becomes two
/// pieces holding a(t_k + d/6) and a(t_k + 5d/6) for a segment of duration d, which end exactly on the cubic's state at the
/// segment's end) and those pieces are checked like primitives, and the shot's end is queued with
/// f = g; a failed shot does not end the search. When the termination condition fires, the
/// expansions run out or the open list empties, the path to the node closest to the goal is
/// returned as an approximate solution (its end velocity is that node's own).
///
/// Planning models (parameter `model`). "isotropic" is the above: the n-D double integrator of the
/// paper. "omni" plans a legged robot over (x, y, yaw) within its body-frame limits, on the problem
/// of an OmniPropagator (6-D state x, y, yaw, vx, vy, wz with world-frame velocity; 3-D control,
/// the body-frame acceleration and the yaw acceleration; see OmniMotion for how body velocity and
/// acceleration are defined and why a primitive within the limits at both ends is within them
/// throughout). Its pieces: a pruned body-frame lattice ((2 mu + 1) x 3 x 3 controls: mu steps of
/// acc_lim_x forward/backward, -acc_lim_y, 0, acc_lim_y laterally, -acc_lim_theta, 0,
/// acc_lim_theta in yaw), each primitive accepted when OmniMotion::velocityAllowed (exact); the
/// cost effort + rho T + rho_c soft cost with the world-frame effort integral |a_w|^2 + alpha^2
/// (OmniMotion::effort) and the soft cost sampled as eq. 17-19; the heuristic OmniHeuristic (the
/// 3-axis OBVP lower bound with T_min from the largest planar speed, the turn and the geodesic
/// bound, yaw wrap-around handled) with the same obstacle-aware and soft-cost bounds as above, and
/// in anytime mode from the second iteration on (below) one more: OmniHeuristic's bound (effort +
/// rho T) plus a third grid's bound on rho_c integral F ds alone (rate rho_c F_min per metre), the
/// two parts of the cost being separate terms (eq. 19); h is then max(that sum, the time-plus-soft
/// bound) (the sum charges the start and goal turns that the time-plus-soft grid does not see);
/// two shots: from every expanded node within line_shot_distance that sees the goal along a free
/// straight line, the turn-walk-turn shot OmniLineShot (face the goal, walk forward to it at the
/// limits, turn to the goal yaw at rest); within shot_distance the cubic OmniShot (the cubic
/// tracked by body-frame pieces of about tau / 4, each checked like a
/// primitive, tried for 1, 1.4 and 2 times the OBVP's duration, and when none reaches the goal, in
/// two stages: to the goal position at rest, then a turn on the spot); a node whose g + h / lambda
/// reaches the best shot's cost tries none. Guidance (jump_distance): a node that does not see the
/// goal adds one turn-walk motion to rest at the farthest point in sight (up to jump_distance)
/// along the geodesic bound's descent, as a node of its cell, once per coarse cell and yaw octant
/// (a motion primitive of its own; the search still decides); closed-set cells of (x, y at
/// `resolution`, yaw at `yaw_resolution` and the yaw rate in `yaw_rate_cells` cells, by default
/// three: turning right, not turning, left, so that a primitive that starts a turn does not lose
/// its cell to its cheaper twin that does not turn; with velocity_resolution > 0 also the body
/// forward velocity at that size; a search without velocity cells that runs dry is repeated once with cells of 0.4 m/s, since the
/// first arrival in a narrow passage may be too fast to turn there, and in that retry a turn on the
/// spot, whose first primitives from rest end in the cell they start in, is kept as an InCellTurn
/// node without a cell of its own, up to 3 in a row, so that the robot can turn where it cannot walk). "auto" (default) is omni on
/// an OmniPropagator's problem and isotropic otherwise; naming a model the problem does not have
/// is an error at solve().
///
/// Anytime (parameter `anytime` = 1, ARA*-style, both models): the first solution is the one-shot
/// search's with the same heuristic (same expansions, same path; the isotropic model's anytime
/// heuristic has the velocity gauge, so velocity_gauge_heuristic = 1 for the one-shot twin) at anytime_initial_lambda (6 by default: a
/// first solution 2-3 times sooner than at lambda_heuristic; 0 = lambda_heuristic), and while the termination condition allows, lambda is
/// lowered, first to anytime_second_lambda (isotropic 1.4, omni 2 by default), then by
/// anytime_lambda_step (0.05, omni 0.1; lambda -> max(1, lambda - step)), and the search goes on from
/// where it stopped: g-values and nodes are kept, a cheaper arrival in a cell closed in this
/// iteration replaces the cell's node and waits in an INCONS list (instead of being dropped), and
/// each iteration starts from the open list plus INCONS with the keys f = g + lambda h of the new
/// lambda; an iteration ends when the least f is no smaller than the best solution's cost. Each
/// cheaper solution is added to the problem definition (as OMPL's anytime planners do) and
/// published through the progress property "best cost REAL". max_expansions bounds all iterations
/// together. With lambda = 1 the last iteration is optimal for the search graph it ends with;
/// that graph (one node per cell, the cheapest arrival found so far) can differ from the one-shot
/// lambda = 1 search's (whose node per cell is the first arrival closed), so the two costs agree
/// exactly only where every cell holds one reachable lattice state (the tests' lattice-aligned
/// problems) and are close otherwise. From the second iteration on, the obstacle-aware grids are
/// rebuilt at anytime_heuristic_resolution (isotropic model: 0.1 m by default, against
/// obstacle_heuristic_resolution 0.25 m for the first solution: the soft-cost bound's min F over a
/// coarse cell is much closer to F on finer cells; omni model: not by default, where it halved the
/// expansions per second for no clear gain) and the open nodes' h recomputed; nodes created later
/// get the new h. A shot generated in an iteration whose cost undercuts the incumbent is reported at
/// once (ARA* lowers g(goal) when the goal is generated), not when it leaves the open list.
/// The omni model's soft-cost-alone grid (above) is built there too, not for the
/// first solution (its search is nearly a Dijkstra over the map and doubled the first solution's
/// time), so one-shot searches and first solutions are those without it.
///
/// Corridor rounds (anytime_corridor_radius, 1.5 m by default, 0 = none; 2-D positions and more):
/// after the first solution and after every iteration that lowered the cost, while
/// anytime_corridor_lambda (1.75) is below the global iterations' lambda, one iteration at
/// anytime_corridor_lambda whose open list holds only the nodes within the radius of the
/// incumbent's centre path (SearchCorridor: the cells of size `resolution` whose centres are within
/// the radius of the polyline through the incumbent's states; a shot's or jump's end counts with
/// the pieces before it); the nodes outside wait and join the next global iteration's open list, so
/// the global schedule above goes on from the nodes and g-values the corridor round left, as ARA*.
/// A corridor round's solutions lie in its corridor, and a corridor that covers the map makes it
/// the global iteration at its lambda (up to its expansion cap). A corridor round expands at most
/// max(anytime_corridor_min_expansions (2000), anytime_corridor_expansion_factor (20) times the
/// solve's expansions before it); one that reaches that cap ends there, its open nodes join the
/// next global iteration's open list as the parked ones do, and the global schedule goes on (no
/// corridor round around a capped round's incumbent; the next improving global round brings one).
/// Without the cap a corridor round around a poor incumbent took the whole second. On the real-map queries it lowers the omni model's median
/// cost at 0.25 s CPU by 2-16 % (still 5-11 % above the lambda = 1 optimum) and keeps or lowers the
/// isotropic model's (benchmarks/results/kinodynamic_astar.md, "Corridor rounds"). The
/// termination condition is evaluated at every 16th expansion (one call per expansion was a quarter
/// of the search's time with a CPU-time condition), in both modes.
class KinodynamicAStar : public ompl::base::Planner {
public:
  explicit KinodynamicAStar(const ompl::control::SpaceInformationPtr& si);
  ~KinodynamicAStar() override;

  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  /// Frees the search; keeps the heuristic's grids (the problem's tables, as built by setup()).
  void clear() override;
  /// Reads the space; with a problem definition that has a start and a goal, also builds the
  /// obstacle-aware heuristic's grids of this problem (those of the first solution and, anytime,
  /// of the later rounds), so that solve() restarts them instead of allocating them: solve() time is
  /// the search's (on willow-full the 0.1 m grids were most of a first 0.1 s anytime solve).
  void setup() override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  /// Duration of a motion primitive [s] (> 0).
  void setTau(double tau);
  double getTau() const { return tau_; }
  /// Acceleration steps per side of 0 on each axis: (2 mu + 1)^n primitives (>= 1).
  void setMu(unsigned int mu);
  unsigned int getMu() const { return mu_; }
  /// Time weight rho (> 0) when the objective is not a KinodynamicObjective.
  void setRho(double rho);
  double getRho() const { return rho_; }
  /// Soft collision weight rho_c (>= 0); only a KinodynamicObjective (which holds the costmap)
  /// applies a soft cost, with its own rho_c. Kept as a parameter for symmetry with the objective.
  void setRhoC(double rhoC);
  double getRhoC() const { return rhoC_; }
  /// Heuristic weight lambda (>= 0; 1 = admissible, larger = greedier and faster). Default 2 for
  /// the isotropic model and 3 for the omni model, whose heuristic is looser (it knows the heading
  /// only at the two ends); see benchmarks/results/kinodynamic_astar.md for the effect on the real
  /// maps. Once set, the value holds for both models.
  void setLambdaHeuristic(double lambda);
  /// The set value, else the default of the model this problem plans with.
  double getLambdaHeuristic() const;
  /// Position cell size of the closed set [position units] (> 0); default 0.1, and 0.15 for the
  /// omni model (with its yaw-rate cells) unless set.
  void setResolution(double resolution);
  /// The set value, else the default of the model this problem plans with.
  double getResolution() const;
  /// Velocity cell size of the closed set: > 0 explicit, 0 = cells by position only (hybrid-A*
  /// style, fastest, but starved when 0.5 u_max tau^2 is below `resolution`), < 0 (default) = one
  /// lattice step of velocity change, min_i (u_max_i / mu) tau.
  void setVelocityResolution(double resolution);
  double getVelocityResolution() const { return velocityResolution_; }
  /// Expansion budget (>= 1).
  void setMaxExpansions(unsigned int n);
  unsigned int getMaxExpansions() const { return maxExpansions_; }
  /// Try the analytic shot from nodes within this position distance of a goal state (0 = never).
  void setShotDistance(double d);
  double getShotDistance() const { return shotDistance_; }
  /// Omni model: try the turn-walk-turn shot (OmniLineShot) from nodes within this distance of a
  /// goal state that see it along a straight collision-free line (0 = never).
  void setLineShotDistance(double d);
  double getLineShotDistance() const { return lineShotDistance_; }
  /// Omni model: length of the geodesic-guided jump (omniTryJump) from each expanded node that
  /// does not see the goal (0 = none).
  void setJumpDistance(double d);
  double getJumpDistance() const { return jumpDistance_; }
  /// Omni model: shots and guidance jumps that turn while walking (OmniArcShot) besides the
  /// turn-walk-turn ones (default true); false = turn-walk-turn only.
  void setArcShots(bool on) { arcShots_ = on; }
  bool getArcShots() const { return arcShots_; }
  /// Accept states whose GoalRegion distance is <= this (0 = the goal's own threshold / test).
  void setGoalTolerance(double tolerance);
  double getGoalTolerance() const { return goalTolerance_; }
  /// Largest distance between validity checks along a motion, in position units (0 = on a kinonav
  /// problem (its checker carries a ProblemContext) the costmap resolution, the paper's condition
  /// after eq. 14; else the SpaceInformation's state validity checking resolution times the state
  /// space's maximum extent, OMPL's own notion of the longest unchecked segment; note that the
  /// extent includes the velocity axes).
  void setCollisionResolution(double resolution);
  /// The resolution set, else the problem context's costmap resolution, else 0.
  double getCollisionResolution() const;
  /// Bound on |v| over the position axes (0 = the max_speed of kinonav's
  /// DoubleIntegratorValidityChecker when that is the validity checker, else none beyond the
  /// per-axis bounds of the state space).
  void setMaxSpeed(double speed);
  /// The bound set, else the one of kinonav's validity checker, else 0.
  double getMaxSpeed() const;
  /// Largest per-axis change of acceleration at t = 0 from the start acceleration (negative = one
  /// lattice step, the smallest value that always leaves lattice neighbours).
  void setMaxStartAccelerationJump(double jump);
  double getMaxStartAccelerationJump() const { return maxStartJump_; }
  /// Obstacle-aware minimum duration in the heuristic (see the class comment); used for n = 2 when
  /// the validity checker is kinonav's DoubleIntegratorValidityChecker (which knows the costmap).
  void setObstacleHeuristic(bool on) { obstacleHeuristic_ = on; }
  bool getObstacleHeuristic() const { return obstacleHeuristic_; }
  /// With the obstacle-aware heuristic and a soft cost (rho_c > 0): also bound time plus soft cost
  /// along the cheapest grid path, and in the omni model's anytime rounds the soft cost alone (see
  /// the class comment).
  void setSoftCostHeuristic(bool on) { softCostHeuristic_ = on; }
  bool getSoftCostHeuristic() const { return softCostHeuristic_; }
  /// Coarse cell size of the obstacle-aware heuristic's grid [m] (> 0).
  void setObstacleHeuristicResolution(double resolution);
  double getObstacleHeuristicResolution() const { return obstacleHeuristicResolution_; }

  /// Lattice speed bound in the obstacle-aware heuristic (see the class comment): 1 = on, 0 = off,
  /// -1 (default) = on in anytime mode only.
  void setVelocityGaugeHeuristic(int mode);
  int getVelocityGaugeHeuristic() const { return velocityGaugeHeuristic_; }

  /// 0 (default) = one-shot search; 1 = anytime (see the class comment).
  void setAnytime(bool on) { anytime_ = on; }
  bool getAnytime() const { return anytime_; }
  /// Decrease of lambda between anytime iterations after the second (> 0); default 0.05, and 0.1
  /// for the omni model, whose rounds are slower. Once set, the value holds for both models.
  void setAnytimeLambdaStep(double step);
  /// The set value, else the default of the model this problem plans with.
  double getAnytimeLambdaStep() const { return modelValue(anytimeStep_); }
  /// lambda of the anytime search's second iteration, the first after the first solution (>= 1, or
  /// 0 = lambda_heuristic); default 1.4 for the isotropic model and 2 for the omni model (the
  /// rounds above it cost expansions for solutions the second one beats; kinodynamic_astar.md).
  /// Once set, the value holds for both models.
  void setAnytimeSecondLambda(double lambda);
  /// The set value, else the default of the model this problem plans with.
  double getAnytimeSecondLambda() const;
  /// Anytime: coarse cell size [m] of the obstacle-aware heuristic's grids from the second iteration
  /// on (finer = tighter; built once the first solution is out), 0 = obstacle_heuristic_resolution,
  /// -1 (default) = 0.1 m for the isotropic model and 0 for the omni model (see the class comment).
  void setAnytimeHeuristicResolution(double resolution);
  double getAnytimeHeuristicResolution() const { return anytimeHeuristicResolution_; }
  /// lambda of the anytime search's first iteration (0: lambda_heuristic); the second one is at
  /// anytime_second_lambda, the next ones lower it by anytime_lambda_step down to 1.
  void setAnytimeInitialLambda(double lambda);
  double getAnytimeInitialLambda() const { return anytimeInitialLambda_; }
  /// Anytime corridor rounds [m] (>= 0; 1.5 by default, 0 = none; see the class comment): after the
  /// first solution and after each round that lowered the cost, a round at anytime_corridor_lambda
  /// whose open list holds only the nodes within this distance of the incumbent's centre path.
  void setAnytimeCorridorRadius(double radius);
  double getAnytimeCorridorRadius() const { return anytimeCorridorRadius_; }
  /// lambda of the corridor rounds (>= 1; 1.75 by default); they run while it is below the global
  /// rounds' lambda.
  void setAnytimeCorridorLambda(double lambda);
  double getAnytimeCorridorLambda() const { return anytimeCorridorLambda_; }
  /// Expansion cap of a corridor round (>= 0; 20 by default, 0 = none): a round expands at most
  /// max(anytime_corridor_min_expansions, this factor times the expansions of the solve before it);
  /// a round that reaches the cap ends there and the global rounds go on (see the class comment).
  void setAnytimeCorridorExpansionFactor(double factor);
  double getAnytimeCorridorExpansionFactor() const { return anytimeCorridorExpansionFactor_; }
  /// The least expansion cap of a corridor round (2000 by default; see anytime_corridor_expansion_factor).
  void setAnytimeCorridorMinExpansions(unsigned int n) { anytimeCorridorMinExpansions_ = n; }
  unsigned int getAnytimeCorridorMinExpansions() const { return anytimeCorridorMinExpansions_; }
  /// The expansion cap of a corridor round that begins after \p expansions of the solve (the
  /// largest std::size_t when anytime_corridor_expansion_factor is 0).
  std::size_t corridorExpansionCap(std::size_t expansions) const;
  /// The solutions the last anytime solve() reported, in order (costs strictly decreasing); the
  /// one-shot search's single solution otherwise.
  const std::vector<AnytimeSolution>& lastSolutions() const { return solutions_; }
  /// The rounds of the last anytime solve() (the first one: the search to the first solution).
  const std::vector<AnytimeRound>& lastRounds() const { return rounds_; }

  /// Planning model: "auto" (default), "isotropic" or "omni" (see the class comment).
  void setModel(const std::string& model);
  const std::string& getModel() const { return model_; }
  /// Yaw cell size of the omni model's closed set [rad] (> 0).
  void setYawResolution(double resolution);
  double getYawResolution() const { return yawResolution_; }
  /// Yaw-rate cells of the omni model's closed set over [-max_vel_theta, max_vel_theta] (odd, >= 1;
  /// default 3: turning right, not turning, turning left; 1: none, cells of x, y and yaw only).
  void setYawRateCells(unsigned int cells);
  unsigned int getYawRateCells() const { return yawRateCells_; }
  /// True when this problem plans with the omni model (the model parameter and the problem).
  bool plansOmni() const;
  /// True when the last setup / solve planned with the omni model.
  bool omniModel() const { return omni_ != nullptr; }

  /// Acceleration the robot has at the start (n values) for smooth replanning; see the class comment.
  void setStartAcceleration(const std::vector<double>& acceleration);
  void clearStartAcceleration() { startAcceleration_.clear(); }
  const std::vector<double>& getStartAcceleration() const { return startAcceleration_; }

  SearchTermination lastTermination() const { return termination_; }
  const SearchStatistics& lastStatistics() const { return stats_; }
  /// Rho and rho_c the last solve used (the objective's when it is a KinodynamicObjective).
  double effectiveRho() const { return effRho_; }
  /// Obstacle-aware heuristic grids allocated by this planner so far (setup() builds the problem's;
  /// a solve of the same map, threshold and rates restarts them and adds none). Diagnostics and tests.
  std::size_t heuristicGridsAllocated() const { return heuristic_.gridsAllocated(); }
  /// Called with (state values [p; v], g, f) each time a node is expanded (diagnostics and tests).
  void setExpansionCallback(std::function<void(const double*, double, double)> callback) {
    expansionCallback_ = std::move(callback);
  }

protected:
  /// InCellTurn: an omni turn on the spot that ends in its parent's (closed) cell; it owns no cell.
  enum class NodeKind : std::uint8_t { Root, Primitive, ShotPiece, ShotEnd, InCellTurn };

  /// A search node; its state [p; v] and the control that led to it live in values_ at
  /// index * stride_ (2n state values, then n control values).
  struct Node {
    double g = 0.0;
    double h = 0.0;              ///< heuristic (unweighted: the open list's key is g + weight_ h)
    double duration = 0.0;       ///< duration of the control from the parent
    std::uint64_t cell = 0;
    std::uint32_t parent = CellIndex::kNone;
    NodeKind kind = NodeKind::Root;
    bool closed = false;
    bool expanded = false;  ///< visited (closed flags are reset between anytime rounds; this is not)
    bool reopened = false;  ///< its cell had been expanded before this node arrived (anytime)
  };
  struct OpenEntry {
    double f;
    double h;
    std::uint32_t node;
  };

  double* stateOf(std::uint32_t i) { return values_.data() + static_cast<std::size_t>(i) * stride_; }
  const double* stateOf(std::uint32_t i) const { return values_.data() + static_cast<std::size_t>(i) * stride_; }
  double* controlOf(std::uint32_t i) { return stateOf(i) + 2 * n_; }
  const double* controlOf(std::uint32_t i) const { return stateOf(i) + 2 * n_; }

  void freeMemory();
  /// Reads the problem for this solve, in named steps (readBounds ... prepareOmni).
  void prepareProblem();
  /// Position, velocity and control bounds of the SpaceInformation.
  void readBounds();
  /// Propagator, objective, validity checker (looked up once), speed bound and collision resolution.
  void readProblemContext();
  /// The isotropic acceleration lattice (eq. 6) and the velocity cell size.
  void buildLattice();
  /// The closed set's mixed-radix cell keys.
  void buildCellKeys();
  /// Goal states for the heuristic and the shots.
  void sampleGoalTargets();
  /// Drops the goal states that are not valid places; false when the goal's explicit states all were.
  bool keepValidTargets();
  /// setup()'s part: the heuristic's grids of the problem definition's start and goal.
  void buildProblemGrids();
  /// The heuristic of this solve (after the goal states are validated), its grids built once.
  void buildHeuristic(double cellSize);
  /// The velocity-gauge bound applies: on, and every velocity the search can hold is on one lattice.
  bool useVelocityGauge() const;
  /// The lattice's gauge (kept while the lattice and limits stay the same) into \p problem.
  void applyVelocityGauge(GeodesicProblem& problem);
  std::uint32_t addNode(const double* state, const double* control, double duration, std::uint32_t parent,
                        double g, NodeKind kind);
  void pushOpen(std::uint32_t node);
  /// \p node's open-list entry: key g + lambda h at the current lambda.
  OpenEntry openEntry(std::uint32_t node) const;
  /// The open list's heap order: \p a leaves after \p b.
  static bool openAfter(const OpenEntry& a, const OpenEntry& b);
  bool popOpen(std::uint32_t& node);

  bool positionInBounds(const double* x) const;
  /// The disc (ball) of \p radius around x's position inside the position bounds.
  bool discInPositionBounds(const double* x, double radius) const;
  bool velocityAllowed(const double* vStart, const double* v) const;
  /// si->isValid() of [p; v], with v brought inside the velocity limits first (see the class comment).
  bool isValidState(const double* x);
  bool cellKey(const double* x, std::uint64_t& key) const;
  double heuristic(const double* x);
  double goalDistance(const double* x, bool& satisfied) const;

  /// The collision part of both models' motion check, for a motion from \p from over \p duration
  /// at speeds up to \p vmax whose state at time s \p stateAt writes: the samples at spacing <=
  /// collision_resolution each valid (isValidState) and, with kinonav's checker, the centre's
  /// path between consecutive samples valid throughout (centreIntervalValid; \p fromRadius is the
  /// clear radius at \p from).
  bool motionSamplesValid(const double* from, double duration, double vmax, const ChordBend& bend, double fromRadius,
                          const MotionStateAt& stateAt);
  /// Checks a constant control from \p from over \p duration: fills \p end and the motion's cost.
  bool checkMotion(const double* from, const double* u, double duration, double* end, double& cost);
  void expand(std::uint32_t node);
  /// \p ptc, evaluated at every kPtcPeriod-th call of this solve (the first included).
  bool stopRequested(const ompl::base::PlannerTerminationCondition& ptc);
  static constexpr unsigned int kPtcPeriod = 16;
  /// Closes a node taken from the open list: true when it reaches the goal (then not expanded),
  /// else tries the shot and expands it.
  bool visit(std::uint32_t node);
  void tryPrimitive(std::uint32_t parent, const double* u, double duration);
  /// The last step of both models' tryPrimitive: a motion that passed its checks with cost-to-come
  /// \p g becomes a node of cell \p key unless the cell's \p existing node is cheaper.
  void admitPrimitive(std::uint32_t parent, const double* u, double duration, const double* end, double g,
                      std::uint64_t key, std::uint32_t existing);
  /// The analytic expansion's shots from \p node become nodes (AnalyticExpansion); omni: then the jump.
  void tryShot(std::uint32_t node);
  /// The analytic expansion of this solve: this search's motion check and goal test, its limits.
  void prepareShots();
  void noteGenerated(std::uint32_t node);
  void buildSolution(std::uint32_t node, bool approximate, double distance);
  /// Records and reports an exact solution (KinodynamicAStarAnytime.cpp).
  void reportSolution(std::uint32_t node);
  /// An anytime round's cheaper solution: reported, and logged with the round's lambda (\p how
  /// names where it came from, e.g. " (a shot)").
  void reportImprovement(std::uint32_t node, const char* how);

  // The anytime iterations (KinodynamicAStarAnytime.cpp).
  /// Lowers lambda and improves solution_ while \p ptc and the expansion budget allow.
  void improveSolution(const ompl::base::PlannerTerminationCondition& ptc);
  /// The next iteration's open list: open nodes and INCONS with keys of the current weight_.
  void rebuildOpen(bool newHeuristic);
  /// Anytime: the heuristic's grids at anytime_heuristic_resolution, and the omni model's
  /// soft-cost-alone grid; true when any was (re)built.
  bool refineHeuristic();
  /// A node of a cell closed in this iteration was replaced by a cheaper arrival (anytime).
  void noteInconsistent(std::uint32_t node);
  /// How an anytime round ended.
  enum class RoundEnd {
    Finished,  ///< nothing left below the solution's cost at its lambda
    Stopped,   ///< the termination condition or the expansion budget
    Capped,    ///< its own expansion cap (corridor rounds)
  };
  /// One anytime round at weight_ (a corridor round when corridorActive_) of at most \p cap expansions.
  RoundEnd runRound(const ompl::base::PlannerTerminationCondition& ptc, bool newHeuristic, std::size_t cap);
  /// corridor_ around the incumbent solution_'s positions (anytime_corridor_radius).
  void buildCorridor();
  /// \p node and the shot or jump pieces that lead to it lie in corridor_.
  bool inCorridor(std::uint32_t node) const;
  void writeState(const double* x, ompl::base::State* s) const;

  // The omni model's glue (KinodynamicAStarOmni.cpp).
  void prepareOmni();
  bool omniCellKey(const double* x, std::uint64_t& key) const;
  double omniHeuristic(const double* x, double tGeo, double timeAndSoft, double softAlone);
  bool omniCheckMotion(const double* from, const double* u, double duration, double* end, double& cost);
  /// omniCheckMotion's collision and soft-cost part for an end already integrated from \p from
  /// (frame \p f) and its effort and time (eq. 8); \p startSoftCost is F at \p from when the
  /// caller knows it (NaN otherwise).
  bool omniCheckIntegrated(const double* from, const OmniFrame& f, const double* u, double duration, const double* end,
                           double effortTime, double& cost, double startSoftCost = NAN);
  /// One value at a planar position, kept until another position is asked for: the primitives of
  /// one expansion start at one place.
  struct PositionMemo {
    double x = NAN, y = NAN, value = NAN;
    void clear() { x = y = NAN; }
    template <typename Compute>
    double at(const double* p, const Compute& compute) {
      if (!(p[0] == x && p[1] == y)) x = p[0], y = p[1], value = compute();
      return value;
    }
  };
  /// F (the objective's costmap softCost) at \p x and the clear radius there, through their memos.
  double omniStartSoftCost(const double* x);
  double omniClearRadius(const double* x);
  void omniTryPrimitive(std::uint32_t parent, const double* u, double duration);
  /// OmniFrame of \p x, cached for the primitives of one expansion.
  const OmniFrame& omniFrameOf(const double* x);
  /// OmniTurn of \p x (frame \p f) for yaw acceleration \p alpha over \p t, cached: the lattice's
  /// primitives come in blocks of one alpha (its slowest digit), so one expansion builds three.
  const OmniTurn& omniTurnOf(const double* x, const OmniFrame& f, double alpha, double t);
  /// The straight segment from \p from's position to (\p gx, \p gy) is valid at points one
  /// collision_resolution apart (or vouched for by clear radii): a filter for jumps and line shots,
  /// whose pieces then pass checkMotion's continuous test.
  bool omniLineOfSight(const double* from, double gx, double gy);
  /// Guidance from the geodesic: a turn-walk-turn motion to rest (any yaw) at the farthest point in
  /// sight along the geodesic's descent from \p node, up to jump_distance, added as a node of its
  /// cell (the pieces before it as ShotPiece nodes). true when one was added.
  bool omniTryJump(std::uint32_t node);
  /// True (and velocity cells on for the next solve) when an omni search without velocity cells
  /// ran dry without a solution.
  bool omniRetryWithVelocityCells(std::uint32_t solution);
  /// Adds the checked pieces of a valid shot as nodes and queues its end (both models).
  void addShot(std::uint32_t node, const ShotSegment& shot);

  const ompl::control::SpaceInformation* siC_;

  // Parameters.
  double tau_ = 0.5;
  unsigned int mu_ = 2;
  double rho_ = 1.0;
  double rhoC_ = 0.0;
  /// A parameter with a default of its own for the omni model: once set, the value holds for both.
  struct ModelDefaulted {
    double value;        ///< the isotropic model's default, or the value set
    double omniDefault;  ///< the omni model's default
    bool set = false;
  };
  double modelValue(const ModelDefaulted& p) const { return p.set || !plansOmni() ? p.value : p.omniDefault; }
  ModelDefaulted lambda_{2.0, 3.0};        ///< omni: solves more real-map queries within 1 s than 2
  ModelDefaulted resolution_{0.1, 0.15};  ///< omni: 0.1 m with the yaw-rate cells doubles the expansions
  double velocityResolution_ = -1.0;
  unsigned int maxExpansions_ = 100000;
  double shotDistance_ = 3.0;
  double lineShotDistance_ = 50.0;
  double jumpDistance_ = 8.0;
  bool arcShots_ = true;
  double goalTolerance_ = 0.0;
  double collisionResolution_ = 0.0;
  double maxSpeed_ = 0.0;
  double maxStartJump_ = -1.0;
  bool obstacleHeuristic_ = true;
  bool softCostHeuristic_ = true;
  double obstacleHeuristicResolution_ = 0.25;
  std::vector<double> startAcceleration_;
  std::string model_ = "auto";
  double yawResolution_ = 0.3927;
  unsigned int yawRateCells_ = 3;
  int velocityGaugeHeuristic_ = -1;
  bool anytime_ = false;
  ModelDefaulted anytimeStep_{0.05, 0.1};
  ModelDefaulted anytimeSecondLambda_{1.4, 2.0};
  double anytimeInitialLambda_ = 6.0;
  double anytimeHeuristicResolution_ = -1.0;
  double anytimeCorridorRadius_ = 1.5;
  double anytimeCorridorLambda_ = 1.75;
  double anytimeCorridorExpansionFactor_ = 20.0;
  unsigned int anytimeCorridorMinExpansions_ = 2000;

  // Problem, fixed by setup() / solve().
  unsigned int n_ = 0;
  std::size_t stride_ = 0;
  bool closedForm_ = false;
  /// kinonav's own checker (exactly that type, n = 2): whole motions inside its clear radius are
  /// accepted with one look-up (the same answer as checking every sample).
  const DoubleIntegratorValidityChecker* clearanceChecker_ = nullptr;
  /// kinonav's checker (that type or derived), else nullptr: costmap and speed bound of the problem.
  const DoubleIntegratorValidityChecker* kinonavChecker_ = nullptr;
  const KinodynamicObjective* objective_ = nullptr;
  double effRho_ = 1.0;
  double effLambda_ = 2.0;  ///< lambda_heuristic of this solve (getLambdaHeuristic())
  double effResolution_ = 0.1;  ///< resolution of this solve (getResolution())
  /// tau as searched: a whole number of the SpaceInformation's propagation steps (see wholeSteps()).
  double effTau_ = 0.5;
  double stepSize_ = 0.0;
  /// \p duration rounded to a whole number (>= 1) of propagation steps: OMPL's PathControl::check()
  /// (and Benchmark's "correct solution") re-propagates each control for round(duration / step)
  /// steps, so any other duration makes a correct path fail the check.
  double wholeSteps(double duration) const;
  /// Collision samples over a motion of \p duration at speeds up to \p maxSpeed.
  int collisionSamples(double maxSpeed, double duration) const;
  double effCollisionResolution_ = 0.0;
  double effVelocityResolution_ = 0.0;
  double effMaxSpeed_ = 0.0;
  std::vector<double> posLow_, posHigh_, velLow_, velHigh_, uLow_, uHigh_, latticeStep_, speedCap_;
  double speedCapNorm_ = 0.0;
  std::vector<double> primitives_;  ///< (2 mu + 1)^n controls, n values each
  std::vector<std::uint64_t> radix_;  ///< cells per axis: positions, then velocities (1 when not hashed)
  std::uint64_t keySpace_ = 0;
  GoalAdapter goal_;                 ///< the problem's goal as the search uses it
  std::vector<GoalTarget> targets_;
  KinodynamicHeuristic heuristic_;   ///< OBVP, T_min and the obstacle-aware bounds of this solve
  /// The velocity lattice's gauge and what it was computed for (step, velocity box, speed bound).
  GridGauge gauge_;
  std::array<double, 7> gaugeKey_{NAN, NAN, NAN, NAN, NAN, NAN, NAN};
  AnalyticExpansion analytic_;       ///< the shots of this solve
  /// The omni model of this solve (the OmniPropagator's), else nullptr.
  const OmniMotion* omni_ = nullptr;
  std::unique_ptr<OmniHeuristic> omniHeuristic_;
  std::vector<OmniTarget> omniTargets_;  ///< targets_ as the omni heuristic sees them
  std::unordered_set<std::uint64_t> omniJumpsTried_;  ///< (coarse cell, yaw octant) of the jumps tried
  double omniCell_[3] = {0.0, 0.0, 0.0};  ///< cell sizes of body vx, yaw rate, and yaw
  bool omniVelocityCells_ = false;        ///< this solve is the retry with velocity cells
  OmniFrame omniFrame_;                   ///< omniFrameOf's cache
  double omniFrameState_[6] = {NAN, NAN, NAN, NAN, NAN, NAN};
  OmniTurn omniTurn_;                                                   ///< omniTurnOf's cache
  PositionMemo omniStartSoftCost_, omniClearRadius_;
  double omniTurnKey_[8] = {NAN, NAN, NAN, NAN, NAN, NAN, NAN, NAN};  ///< its state, alpha and duration

  // Search.
  /// lambda of the current iteration (lambda_ but in the anytime iterations after the first).
  double weight_ = 2.0;
  std::vector<std::uint32_t> incons_;  ///< anytime: nodes improved after their cell was closed
  SearchCorridor corridor_;            ///< the corridor round's cells (anytime_corridor_radius)
  bool corridorActive_ = false;        ///< this round is a corridor round: pushOpen parks nodes outside
  std::vector<std::uint32_t> parked_;  ///< nodes outside the corridor, open again in the next global round
  std::vector<AnytimeSolution> solutions_;
  std::vector<AnytimeRound> rounds_;
  std::chrono::steady_clock::time_point solveStart_;  ///< for AnytimeSolution::seconds
  unsigned int ptcSkip_ = 0;  ///< stopRequested() calls left before the next evaluation of the condition
  /// Cost of the best solution so far for the progress property "best cost REAL" (inf before one).
  std::atomic<double> publishedBestCost_{std::numeric_limits<double>::infinity()};
  std::vector<Node> nodes_;
  std::vector<double> values_;
  std::vector<OpenEntry> open_;
  CellIndex cells_;
  std::uint32_t closest_ = CellIndex::kNone;
  double closestDistance_ = 0.0;
  std::uint32_t bestShotEnd_ = CellIndex::kNone;
  std::uint32_t solution_ = CellIndex::kNone;
  SearchTermination termination_ = SearchTermination::NotRun;
  SearchStatistics stats_;
  /// stats_.expansions / stats_.generated as solve() goes, for the progress properties that OMPL's
  /// benchmark reads from another thread.
  std::atomic<std::size_t> publishedExpansions_{0};
  std::atomic<std::size_t> publishedGenerated_{0};
  std::function<void(const double*, double, double)> expansionCallback_;

  // Scratch.
  ompl::base::State* scratch_ = nullptr;
  ompl::base::State* scratch2_ = nullptr;
  ompl::base::State* scratchCheck_ = nullptr;
  ompl::control::Control* scratchControl_ = nullptr;
  std::vector<double> samples_;

  // States and controls handed out through getPlannerData (owned here, freed by clear()).
  mutable std::vector<ompl::base::State*> exportedStates_;
  mutable std::vector<ompl::control::Control*> exportedControls_;
};

}  // namespace kinonav
