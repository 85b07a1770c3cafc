#include "kinonav/bridge/DeepRoboticsDriver.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace kinonav::bridge {

using namespace deeprobotics;

DeepRoboticsDriver::DeepRoboticsDriver(const DeepRoboticsDriverConfig& config)
    : config_(config), socket_(config.local) {
  if (!std::isfinite(config.stale_window) || !(config.stale_window > 0.0))
    throw std::invalid_argument("DeepRoboticsDriver: stale_window must be > 0, got " +
                                std::to_string(config.stale_window));
  socket_.restrictSource(Ipv4Endpoint{config.robot.address, config.robot_state_port});
}

bool DeepRoboticsDriver::send(const std::uint8_t* data, std::size_t size) {
  sent_.fetch_add(1, std::memory_order_relaxed);
  if (socket_.sendTo(config_.robot, data, size)) return true;
  send_failures_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

bool DeepRoboticsDriver::sendSimple(std::int32_t code) {
  std::uint8_t b[kSimpleCommandSize];
  encodeSimpleCommand(code, 0, b);
  return send(b, sizeof b);
}

bool DeepRoboticsDriver::sendPayload(std::int32_t code, double value) {
  std::uint8_t b[kPayloadCommandSize];
  encodePayloadCommand(code, value, b);
  return send(b, sizeof b);
}

bool DeepRoboticsDriver::sendVelocity(double vx, double vy, double wz) {
  // Always all three, so one lost datagram cannot leave an axis at an old value for long.
  const bool a = sendPayload(kVelocityX, vx);
  const bool b = sendPayload(kVelocityY, vy);
  const bool c = sendPayload(kYawRate, wz);
  return a && b && c;
}

bool DeepRoboticsDriver::sendHeartbeat() { return sendSimple(kHeartbeat); }

bool DeepRoboticsDriver::setMode(DriverMode mode) {
  switch (mode) {
    case DriverMode::kAutonomous: return sendSimple(kAutonomousMode);
    case DriverMode::kManual: return sendSimple(kManualMode);
    case DriverMode::kStandToggle: return sendSimple(kStandToggle);
  }
  return false;
}

bool DeepRoboticsDriver::emergencyStop() { return sendSimple(kSoftEmergencyStop); }

int DeepRoboticsDriver::poll() {
  int delivered = 0;
  for (;;) {
    const long n = socket_.receive(rx_, sizeof rx_);
    if (n < 0) break;
    if (static_cast<std::size_t>(n) > sizeof rx_) {  // longer than any packet; only a prefix was stored
      rejects_.add(PacketError::kWrongSize);
      continue;
    }
    const StateParse p = parseState(rx_, static_cast<std::size_t>(n));
    if (p.error != PacketError::kNone) {
      rejects_.add(p.error);
      continue;
    }
    const double stamp = p.odometry.stamp;
    if (have_stamp_ && stamp <= last_stamp_) {
      if (stamp >= last_stamp_ - config_.stale_window) {  // a duplicate, or overtaken by a newer one
        stale_.fetch_add(1, std::memory_order_relaxed);
        continue;
      }
      clock_restarts_.fetch_add(1, std::memory_order_relaxed);
    }
    have_stamp_ = true;
    last_stamp_ = stamp;
    odometry_.fetch_add(1, std::memory_order_relaxed);
    deliverOdometry(p.odometry);
    ++delivered;
  }
  return delivered;
}

DriverStats DeepRoboticsDriver::stats() const {
  DriverStats s;
  s.packets_sent = sent_.load(std::memory_order_relaxed);
  s.send_failures = send_failures_.load(std::memory_order_relaxed);
  s.odometry_received = odometry_.load(std::memory_order_relaxed);
  s.inbound_rejected = rejects_.total();
  s.inbound_foreign = socket_.droppedForeign();
  s.inbound_stale = stale_.load(std::memory_order_relaxed);
  return s;
}

}  // namespace kinonav::bridge
