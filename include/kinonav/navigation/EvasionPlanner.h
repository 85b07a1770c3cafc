#pragma once
/// \file
/// Getting out of a moving obstacle's way. When the navigator must stop or wait and a moving
/// obstacle's predicted path (constant velocity over a horizon) will sweep the robot's footprint,
/// stopping is the wrong answer: a blind walker walks into a robot standing in its lane. The
/// EvasionPlanner picks a nearby pose that is
///   - collision-free in the costmap's grid (exact footprint check, with a margin; the obstacles'
///     own marks, cells within their discs swept over marks_horizon, are left to the next check),
///   - clear of every obstacle's swept disc over pose_horizon (>= the horizon; the capsule from its
///     position now to its predicted position then, by margin), and of its trail (where it was
///     seen walking, within the distance it covers at its observed speed until then): a walker
///     turns back at the end of its track, which its velocity cannot foresee,
/// and a manoeuvre to it that the robot can drive within its limits, ending at rest within the
/// horizon (EvasionManoeuvre.h: shift, turn and walk, or brake). Each manoeuvre is checked in
/// space-time: every sample's footprint against every obstacle's predicted disc at that sample's
/// time and against the part of its trail it may have gone back along by then (at least
/// path_margin, or no closer than at the start), and against the grid. Candidates lie on rings
/// around where braking ends; the cheapest safe one wins (arrival time, plus lost progress towards a
/// preferred point, minus sweep clearance).
///
/// It either returns such a manoeuvre or reports that no evasion exists (with counts of why the
/// candidates were rejected). A separate piece with a narrow interface (Nav2 style): the navigator
/// decides when to evade, this decides where and how.

#include "kinonav/map/Costmap.h"
#include "kinonav/navigation/EvasionManoeuvre.h"
#include "kinonav/navigation/NavigatorParams.h"
#include "kinonav/navigation/PredictedObstacle.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <Eigen/Core>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace kinonav {

struct EvasionRequest {
  TrajectorySample start;                   ///< estimated state (world-frame velocity) at start.t
  std::vector<PredictedObstacle> obstacles;  ///< the moving obstacles to keep clear of
  /// Where the robot wants to go (the goal): among safe poses, those closer to it are preferred.
  std::optional<Eigen::Vector2d> preferred;
};

struct EvasionResult {
  bool found = false;
  /// From the start state to the evasion pose at rest, absolute times, every time_step.
  Trajectory trajectory;
  double x = 0.0, y = 0.0, yaw = 0.0;  ///< the evasion pose
  double arrival = 0.0;                ///< when the robot is at rest there (absolute) [s]
  double sweep_clearance = 0.0;        ///< the pose's footprint to the nearest swept disc [m]
  double static_clearance = 0.0;       ///< the pose's footprint to the grid's obstacles (capped at 1 m) [m]
  Manoeuvre manoeuvre = Manoeuvre::Brake;
  std::size_t candidates = 0;          ///< poses x manoeuvres considered
  std::size_t rejected_static = 0;     ///< pose or manoeuvre collides with the grid (or leaves it)
  std::size_t rejected_sweep = 0;      ///< pose inside a swept disc
  std::size_t rejected_path = 0;       ///< manoeuvre meets an obstacle's predicted disc
  std::size_t rejected_slow = 0;       ///< manoeuvre ends after the horizon (or is not drivable)
  std::string message;                 ///< why none was found, or a summary
};

class EvasionPlanner {
public:
  /// Throws InputError (naming the field and value) for bad parameters or a robot without limits.
  EvasionPlanner(RobotModel robot, EvasionParams params = {});

  const EvasionParams& params() const { return params_; }
  const RobotModel& robot() const { return robot_; }

  /// The cheapest safe manoeuvre, or found = false with the reasons. Never moves the robot outside
  /// the grid; throws InputError for a non-finite start or obstacle.
  EvasionResult plan(const Costmap& costmap, const EvasionRequest& request) const;

  /// True when an obstacle's swept disc over [state.t, state.t + horizon] (or, with params().trails,
  /// where it may have gone back along its trail by then) comes within margin of the robot's
  /// footprint where it is or where it comes to rest when braking now.
  bool threatened(const TrajectorySample& state, const std::vector<PredictedObstacle>& obstacles) const;

  /// True when \p trajectory from time \p from up to from + horizon (checked every time_step) keeps
  /// its footprint at least \p margin from every obstacle's predicted disc at the same time (when
  /// it is already closer at \p from: never closer than that, never touching), and, when
  /// \p holdEnd, its final pose stays as clear of every swept disc until from + horizon.
  /// \p withTrails (and params().trails): also of where each obstacle may be on its trail.
  bool clearOf(const Trajectory& trajectory, double from, const std::vector<PredictedObstacle>& obstacles,
               double margin, bool holdEnd, bool withTrails = false) const;

  /// Braking from \p start to rest (yaw rate too) within the acceleration limits, every time_step;
  /// the first sample is the start itself.
  Trajectory brakingTrajectory(const TrajectorySample& start) const;

  /// Distance from the \p footprint polygon to the disc of \p obstacle swept over [t0, t1]
  /// (the capsule of its centre's segment, minus its radius); negative when they overlap. A single
  /// vertex is a point (a point robot); no vertex: infinity.
  static double sweptDistance(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& obstacle,
                              double t0, double t1);
  /// Distance from the \p footprint polygon to where \p obstacle may be at time \p t on its trail
  /// (the trail's points within reachableOnTrail(t) of its position, by its radius plus the
  /// trail's tolerance); negative when they overlap; infinity without a trail or vertices.
  static double trailDistance(const std::vector<Eigen::Vector2d>& footprint, const PredictedObstacle& obstacle,
                              double t);

private:
  RobotModel robot_;
  EvasionParams params_;
};

}  // namespace kinonav
