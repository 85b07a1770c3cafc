#pragma once
/// \file
/// The manoeuvres of the EvasionPlanner: from the start state to a pose at rest, each timed in
/// closed form within the robot's limits and sampled on demand. Every one brakes the yaw rate
/// first:
///   - BrakeManoeuvre: stay where braking ends;
///   - ShiftManoeuvre: from the current velocity, time-optimal per body axis of the final heading
///     (TimeOptimalProfile) with the per-axis velocity and acceleration limits (forward, backward,
///     lateral; the planar limit shared), so a robot already walking the right way keeps its speed;
///   - TurnAndWalkManoeuvre: brake to rest, turn in place towards the pose, walk forward to it
///     (TrapezoidalProfile for both).
/// The planner checks them (EvasionPlanner::plan); these only say where the robot is when.

#include "kinonav/robot/RobotModel.h"
#include "kinonav/trajectory/TimeOptimalProfile.h"
#include "kinonav/trajectory/Trajectory.h"
#include "kinonav/trajectory/TrapezoidalProfile.h"

#include <Eigen/Core>

#include <optional>
#include <utility>

namespace kinonav {

enum class Manoeuvre { Brake, Shift, TurnAndWalk };
/// "brake", "shift" or "turn_and_walk" (logs and JSON).
const char* toString(Manoeuvre manoeuvre);

/// A world-frame vector in the body frame of heading \p yaw (eq. 22's rotation).
Eigen::Vector2d worldToBody(const Eigen::Vector2d& world, double yaw);
/// Largest acceleration along the body-frame unit direction \p u within \p robot's per-axis limits.
double accelLimitAlong(const RobotModel& robot, const Eigen::Vector2d& u);

/// What every manoeuvre starts from: the start state, where braking (yaw rate too) ends, and the
/// braking of the yaw rate alone, which a shift does while it moves.
struct ManoeuvreStart {
  /// \p rest: the last sample of EvasionPlanner::brakingTrajectory(start).
  ManoeuvreStart(const RobotModel& robot, const TrajectorySample& start, const TrajectorySample& rest);

  TrajectorySample start, rest;
  double yawBrakeTime = 0.0;  ///< |wz| / alpha [s]
  double yawBrakeSign = 1.0;  ///< sign of the start's yaw rate
  double alpha = 0.0;         ///< the yaw acceleration limit [rad/s^2]
  double shiftYaw = 0.0;      ///< the heading once the yaw rate is braked: a shift's body frame
  /// Yaw and yaw rate at absolute time \p t while the yaw rate is braked (constant afterwards).
  std::pair<double, double> yawAt(double t) const;
};

class EvasionManoeuvre {
public:
  virtual ~EvasionManoeuvre() = default;
  virtual Manoeuvre kind() const = 0;
  /// True when it begins with the braking trajectory (which the planner checks once for all).
  virtual bool startsWithBraking() const = 0;
  /// False when the robot cannot move this way (a direction it has no speed in).
  virtual bool drivable() const { return true; }
  virtual double arrival() const = 0;   ///< absolute time at rest at the pose [s]
  virtual double finalYaw() const = 0;  ///< heading at the pose
  /// The state at absolute time \p t between its first own sample and arrival() (the caller puts
  /// the pose at rest at arrival() exactly).
  virtual TrajectorySample sampleAt(double t) const = 0;

protected:
  explicit EvasionManoeuvre(const ManoeuvreStart& from) : from_(from) {}
  /// A sample at \p t where braking ended, at rest.
  TrajectorySample atRest(double t) const;
  const ManoeuvreStart& from_;
};

class BrakeManoeuvre : public EvasionManoeuvre {
public:
  explicit BrakeManoeuvre(const ManoeuvreStart& from) : EvasionManoeuvre(from) {}
  Manoeuvre kind() const override { return Manoeuvre::Brake; }
  bool startsWithBraking() const override { return true; }
  double arrival() const override { return from_.rest.t; }
  double finalYaw() const override { return from_.rest.yaw; }
  TrajectorySample sampleAt(double t) const override { return atRest(t); }
};

class ShiftManoeuvre : public EvasionManoeuvre {
public:
  ShiftManoeuvre(const RobotModel& robot, const ManoeuvreStart& from, const Eigen::Vector2d& target);
  Manoeuvre kind() const override { return Manoeuvre::Shift; }
  bool startsWithBraking() const override { return false; }
  bool drivable() const override { return x_.drivable() && y_.drivable(); }
  double arrival() const override { return arrival_; }
  double finalYaw() const override { return from_.shiftYaw; }
  TrajectorySample sampleAt(double t) const override;

private:
  TimeOptimalProfile x_, y_;  ///< along the body axes of shiftYaw
  double cos_ = 1.0, sin_ = 0.0;
  double arrival_ = 0.0;
};

class TurnAndWalkManoeuvre : public EvasionManoeuvre {
public:
  TurnAndWalkManoeuvre(const RobotModel& robot, const ManoeuvreStart& from, const Eigen::Vector2d& target);
  Manoeuvre kind() const override { return Manoeuvre::TurnAndWalk; }
  bool startsWithBraking() const override { return true; }
  double arrival() const override { return arrival_; }
  double finalYaw() const override { return finalYaw_; }
  TrajectorySample sampleAt(double t) const override;

private:
  Eigen::Vector2d direction_ = Eigen::Vector2d::Zero();  ///< of the walk, world frame
  double finalYaw_ = 0.0, turn_ = 0.0;
  std::optional<TrapezoidalProfile> rotation_, walk_;
  double walkStart_ = 0.0;  ///< absolute time the turn ends and the walk begins
  double arrival_ = 0.0;
};

}  // namespace kinonav
