#pragma once
/// \file
/// A SimulatedQuadruped (first-order lag, acceleration limits, noise) as the navigation loop's
/// robot, in virtual time (as fast as the loop runs) or paced to the wall clock (--realtime).

#include "kinonav/navigation/RobotBackend.h"
#include "kinonav/robot/SimulatedQuadruped.h"

#include <chrono>

namespace kinonav {

class SimulatedRobotBackend : public RobotBackend {
public:
  /// \p startVelocity is body-frame (vx, vy, wz); the robot starts in that steady state.
  SimulatedRobotBackend(RobotModel robot, SimulatedQuadrupedParams params, PlanarPose start,
                        const BodyVelocity& startVelocity, bool realtime = false);

  std::string name() const override { return realtime_ ? "simulated (real time)" : "simulated (virtual time)"; }
  double now() const override { return sim_.time(); }
  void setCommand(const BodyVelocity& command) override { sim_.setCommand(command.vx, command.vy, command.wz); }
  void advanceTo(double t) override;
  Odometry odometry() const override { return sim_.odometry(); }
  const SimulatedQuadruped& simulation() const { return sim_; }
  /// Wall time the loop ran behind the simulated clock, worst case [s] (real-time mode).
  double maxLateness() const { return maxLateness_; }

private:
  SimulatedQuadruped sim_;
  bool realtime_;
  std::chrono::steady_clock::time_point wallStart_;
  double maxLateness_ = 0.0;
};

}  // namespace kinonav
