#pragma once
/// \file
/// Time parameterization of geometric (polyline) paths: corners blended with circular arcs, then a
/// time-optimal trapezoidal speed profile along the blended path under speed, tangential
/// acceleration, lateral (centripetal) acceleration, yaw-rate and (optionally) world-frame per-axis
/// acceleration limits.

#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/Trajectory.h"

#include <ompl/geometric/PathGeometric.h>

#include <Eigen/Core>

#include <string>
#include <vector>

namespace kinonav {

/// The limit model a timing is held to, named as Kinodynamic A*'s planner parameter `model`, so
/// that a geometric baseline can be timed under the same model as the front end it is compared with.
enum class TimingModel {
  /// The paper's front end: a world-frame double integrator, |v| <= max_vel_x and
  /// |a_x|, |a_y| <= acc_lim_x per world axis (so up to sqrt(2) acc_lim_x on a diagonal).
  Isotropic,
  /// Robot-frame limits with the heading along the path: forward speed <= max_vel_x, tangential
  /// (body x) acceleration <= acc_lim_x, centripetal (body y) <= acc_lim_y, yaw rate <= max_vel_theta.
  Omni,
};
/// "isotropic" or "omni"; anything else is an InputError naming \p source, \p field and the value.
TimingModel parseTimingModel(const std::string& name, const std::string& source, const std::string& field = "model");
const char* toString(TimingModel model);

/// Limits along the path. The heading follows the path tangent, so on an arc of radius r the
/// centripetal acceleration is v²/r and the yaw rate v/r.
struct SpeedLimits {
  double max_speed = 0.0;                 ///< [m/s] > 0
  double max_acceleration = 0.0;          ///< tangential |dv/dt| [m/s²] > 0
  double max_lateral_acceleration = 0.0;  ///< centripetal v²/r [m/s²] > 0
  double max_yaw_rate = 0.0;              ///< v/r [rad/s]; 0 = no limit
  /// World-frame bound on each axis of the whole acceleration (tangential + centripetal),
  /// |a_x|, |a_y| <= this [m/s²]; 0 = none. With it a straight piece of direction d accelerates at
  /// min(max_acceleration, this / max(|d_x|, |d_y|)), and an arc at the largest equal tangential and
  /// centripetal budget q for which every combination (±q tangential, 0..q centripetal) stays in the
  /// box at every heading the arc sweeps (at least this / sqrt(2)).
  double max_axis_acceleration = 0.0;

  /// From a robot that faces along the path: max_speed = max_vel_x (capped by max_vel_trans when set),
  /// max_acceleration = acc_lim_x, lateral = acc_lim_y (acc_lim_x when the robot has no lateral axis),
  /// yaw rate = max_vel_theta when \p headingFollowsPath, else unlimited (an omnidirectional robot may
  /// translate without turning; the returned yaw still follows the tangent).
  static SpeedLimits fromRobot(const RobotModel& robot, bool headingFollowsPath = true);
  /// TimingModel::Isotropic: max_speed = max_vel_x (the double integrator's speed bound, as
  /// makeControlSetup), max_axis_acceleration = acc_lim_x, tangential and lateral at most
  /// sqrt(2) acc_lim_x (the box's diagonal), no yaw-rate limit (the model has no heading).
  static SpeedLimits isotropic(const RobotModel& robot);
  /// Isotropic: isotropic(robot); Omni: fromRobot(robot, true). The yaw-acceleration limit
  /// acc_lim_theta is not part of either: a line-and-arc path changes its curvature in steps, so
  /// its yaw rate jumps at every arc end.
  static SpeedLimits forModel(const RobotModel& robot, TimingModel model);
  /// Throws InputError naming \p source and the field when a limit is not a finite positive number.
  void validate(const std::string& source = "speed limits") const;
};

struct TimeParameterizationOptions {
  /// Largest distance [m] between a corner of the polyline and its blending arc; 0 = stop at every
  /// corner. A blend also uses at most half of each adjacent segment, so it stays inside the triangle
  /// of the corner and its two segment midpoints (for a grid path: inside the corner's cell).
  double max_corner_deviation = 0.05;
  double sample_period = 0.05;  ///< [s] spacing of trajectory() samples (the end is always included)
};

/// A polyline made smooth (C¹: straight lines joined by tangent circular arcs) and timed with the
/// fastest speed profile that respects the limits: on every piece the speed is capped (max_speed on
/// lines; min(max_speed, √(a_lat·r), ω_max·r) on arcs of radius r); a forward and a backward pass
/// over the piece boundaries give the boundary speeds, and each piece accelerates at its own
/// tangential limit (max_acceleration, less under max_axis_acceleration), cruises at its cap and
/// decelerates. Starts and ends at rest. Corners where the path reverses (turn of 180°) are passed
/// at speed 0 and the heading flips there.
class TimeParameterization {
public:
  /// \p polyline: world-frame points (consecutive duplicates are ignored). Throws InputError on
  /// non-finite points, limits or options.
  TimeParameterization(std::vector<Eigen::Vector2d> polyline, const SpeedLimits& limits,
                       const TimeParameterizationOptions& options = {});

  double duration() const { return duration_; }
  /// Length of the blended path [m] (at most the polyline's length).
  double length() const { return length_; }
  /// State at time \p t (clamped to [0, duration()]): position, heading along the tangent, world-frame
  /// velocity, yaw rate and acceleration (tangential + centripetal).
  TrajectorySample sample(double t) const;
  /// Samples every sample_period from 0 to duration(), the end included.
  Trajectory trajectory() const;

  /// One piece of the smoothed path with its timing (exposed for tests and pictures).
  struct Piece {
    bool arc = false;
    Eigen::Vector2d start = Eigen::Vector2d::Zero();  ///< line: start point
    Eigen::Vector2d direction = Eigen::Vector2d::UnitX();  ///< line: unit direction
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();  ///< arc: centre
    double radius = 0.0;                               ///< arc: radius
    double startAngle = 0.0;                           ///< arc: polar angle of the start point
    double turn = 0.0;                                 ///< arc: signed sweep [rad] (+ = left)
    double length = 0.0;
    double speedCap = 0.0;
    double acceleration = 0.0;  ///< tangential |dv/dt| used on this piece [m/s²]
    // Profile: v0 -> accelerate to vPeak -> cruise -> decelerate to v1.
    double v0 = 0.0, v1 = 0.0, vPeak = 0.0;
    double tAccel = 0.0, tCruise = 0.0, tDecel = 0.0;
    double sAccel = 0.0, sCruise = 0.0;
    double t0 = 0.0;  ///< start time of the piece
    double duration() const { return tAccel + tCruise + tDecel; }
  };
  const std::vector<Piece>& pieces() const { return pieces_; }

private:
  void buildPieces(const std::vector<Eigen::Vector2d>& points);
  void buildProfile();

  SpeedLimits limits_;
  TimeParameterizationOptions options_;
  std::vector<Piece> pieces_;
  std::vector<double> boundaryCaps_;  // extra speed cap at the start of each piece (0 at a full stop)
  Eigen::Vector2d single_ = Eigen::Vector2d::Zero();  // the only point of a zero-length path
  double duration_ = 0.0;
  double length_ = 0.0;
};

/// The (x, y) points of a geometric path on SE(2) or on a RealVectorStateSpace (first two
/// coordinates). Throws std::invalid_argument for other state spaces.
std::vector<Eigen::Vector2d> planarPoints(const ompl::geometric::PathGeometric& path);

/// TimeParameterization(planarPoints(path), limits, options).trajectory().
Trajectory timeParameterize(const ompl::geometric::PathGeometric& path, const SpeedLimits& limits,
                            const TimeParameterizationOptions& options = {});

}  // namespace kinonav
