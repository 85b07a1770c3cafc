#pragma once
/// \file
/// The robot a navigation loop drives: it takes body-frame velocity commands, advances in time
/// and reports odometry (the state estimate). SimulatedRobotBackend runs a SimulatedQuadruped
/// in virtual (or paced real) time; BridgeRobotBackend talks to a robot through the driver bridge.

#include "kinonav/robot/Odometry.h"
#include "kinonav/trajectory/Trajectory.h"

#include <string>

namespace kinonav {

class RobotBackend {
public:
  virtual ~RobotBackend() = default;
  virtual std::string name() const = 0;
  /// Loop time [s] since the start of the run.
  virtual double now() const = 0;
  /// Sets the body-frame velocity command (held until the next one).
  virtual void setCommand(const BodyVelocity& command) = 0;
  /// Lets time run until loop time \p t: a simulation integrates, a real robot waits.
  virtual void advanceTo(double t) = 0;
  /// The latest state estimate; its stamp is loop time.
  virtual Odometry odometry() const = 0;
  /// Body-frame linear acceleration commanded right now, for the executed effort (the odometry's
  /// ax, ay after the latest command); returns false when the backend cannot tell.
  virtual bool acceleration(double& ax, double& ay) const {
    const Odometry o = odometry();
    ax = o.ax;
    ay = o.ay;
    return true;
  }
};

}  // namespace kinonav
