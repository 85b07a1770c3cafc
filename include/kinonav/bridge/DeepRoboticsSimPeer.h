#pragma once
/// \file
/// The robot side of the DeepRobotics protocol around a SimulatedQuadruped: what
/// kinonav-simrobot runs, and what bridge tests run in-process.

#include "kinonav/bridge/Ipv4Endpoint.h"
#include "kinonav/bridge/UdpSocket.h"
#include "kinonav/robot/Odometry.h"
#include "kinonav/robot/RobotModel.h"
#include "kinonav/robot/SimulatedQuadruped.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace kinonav::bridge {

struct SimPeerParams {
  Ipv4Endpoint listen{0x7f000001u, 43893};    ///< where commands arrive (the motion host's port)
  Ipv4Endpoint state_to{0x7f000001u, 43897};  ///< where state packets go (the bridge)
  double command_timeout = 0.25;  ///< [s] stop when no velocity command arrived for this long
  double state_rate_hz = 50.0;    ///< state packets per second
  bool start_standing = true;     ///< lying down, the robot ignores velocity commands
  SimulatedQuadrupedParams sim;   ///< body dynamics
  PlanarPose start;               ///< initial pose
  /// The emulated robot's own axis conventions: a received velocity v moves the body (REP-103)
  /// by native_signs * v. kinonav-simrobot uses its robot file's driver.sign, so a bridge with
  /// the same file moves it as planned and a bridge with a wrong sign table visibly does not.
  AxisSigns native_signs;
  void validate() const;          ///< throws std::invalid_argument naming the parameter
};

/// One valid command received: CLOCK_MONOTONIC time [s], code, value (int value of a simple
/// command, double payload of a velocity command).
struct SimPeerEvent {
  double t = 0.0;
  std::int32_t code = 0;
  double value = 0.0;
};

/// A robot-side command timeout: last velocity command time and when the robot stopped [s].
struct SimPeerTimeout {
  double last_command = 0.0;
  double stopped_at = 0.0;
};

struct SimPeerStats {
  std::uint64_t commands = 0;          ///< valid command packets
  std::uint64_t rejected = 0;          ///< malformed command packets
  std::uint64_t ignored_velocity = 0;  ///< velocity commands outside autonomous mode / lying
  std::uint64_t heartbeats = 0;
  std::uint64_t state_sent = 0;
  std::uint64_t timeouts = 0;
};

/// Simulated DeepRobotics motion host. Starts in manual mode; velocity codes act only in
/// autonomous mode while standing; manual mode, the soft e-stop and the command timeout
/// set the velocity command to zero (the e-stop also leaves autonomous mode). Commands from
/// any sender are accepted, like the real motion host. run() is the only method that touches
/// the socket and the simulation; the accessors may be called from other threads.
class DeepRoboticsSimPeer {
public:
  /// Binds params.listen; throws std::runtime_error naming the address on failure.
  DeepRoboticsSimPeer(const RobotModel& robot, SimPeerParams params);

  /// Serves until \p stop becomes true or \p duration_s (> 0) elapsed.
  void run(const std::atomic<bool>& stop, double duration_s = 0.0);

  Ipv4Endpoint localEndpoint() const { return socket_.localEndpoint(); }
  /// Changes where state packets go (e.g. to a bridge bound to an ephemeral port).
  void setStateDestination(const Ipv4Endpoint& to);
  /// Pause / resume state packets (to test odometry watchdogs).
  void setStateSending(bool on) { state_sending_.store(on, std::memory_order_relaxed); }

  std::vector<SimPeerEvent> events() const;
  std::vector<SimPeerTimeout> timeouts() const;
  Odometry odometry() const;
  /// The velocity command the body tracks now (after mode and timeout logic), body frame.
  void currentCommand(double& vx, double& vy, double& wz) const;
  bool autonomous() const;
  bool standing() const;
  SimPeerStats stats() const;

  /// Writes every received command as CSV "t,code,value" (t: CLOCK_MONOTONIC seconds)
  /// atomically; throws std::runtime_error naming the path on failure.
  void writeLog(const std::string& path) const;

private:
  void handle(const std::uint8_t* data, std::size_t size, double t);
  void advanceTo(std::int64_t now_ns);
  void applyCommand();
  void sendState(std::int64_t now_ns);

  SimPeerParams params_;
  UdpSocket socket_;
  std::atomic<bool> state_sending_{true};

  mutable std::mutex mutex_;  // guards everything below
  SimulatedQuadruped sim_;
  std::int64_t sim_ns_ = 0;   // monotonic time the simulation has reached
  bool autonomous_ = false;
  bool standing_ = true;
  double requested_[3] = {0.0, 0.0, 0.0};  // last received velocity per axis
  std::int64_t last_velocity_ns_ = 0;      // 0 = none since the last stop
  std::vector<SimPeerEvent> events_;
  std::vector<SimPeerTimeout> timeouts_;
  SimPeerStats stats_;
};

}  // namespace kinonav::bridge
