#pragma once
/// \file
/// A robot behind the driver bridge as the navigation loop's robot: commands go to the bridge's
/// fixed-rate CommandStreamer (heartbeat, limits, sign table, watchdogs) and on to a DeepRobotics
/// motion host over UDP (kinonav-simrobot, or a real robot); odometry comes back from it. Time is
/// the wall clock.
///
/// Frames: the robot's odometry starts wherever it booted; the map pose of the robot at the first
/// odometry report is the scenario's start, so map <- odom is fixed from that report on (what a
/// localisation module would provide).

#include "kinonav/bridge/CommandStreamer.h"
#include "kinonav/bridge/DeepRoboticsDriver.h"
#include "kinonav/navigation/RobotBackend.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/robot/SimulatedQuadruped.h"

#include <chrono>
#include <memory>
#include <mutex>
#include <string>

namespace kinonav {

struct BridgeRobotBackendParams {
  /// Where the robot's state packets arrive (the perception host's port; port 0 = any free one,
  /// see localEndpoint()).
  bridge::Ipv4Endpoint local{0x7f000001u, 43897};
  double stream_rate_hz = 50.0;
  /// How long the constructor waits for the first odometry report [s].
  double connect_timeout = 3.0;
  /// The streamer sends the autonomous-mode switch once; waitForOdometry() repeats it this many
  /// times, mode_repeat_period apart, so that one lost datagram does not leave the robot in manual
  /// mode (ignoring every velocity command). Later only when odometry returns after the streamer's
  /// odometry watchdog tripped (a lost link or a restarted motion host, which boots in manual
  /// mode; CommandStreamerParams::reenter_autonomous_repeats): otherwise a manual mode is the
  /// operator's and is not overridden.
  int mode_repeats = 5;
  double mode_repeat_period = 0.02;  ///< [s]
};

class BridgeRobotBackend : public RobotBackend {
public:
  /// Binds the state port and starts streaming (zeros until a setpoint) to the motion host at
  /// \p robotEndpoint. Throws std::runtime_error naming the address when the port is taken.
  BridgeRobotBackend(const RobotModel& robot, const bridge::Ipv4Endpoint& robotEndpoint, PlanarPose mapStart,
                     BridgeRobotBackendParams params = {});
  /// Waits for the first odometry report (it fixes map <- odom and starts the loop clock), then
  /// repeats the autonomous-mode switch (see mode_repeats).
  /// Throws std::runtime_error naming both addresses when none arrives within connect_timeout.
  void waitForOdometry();
  bridge::Ipv4Endpoint localEndpoint() const { return driver_->localEndpoint(); }
  ~BridgeRobotBackend() override;  ///< stops the streamer (final zeros, manual mode)

  /// "HOST:PORT" or an InputError naming \p option and the text.
  static bridge::Ipv4Endpoint parseEndpoint(const std::string& text, const std::string& option);

  std::string name() const override { return "bridge to " + robotEndpoint_.toString(); }
  double now() const override;
  void setCommand(const BodyVelocity& command) override;
  void advanceTo(double t) override;
  Odometry odometry() const override;
  const bridge::CommandStreamer& streamer() const { return *streamer_; }

private:
  bridge::Ipv4Endpoint robotEndpoint_;
  std::unique_ptr<bridge::DeepRoboticsDriver> driver_;
  std::unique_ptr<bridge::CommandStreamer> streamer_;
  std::chrono::steady_clock::time_point start_;
  PlanarPose mapStart_;
  BridgeRobotBackendParams params_;
  double odomX0_ = 0.0, odomY0_ = 0.0, odomYaw0_ = 0.0;  // odometry pose at the first report
};

}  // namespace kinonav
