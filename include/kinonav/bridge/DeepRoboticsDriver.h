#pragma once
/// \file
/// Driver backend for DeepRobotics Jueying / Lite3 motion hosts (UDP, docs/driver-protocol.md).

#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/Driver.h"
#include "kinonav/bridge/Ipv4Endpoint.h"
#include "kinonav/bridge/UdpSocket.h"

#include <atomic>
#include <cstdint>

namespace kinonav::bridge {

struct DeepRoboticsDriverConfig {
  /// The motion host's command port (vendor default 192.168.1.120:43893).
  Ipv4Endpoint robot{0xc0a80178u, 43893};
  /// Where we receive state (the vendor sends to the perception host's port 43897). Binds to
  /// exactly this address; the default keeps the bridge off the network.
  Ipv4Endpoint local{0x7f000001u, 43897};
  /// Accept state only from the robot's address; also only from this source port when != 0
  /// (the motion host may send from another port than it listens on, so 0 by default).
  std::uint16_t robot_state_port = 0;
  /// [s] A state packet stamped no later than the newest one accepted is a duplicate or was
  /// overtaken on the way (reordered): it is dropped, unless it is older than the newest by more
  /// than this, which only a restarted robot clock explains (then it is accepted and the stamps
  /// count from it). Must be > 0.
  double stale_window = 1.0;
};

/// DeepRobotics backend: velocity as three 20-byte payload commands (320 vx, 325 vy, 321 yaw
/// rate), heartbeat and mode codes as 12-byte simple commands, state packets 2305 parsed into
/// odometry. Datagrams from other senders are dropped; malformed ones are rejected and counted
/// per reason; duplicated and reordered state packets (stamp not newer than the newest) are dropped
/// and counted as stale, so odometry never goes back in time.
class DeepRoboticsDriver : public Driver {
public:
  /// Binds the local socket; throws std::runtime_error naming the address on failure.
  explicit DeepRoboticsDriver(const DeepRoboticsDriverConfig& config);

  const char* name() const override { return "deeprobotics"; }
  bool sendVelocity(double vx, double vy, double wz) override;
  bool sendHeartbeat() override;
  bool setMode(DriverMode mode) override;
  bool emergencyStop() override;
  int poll() override;
  DriverStats stats() const override;

  /// Rejected state packets per reason.
  const deeprobotics::RejectCounter& rejects() const { return rejects_; }
  Ipv4Endpoint localEndpoint() const { return socket_.localEndpoint(); }
  const DeepRoboticsDriverConfig& config() const { return config_; }
  /// Times a state stamp went back by more than stale_window (a robot clock restart).
  std::uint64_t clockRestarts() const { return clock_restarts_.load(std::memory_order_relaxed); }

private:
  bool sendSimple(std::int32_t code);
  bool sendPayload(std::int32_t code, double value);
  bool send(const std::uint8_t* data, std::size_t size);

  DeepRoboticsDriverConfig config_;
  UdpSocket socket_;
  std::uint8_t rx_[2048];  // receive buffer, larger than any valid packet
  deeprobotics::RejectCounter rejects_;
  bool have_stamp_ = false;  // poll() thread only
  double last_stamp_ = 0.0;
  std::atomic<std::uint64_t> sent_{0}, send_failures_{0}, odometry_{0}, stale_{0}, clock_restarts_{0};
};

}  // namespace kinonav::bridge
