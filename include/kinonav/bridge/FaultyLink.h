#pragma once
/// \file
/// A loopback UDP relay between the bridge and a motion host that injects network faults:
/// seeded loss, delay with jitter, reordering, duplication and outages. Used by the closed-loop
/// fault tests and by `kinonav-faultylink`.

#include "kinonav/bridge/Ipv4Endpoint.h"
#include "kinonav/bridge/UdpSocket.h"

#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace kinonav::bridge {

/// The faults of one direction of the link. Each datagram is, in this order: dropped with
/// probability \p loss; delayed by a uniform draw from [delay_min, delay_max] (datagrams sent
/// closer together than delay_max - delay_min may overtake each other); held back by a further
/// reorder_delay with probability \p reorder (so the next ones overtake it); and delivered a second
/// time, with its own delay draw, with probability \p duplicate.
struct LinkFaults {
  double loss = 0.0;           ///< probability in [0, 1]
  double delay_min = 0.0;      ///< [s]
  double delay_max = 0.0;      ///< [s], >= delay_min
  double reorder = 0.0;        ///< probability in [0, 1]
  double reorder_delay = 0.05; ///< [s] extra delay of a held-back datagram
  double duplicate = 0.0;      ///< probability in [0, 1]
};

/// Both directions cut from \p start for \p duration [s], counted from FaultyLink::run()'s start.
struct LinkOutage {
  double start = 0.0;
  double duration = 0.0;
};

struct FaultyLinkParams {
  Ipv4Endpoint bridge_side{0x7f000001u, 0};  ///< the bridge sends its commands here (its "robot")
  Ipv4Endpoint robot_side{0x7f000001u, 0};   ///< the motion host sends its state here
  Ipv4Endpoint robot{0x7f000001u, 43893};    ///< where commands are relayed to (the motion host)
  /// Where state is relayed to; port 0 = the source of the last command datagram (the bridge).
  Ipv4Endpoint bridge{0x7f000001u, 0};
  LinkFaults to_robot;   ///< commands
  LinkFaults to_bridge;  ///< state
  std::vector<LinkOutage> outages;
  std::uint64_t seed = 1;
  /// Throws std::invalid_argument naming the field and the value.
  void validate() const;
};

/// Counters of one direction.
struct LinkDirectionStats {
  std::uint64_t received = 0;        ///< datagrams that entered the link
  std::uint64_t lost = 0;            ///< dropped by the loss draw
  std::uint64_t outage_dropped = 0;  ///< dropped because the link was down
  std::uint64_t held_back = 0;       ///< given the extra reorder delay
  std::uint64_t duplicated = 0;      ///< second copies scheduled
  std::uint64_t delivered = 0;       ///< datagrams sent on (copies included)
  std::uint64_t overtaken = 0;       ///< delivered after a datagram that entered the link later
  std::uint64_t unroutable = 0;      ///< state arrived before any command told where the bridge is
  double max_delay = 0.0;            ///< [s] longest time a delivered datagram spent in the link
};

class FaultyLink {
public:
  /// Binds both sides; throws std::runtime_error naming the address, std::invalid_argument for
  /// bad parameters.
  explicit FaultyLink(FaultyLinkParams params);

  Ipv4Endpoint bridgeSide() const { return bridgeSide_.localEndpoint(); }
  Ipv4Endpoint robotSide() const { return robotSide_.localEndpoint(); }

  /// Relays until \p stop becomes true or \p duration_s (> 0) elapsed. Datagrams still in the
  /// link when it ends are dropped.
  void run(const std::atomic<bool>& stop, double duration_s = 0.0);

  /// Cuts (true) or restores (false) both directions now, in addition to the scheduled outages.
  void setDown(bool down) { forcedDown_.store(down, std::memory_order_relaxed); }
  /// True while the link is cut (a scheduled outage or setDown).
  bool down() const { return down_.load(std::memory_order_relaxed); }
  /// CLOCK_MONOTONIC nanoseconds at which run() started (the outages' time origin); 0 before.
  std::int64_t startNanoseconds() const { return start_ns_.load(std::memory_order_acquire); }

  LinkDirectionStats toRobotStats() const;
  LinkDirectionStats toBridgeStats() const;
  /// One line per direction, for logs and the CLI tool.
  std::string summary() const;

private:
  struct Pending {
    std::int64_t due_ns;
    std::uint64_t order;   // tie-break: equal due times leave in arrival order
    std::uint64_t seq;     // arrival index within its direction
    std::int64_t in_ns;    // when it entered the link
    int direction;         // 0 to the robot, 1 to the bridge
    std::vector<std::uint8_t> bytes;
  };
  static bool later(const Pending& a, const Pending& b);  // heap order: earliest (due, order) on top
  void accept(int direction, const std::uint8_t* data, std::size_t size, std::int64_t now_ns);
  void deliverDue(std::int64_t now_ns);
  double uniform01();

  FaultyLinkParams params_;
  UdpSocket bridgeSide_, robotSide_;
  Ipv4Endpoint bridge_;            // run() thread only
  std::vector<Pending> queue_;     // min-heap on (due_ns, order); run() thread only
  std::uint64_t order_ = 0, seq_[2] = {0, 0}, maxDeliveredSeq_[2] = {0, 0};
  bool deliveredAny_[2] = {false, false};
  std::uint64_t rng_;              // splitmix64 state
  std::atomic<bool> forcedDown_{false}, down_{false};
  std::atomic<std::int64_t> start_ns_{0};
  mutable std::mutex statsMutex_;
  LinkDirectionStats stats_[2];
};

}  // namespace kinonav::bridge
