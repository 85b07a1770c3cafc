#include "kinonav/bridge/DeepRoboticsSimPeer.h"

#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/MonotonicClock.h"
#include "kinonav/common/AtomicFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace kinonav::bridge {

using namespace deeprobotics;

void SimPeerParams::validate() const {
  if (!std::isfinite(command_timeout) || !(command_timeout > 0.0))
    throw std::invalid_argument("simulated robot: command_timeout must be > 0, got " + std::to_string(command_timeout));
  if (!std::isfinite(state_rate_hz) || !(state_rate_hz > 0.0) || state_rate_hz > 1000.0)
    throw std::invalid_argument("simulated robot: state_rate_hz must be in (0, 1000], got " +
                                std::to_string(state_rate_hz));
  for (int s : {native_signs.vx, native_signs.vy, native_signs.wz})
    if (s != 1 && s != -1) throw std::invalid_argument("simulated robot: native_signs must be 1 or -1");
}

DeepRoboticsSimPeer::DeepRoboticsSimPeer(const RobotModel& robot, SimPeerParams params)
    : params_((params.validate(), params)),
      socket_(params_.listen),
      sim_(robot, params_.sim, params_.start),
      standing_(params_.start_standing) {
  events_.reserve(1 << 14);
}

void DeepRoboticsSimPeer::setStateDestination(const Ipv4Endpoint& to) {
  std::lock_guard<std::mutex> lock(mutex_);
  params_.state_to = to;
}

void DeepRoboticsSimPeer::advanceTo(std::int64_t now_ns) {
  if (now_ns > sim_ns_) {
    sim_.step(static_cast<double>(now_ns - sim_ns_) * 1e-9);
    sim_ns_ = now_ns;
  }
}

void DeepRoboticsSimPeer::applyCommand() { sim_.setCommand(requested_[0], requested_[1], requested_[2]); }

void DeepRoboticsSimPeer::handle(const std::uint8_t* data, std::size_t size, double t) {
  const CommandParse p = parseCommand(data, size);
  std::lock_guard<std::mutex> lock(mutex_);
  if (p.error != PacketError::kNone) {
    ++stats_.rejected;
    return;
  }
  const std::int64_t t_ns = toNanoseconds(t);
  advanceTo(t_ns);
  const Command& c = p.command;
  events_.push_back({t, c.code, c.type == kTypePayload ? c.payload : static_cast<double>(c.value)});
  ++stats_.commands;
  auto zero = [&] {
    requested_[0] = requested_[1] = requested_[2] = 0.0;
    last_velocity_ns_ = 0;
    applyCommand();
  };
  switch (c.code) {
    case kVelocityX:
    case kVelocityY:
    case kYawRate: {
      if (!autonomous_ || !standing_) {
        ++stats_.ignored_velocity;
        break;
      }
      const int axis = c.code == kVelocityX ? 0 : (c.code == kVelocityY ? 1 : 2);
      const int sign[3] = {params_.native_signs.vx, params_.native_signs.vy, params_.native_signs.wz};
      requested_[axis] = sign[axis] * c.payload;  // the log keeps the value as received
      last_velocity_ns_ = t_ns;
      applyCommand();
      break;
    }
    case kHeartbeat: ++stats_.heartbeats; break;
    case kAutonomousMode: autonomous_ = true; break;
    case kManualMode:
      autonomous_ = false;
      zero();
      break;
    case kStandToggle:
      standing_ = !standing_;
      zero();
      break;
    case kSoftEmergencyStop:
      autonomous_ = false;
      zero();
      break;
    default: break;  // parseCommand admits only the codes above
  }
}

void DeepRoboticsSimPeer::sendState(std::int64_t now_ns) {
  Odometry o = sim_.odometry();
  o.stamp = static_cast<double>(now_ns) * 1e-9;
  std::uint8_t packet[kStatePacketSize];
  encodeState(o, packet);
  if (socket_.sendTo(params_.state_to, packet, sizeof packet)) ++stats_.state_sent;
}

void DeepRoboticsSimPeer::run(const std::atomic<bool>& stop, double duration_s) {
  const std::int64_t start = monotonicNanoseconds();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    sim_ns_ = std::max(sim_ns_, start);
  }
  const std::int64_t state_period = toNanoseconds(1.0 / params_.state_rate_hz);
  const std::int64_t timeout_ns = toNanoseconds(params_.command_timeout);
  const std::int64_t end =
      duration_s > 0.0 ? start + toNanoseconds(duration_s) : std::numeric_limits<std::int64_t>::max();
  const std::int64_t max_wait = 20000000;  // re-check the stop flag at least every 20 ms
  std::int64_t next_state = start;
  std::uint8_t buffer[2048];
  while (!stop.load(std::memory_order_relaxed)) {
    std::int64_t now = monotonicNanoseconds();
    if (now >= end) break;
    std::int64_t deadline = std::min(next_state, end);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (last_velocity_ns_ != 0) deadline = std::min(deadline, last_velocity_ns_ + timeout_ns + 1);
    }
    socket_.waitReadable(std::min(deadline - now, max_wait));
    for (;;) {
      const long n = socket_.receive(buffer, sizeof buffer);
      if (n < 0) break;
      const double t = monotonicSeconds();
      if (static_cast<std::size_t>(n) > sizeof buffer) {  // truncated: certainly not a command
        std::lock_guard<std::mutex> lock(mutex_);
        ++stats_.rejected;
        continue;
      }
      handle(buffer, static_cast<std::size_t>(n), t);
    }
    now = monotonicNanoseconds();
    std::lock_guard<std::mutex> lock(mutex_);
    // The robot-side safety: no velocity command for command_timeout -> stop.
    if (last_velocity_ns_ != 0 && now - last_velocity_ns_ > timeout_ns) {
      advanceTo(now);
      timeouts_.push_back({static_cast<double>(last_velocity_ns_) * 1e-9, static_cast<double>(now) * 1e-9});
      ++stats_.timeouts;
      requested_[0] = requested_[1] = requested_[2] = 0.0;
      last_velocity_ns_ = 0;
      applyCommand();
    }
    if (now >= next_state) {
      advanceTo(now);
      if (state_sending_.load(std::memory_order_relaxed)) sendState(now);
      next_state += state_period;
      if (next_state <= now) next_state = now + state_period;
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  advanceTo(monotonicNanoseconds());
}

std::vector<SimPeerEvent> DeepRoboticsSimPeer::events() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return events_;
}

std::vector<SimPeerTimeout> DeepRoboticsSimPeer::timeouts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return timeouts_;
}

Odometry DeepRoboticsSimPeer::odometry() const {
  std::lock_guard<std::mutex> lock(mutex_);
  Odometry o = sim_.odometry();
  o.stamp = static_cast<double>(sim_ns_) * 1e-9;
  return o;
}

void DeepRoboticsSimPeer::currentCommand(double& vx, double& vy, double& wz) const {
  std::lock_guard<std::mutex> lock(mutex_);
  vx = sim_.commandVx();
  vy = sim_.commandVy();
  wz = sim_.commandWz();
}

bool DeepRoboticsSimPeer::autonomous() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return autonomous_;
}

bool DeepRoboticsSimPeer::standing() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return standing_;
}

SimPeerStats DeepRoboticsSimPeer::stats() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return stats_;
}

void DeepRoboticsSimPeer::writeLog(const std::string& path) const {
  std::string out = "t,code,value\n";
  {
    std::lock_guard<std::mutex> lock(mutex_);
    out.reserve(out.size() + events_.size() * 40);
    char line[96];
    for (const auto& e : events_) {
      // %.17g: the value reads back bit for bit.
      std::snprintf(line, sizeof line, "%.6f,%d,%.17g\n", e.t, static_cast<int>(e.code), e.value);
      out += line;
    }
  }
  writeFileAtomically(path, out);
}

}  // namespace kinonav::bridge
