#include "kinonav/bridge/FaultyLink.h"

#include "kinonav/bridge/MonotonicClock.h"

#include <poll.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <stdexcept>

namespace kinonav::bridge {

namespace {

void requireProbability(double p, const std::string& field) {
  if (!std::isfinite(p) || p < 0.0 || p > 1.0)
    throw std::invalid_argument("faulty link: " + field + " must be a probability in [0, 1], got " + std::to_string(p));
}

void requireSeconds(double s, const std::string& field) {
  if (!std::isfinite(s) || s < 0.0 || s > 3600.0)
    throw std::invalid_argument("faulty link: " + field + " must be in [0, 3600] s, got " + std::to_string(s));
}

void validateFaults(const LinkFaults& f, const std::string& name) {
  requireProbability(f.loss, name + ".loss");
  requireProbability(f.reorder, name + ".reorder");
  requireProbability(f.duplicate, name + ".duplicate");
  requireSeconds(f.delay_min, name + ".delay_min");
  requireSeconds(f.delay_max, name + ".delay_max");
  requireSeconds(f.reorder_delay, name + ".reorder_delay");
  if (f.delay_max < f.delay_min)
    throw std::invalid_argument("faulty link: " + name + ".delay_max must be >= delay_min (" +
                                std::to_string(f.delay_min) + "), got " + std::to_string(f.delay_max));
}

}  // namespace

void FaultyLinkParams::validate() const {
  validateFaults(to_robot, "to_robot");
  validateFaults(to_bridge, "to_bridge");
  if (robot.port == 0) throw std::invalid_argument("faulty link: robot port must not be 0");
  for (std::size_t i = 0; i < outages.size(); ++i) {
    requireSeconds(outages[i].start, "outages[" + std::to_string(i) + "].start");
    requireSeconds(outages[i].duration, "outages[" + std::to_string(i) + "].duration");
  }
}

FaultyLink::FaultyLink(FaultyLinkParams params)
    : params_((params.validate(), std::move(params))),
      bridgeSide_(params_.bridge_side),
      robotSide_(params_.robot_side),
      bridge_(params_.bridge),
      rng_(params_.seed) {
  // Only the motion host may feed the state direction (the bridge side accepts anyone: the
  // bridge's address is learnt from it).
  robotSide_.restrictSource(Ipv4Endpoint{params_.robot.address, 0});
}

double FaultyLink::uniform01() {
  // splitmix64: a fixed, portable sequence for a given seed (std:: distributions are not).
  std::uint64_t z = (rng_ += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

bool FaultyLink::later(const Pending& a, const Pending& b) {
  return a.due_ns != b.due_ns ? a.due_ns > b.due_ns : a.order > b.order;
}

void FaultyLink::accept(int direction, const std::uint8_t* data, std::size_t size, std::int64_t now_ns) {
  const LinkFaults& f = direction == 0 ? params_.to_robot : params_.to_bridge;
  const std::uint64_t seq = seq_[direction]++;
  // Every draw is made for every datagram, so one fault's setting does not shift the others' draws.
  const double uLoss = uniform01(), uDelay = uniform01(), uReorder = uniform01(), uDup = uniform01(),
               uDupDelay = uniform01();
  std::lock_guard<std::mutex> lock(statsMutex_);
  LinkDirectionStats& s = stats_[direction];
  ++s.received;
  if (down_.load(std::memory_order_relaxed)) {
    ++s.outage_dropped;
    return;
  }
  if (uLoss < f.loss) {
    ++s.lost;
    return;
  }
  auto schedule = [&](double delay) {
    queue_.push_back(Pending{now_ns + toNanoseconds(delay), order_++, seq, now_ns, direction,
                             std::vector<std::uint8_t>(data, data + size)});
    std::push_heap(queue_.begin(), queue_.end(), later);
  };
  double delay = f.delay_min + uDelay * (f.delay_max - f.delay_min);
  if (uReorder < f.reorder) {
    delay += f.reorder_delay;
    ++s.held_back;
  }
  schedule(delay);
  if (uDup < f.duplicate) {
    ++s.duplicated;
    schedule(f.delay_min + uDupDelay * (f.delay_max - f.delay_min));
  }
}

void FaultyLink::deliverDue(std::int64_t now_ns) {
  while (!queue_.empty() && queue_.front().due_ns <= now_ns) {
    std::pop_heap(queue_.begin(), queue_.end(), later);
    Pending p = std::move(queue_.back());
    queue_.pop_back();
    std::lock_guard<std::mutex> lock(statsMutex_);
    LinkDirectionStats& s = stats_[p.direction];
    if (down_.load(std::memory_order_relaxed)) {  // in flight when the link went down
      ++s.outage_dropped;
      continue;
    }
    bool sent;
    if (p.direction == 0) {
      sent = robotSide_.sendTo(params_.robot, p.bytes.data(), p.bytes.size());
    } else {
      if (bridge_.port == 0) {
        ++s.unroutable;
        continue;
      }
      sent = bridgeSide_.sendTo(bridge_, p.bytes.data(), p.bytes.size());
    }
    if (!sent) continue;
    ++s.delivered;
    if (deliveredAny_[p.direction] && p.seq < maxDeliveredSeq_[p.direction]) ++s.overtaken;
    if (!deliveredAny_[p.direction] || p.seq > maxDeliveredSeq_[p.direction]) maxDeliveredSeq_[p.direction] = p.seq;
    deliveredAny_[p.direction] = true;
    s.max_delay = std::max(s.max_delay, static_cast<double>(now_ns - p.in_ns) * 1e-9);
  }
}

void FaultyLink::run(const std::atomic<bool>& stop, double duration_s) {
  const std::int64_t start = monotonicNanoseconds();
  start_ns_.store(start, std::memory_order_release);
  const std::int64_t end =
      duration_s > 0.0 ? start + toNanoseconds(duration_s) : std::numeric_limits<std::int64_t>::max();
  const std::int64_t max_wait = 1000000;  // 1 ms: re-check outages and the stop flag
  std::uint8_t buffer[2048];
  pollfd fds[2] = {{bridgeSide_.fd(), POLLIN, 0}, {robotSide_.fd(), POLLIN, 0}};
  while (!stop.load(std::memory_order_relaxed)) {
    std::int64_t now = monotonicNanoseconds();
    if (now >= end) break;
    bool down = forcedDown_.load(std::memory_order_relaxed);
    const double t = static_cast<double>(now - start) * 1e-9;
    for (const LinkOutage& o : params_.outages)
      if (t >= o.start && t < o.start + o.duration) down = true;
    down_.store(down, std::memory_order_relaxed);

    std::int64_t wait = max_wait;
    if (!queue_.empty()) wait = std::clamp<std::int64_t>(queue_.front().due_ns - now, 0, max_wait);
    const timespec ts{static_cast<time_t>(wait / 1000000000), static_cast<long>(wait % 1000000000)};
    fds[0].revents = fds[1].revents = 0;
    ::ppoll(fds, 2, &ts, nullptr);

    now = monotonicNanoseconds();
    long n;
    Ipv4Endpoint from;
    while ((n = bridgeSide_.receive(buffer, sizeof buffer, &from)) >= 0) {
      if (params_.bridge.port == 0) bridge_ = from;  // the bridge: whoever sends commands
      accept(0, buffer, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buffer), now);
    }
    while ((n = robotSide_.receive(buffer, sizeof buffer)) >= 0)
      accept(1, buffer, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buffer), now);
    deliverDue(monotonicNanoseconds());
  }
  queue_.clear();
}

LinkDirectionStats FaultyLink::toRobotStats() const {
  std::lock_guard<std::mutex> lock(statsMutex_);
  return stats_[0];
}

LinkDirectionStats FaultyLink::toBridgeStats() const {
  std::lock_guard<std::mutex> lock(statsMutex_);
  return stats_[1];
}

std::string FaultyLink::summary() const {
  std::string out;
  const char* names[2] = {"commands to the robot", "state to the bridge"};
  for (int d = 0; d < 2; ++d) {
    const LinkDirectionStats s = d == 0 ? toRobotStats() : toBridgeStats();
    char line[320];
    std::snprintf(line, sizeof line,
                  "%s: %llu received, %llu lost, %llu dropped in outages, %llu held back, %llu duplicated, "
                  "%llu delivered (%llu overtaken), max delay %.1f ms\n",
                  names[d], static_cast<unsigned long long>(s.received), static_cast<unsigned long long>(s.lost),
                  static_cast<unsigned long long>(s.outage_dropped), static_cast<unsigned long long>(s.held_back),
                  static_cast<unsigned long long>(s.duplicated), static_cast<unsigned long long>(s.delivered),
                  static_cast<unsigned long long>(s.overtaken), s.max_delay * 1e3);
    out += line;
  }
  return out;
}

}  // namespace kinonav::bridge
