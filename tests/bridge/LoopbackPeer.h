#pragma once
// An in-process kinonav-simrobot on 127.0.0.1 (ephemeral ports) plus a DeepRoboticsDriver
// pointed at it, and helpers to read the command stream the robot side received.

#include "kinonav/bridge/DeepRoboticsDriver.h"
#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/bridge/MonotonicClock.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>
#include <vector>

namespace kinonav::test {

struct Loopback {
  /// \p state_on false: the peer sends no state packets from the start.
  explicit Loopback(const RobotModel& robot, bridge::SimPeerParams params = {}, bool state_on = true) {
    params.listen = bridge::Ipv4Endpoint::loopback(0);
    peer = std::make_unique<bridge::DeepRoboticsSimPeer>(robot, params);
    bridge::DeepRoboticsDriverConfig config;
    config.robot = peer->localEndpoint();
    config.local = bridge::Ipv4Endpoint::loopback(0);
    driver = std::make_unique<bridge::DeepRoboticsDriver>(config);
    peer->setStateDestination(driver->localEndpoint());
    peer->setStateSending(state_on);
    thread = std::thread([this] { peer->run(stop); });
  }
  ~Loopback() { shutdown(); }
  void shutdown() {
    stop = true;
    if (thread.joinable()) thread.join();
  }

  std::atomic<bool> stop{false};
  std::unique_ptr<bridge::DeepRoboticsSimPeer> peer;
  std::unique_ptr<bridge::DeepRoboticsDriver> driver;
  std::thread thread;
};

/// One velocity command as received: the time of its vx packet and the three values.
struct ReceivedVelocity {
  double t = 0.0;
  double vx = 0.0, vy = 0.0, wz = 0.0;
};

/// Groups the peer's log into velocity triples (vx, vy, wz packets in a row, as the driver sends).
inline std::vector<ReceivedVelocity> velocityTriples(const std::vector<bridge::SimPeerEvent>& events) {
  using namespace bridge::deeprobotics;
  std::vector<ReceivedVelocity> out;
  for (std::size_t i = 0; i + 2 < events.size(); ++i) {
    if (events[i].code == kVelocityX && events[i + 1].code == kVelocityY && events[i + 2].code == kYawRate) {
      out.push_back({events[i].t, events[i].value, events[i + 1].value, events[i + 2].value});
      i += 2;
    }
  }
  return out;
}

/// Sleeps in small steps until \p pred holds or \p timeout_s passed; returns pred().
template <class Pred>
bool waitFor(Pred pred, double timeout_s) {
  const double end = bridge::monotonicSeconds() + timeout_s;
  while (!pred()) {
    if (bridge::monotonicSeconds() > end) return pred();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

struct RateStats {
  double mean_rate = 0.0;     // [Hz] 1 / mean interval
  double jitter_sd = 0.0;     // [s] standard deviation of the intervals
  double max_deviation = 0.0; // [s] largest |interval - nominal|
  std::size_t intervals = 0;
};

inline RateStats rateOf(const std::vector<double>& times, double nominal_hz) {
  RateStats r;
  if (times.size() < 2) return r;
  double sum = 0.0, sum2 = 0.0;
  for (std::size_t i = 1; i < times.size(); ++i) {
    const double d = times[i] - times[i - 1];
    sum += d;
    sum2 += d * d;
    r.max_deviation = std::max(r.max_deviation, std::fabs(d - 1.0 / nominal_hz));
  }
  r.intervals = times.size() - 1;
  const double mean = sum / static_cast<double>(r.intervals);
  r.mean_rate = 1.0 / mean;
  r.jitter_sd = std::sqrt(std::max(0.0, sum2 / static_cast<double>(r.intervals) - mean * mean));
  return r;
}

}  // namespace kinonav::test
