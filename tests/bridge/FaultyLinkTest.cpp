// FaultyLink, measured from outside: numbered datagrams stamped with their send time go through the
// relay between two plain sockets; what arrives (which, when, in what order, how often) is checked
// against the configured faults.

#include "kinonav/bridge/FaultyLink.h"

#include "kinonav/bridge/LittleEndian.h"
#include "kinonav/bridge/MonotonicClock.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <atomic>
#include <map>
#include <stdexcept>
#include <thread>
#include <vector>

using namespace kinonav::bridge;

namespace {

struct Arrival {
  std::int32_t seq;
  double sent, received;
};

/// A bridge-side and a robot-side socket around a running FaultyLink.
struct LinkBench {
  explicit LinkBench(FaultyLinkParams p) : robot(Ipv4Endpoint::loopback(0)), bridge(Ipv4Endpoint::loopback(0)) {
    p.robot = robot.localEndpoint();
    link = std::make_unique<FaultyLink>(p);
    thread = std::thread([this] { link->run(stop); });
  }
  ~LinkBench() {
    stop = true;
    thread.join();
  }

  /// Sends \p count numbered datagrams bridge -> robot, \p batch every \p gap_s, and collects
  /// what the robot side receives until \p linger_s after the last send.
  std::vector<Arrival> send(int count, int batch, double gap_s, double linger_s) {
    std::vector<Arrival> got;
    auto drain = [&] {
      std::uint8_t b[64];
      Ipv4Endpoint from;
      long n;
      while ((n = robot.receive(b, sizeof b, &from)) >= 0)
        if (n == 20) got.push_back({getInt32LE(b), getDoubleLE(b + 4), monotonicSeconds()});
    };
    std::int64_t next = monotonicNanoseconds();
    for (int i = 0; i < count; ++i) {
      std::uint8_t b[20] = {};
      putInt32LE(b, i);
      putDoubleLE(b + 4, monotonicSeconds());
      bridge.sendTo(link->bridgeSide(), b, sizeof b);
      if ((i + 1) % batch == 0) {
        next += toNanoseconds(gap_s);
        while (monotonicNanoseconds() < next) {
          robot.waitReadable(std::max<std::int64_t>(0, next - monotonicNanoseconds()));
          drain();
        }
      }
    }
    const std::int64_t until = monotonicNanoseconds() + toNanoseconds(linger_s);
    while (monotonicNanoseconds() < until) {
      robot.waitReadable(1000000);
      drain();
    }
    return got;
  }

  UdpSocket robot, bridge;
  std::unique_ptr<FaultyLink> link;
  std::atomic<bool> stop{false};
  std::thread thread;
};

std::map<std::int32_t, int> copies(const std::vector<Arrival>& a) {
  std::map<std::int32_t, int> m;
  for (const Arrival& x : a) ++m[x.seq];
  return m;
}

}  // namespace

TEST(FaultyLink, RefusesBadParametersNamingTheField) {
  auto expectRefused = [](FaultyLinkParams p, const std::string& field) {
    p.robot = Ipv4Endpoint::loopback(9);
    try {
      FaultyLink link(p);
      FAIL() << "accepted a bad " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  FaultyLinkParams p;
  p.to_robot.loss = 1.5;
  expectRefused(p, "to_robot.loss");
  p = {};
  p.to_bridge.delay_min = 0.1;
  p.to_bridge.delay_max = 0.05;
  expectRefused(p, "to_bridge.delay_max");
  p = {};
  p.to_robot.duplicate = -0.1;
  expectRefused(p, "to_robot.duplicate");
  p = {};
  p.outages = {{1.0, std::nan("")}};
  expectRefused(p, "outages[0].duration");
}

TEST(FaultyLink, NoFaultsRelaysEverythingInOrder) {
  LinkBench bench(FaultyLinkParams{});
  const std::vector<Arrival> got = bench.send(300, 2, 0.002, 0.05);
  ASSERT_EQ(got.size(), 300u);
  for (std::size_t i = 0; i < got.size(); ++i) EXPECT_EQ(got[i].seq, static_cast<std::int32_t>(i));
  EXPECT_EQ(bench.link->toRobotStats().overtaken, 0u);
}

TEST(FaultyLink, LosesTheConfiguredFractionTheSameWayForTheSameSeed) {
  std::uint64_t lost[2];
  for (int run = 0; run < 2; ++run) {
    FaultyLinkParams p;
    p.to_robot.loss = 0.3;
    p.seed = 7;
    LinkBench bench(p);
    // 1000 datagrams a second: a link thread descheduled for a while must not overflow its socket.
    const std::vector<Arrival> got = bench.send(1000, 2, 0.002, 0.05);
    const LinkDirectionStats s = bench.link->toRobotStats();
    EXPECT_EQ(s.received, 1000u);
    EXPECT_EQ(s.lost + got.size(), s.received);
    EXPECT_EQ(s.delivered, got.size());
    // 1000 draws of p = 0.3: the standard deviation of the count is 14.5.
    EXPECT_NEAR(static_cast<double>(s.lost), 300.0, 60.0);
    for (const auto& [seq, n] : copies(got)) EXPECT_EQ(n, 1) << seq;
    lost[run] = s.lost;
  }
  EXPECT_EQ(lost[0], lost[1]);  // the draws depend on the seed only, not on timing
}

TEST(FaultyLink, DelaysWithinTheJitterRangeAndJitterReorders) {
  FaultyLinkParams p;
  p.to_robot.delay_min = 0.02;
  p.to_robot.delay_max = 0.1;
  LinkBench bench(p);
  const std::vector<Arrival> got = bench.send(400, 4, 0.004, 0.2);
  ASSERT_EQ(got.size(), 400u);
  std::vector<double> delays;
  int outOfOrder = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    delays.push_back(got[i].received - got[i].sent);
    if (i > 0 && got[i].seq < got[i - 1].seq) ++outOfOrder;
  }
  std::sort(delays.begin(), delays.end());
  EXPECT_GE(delays.front(), 0.02);             // never early
  EXPECT_LT(delays[delays.size() / 2], 0.075);  // median of U(20, 100) ms is 60 ms (+ wake-up latency)
  EXPECT_GT(delays[delays.size() / 2], 0.045);
  EXPECT_GT(delays.back(), 0.085);              // the range is used
  EXPECT_GT(outOfOrder, 50);                    // 80 ms of jitter over 4 ms batches reorders a lot
  EXPECT_GT(bench.link->toRobotStats().overtaken, 50u);
  EXPECT_LE(bench.link->toRobotStats().max_delay, delays.back() + 1e-3);
}

TEST(FaultyLink, HeldBackDatagramsAreOvertakenByTheirSuccessors) {
  FaultyLinkParams p;
  p.to_robot.reorder = 0.2;
  p.to_robot.reorder_delay = 0.05;
  LinkBench bench(p);
  const std::vector<Arrival> got = bench.send(500, 5, 0.005, 0.1);
  ASSERT_EQ(got.size(), 500u);
  const LinkDirectionStats s = bench.link->toRobotStats();
  EXPECT_NEAR(static_cast<double>(s.held_back), 100.0, 35.0);
  // Without delay the others leave in order, so only held-back ones arrive after a later one:
  // all of them, unless nothing followed within the 50 ms (the very last datagram; or the link
  // thread was descheduled for longer, on a loaded machine).
  std::size_t overtaken = 0;
  std::int32_t highest = -1;
  for (const Arrival& a : got) {
    if (a.seq < highest) ++overtaken;
    highest = std::max(highest, a.seq);
  }
  EXPECT_LE(overtaken, s.held_back);
  EXPECT_GE(overtaken, s.held_back * 4 / 5);
  EXPECT_EQ(s.overtaken, overtaken);
}

TEST(FaultyLink, DuplicatesTheConfiguredFraction) {
  FaultyLinkParams p;
  p.to_robot.duplicate = 0.25;
  LinkBench bench(p);
  const std::vector<Arrival> got = bench.send(800, 2, 0.002, 0.05);
  const LinkDirectionStats s = bench.link->toRobotStats();
  EXPECT_EQ(got.size(), 800u + s.duplicated);
  EXPECT_NEAR(static_cast<double>(s.duplicated), 200.0, 45.0);
  std::size_t twice = 0;
  for (const auto& [seq, n] : copies(got)) {
    EXPECT_LE(n, 2) << seq;
    if (n == 2) ++twice;
  }
  EXPECT_EQ(twice, s.duplicated);
}

TEST(FaultyLink, AnOutageDropsBothWaysAndTheLinkComesBack) {
  FaultyLinkParams p;
  LinkBench bench(p);
  // Robot -> bridge goes to whoever sent commands last: learn the bridge first.
  ASSERT_EQ(bench.send(10, 10, 0.01, 0.02).size(), 10u);
  bench.link->setDown(true);
  while (!bench.link->down()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::uint8_t state[8] = {1, 2, 3, 4, 5, 6, 7, 8};
  for (int i = 0; i < 20; ++i) bench.robot.sendTo(bench.link->robotSide(), state, sizeof state);
  EXPECT_TRUE(bench.send(50, 10, 0.005, 0.05).empty());
  std::uint8_t b[16];
  EXPECT_LT(bench.bridge.receive(b, sizeof b), 0);
  bench.link->setDown(false);
  while (bench.link->down()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  EXPECT_EQ(bench.send(50, 10, 0.005, 0.05).size(), 50u);
  bench.robot.sendTo(bench.link->robotSide(), state, sizeof state);
  ASSERT_TRUE(bench.bridge.waitReadable(500000000));
  EXPECT_EQ(bench.bridge.receive(b, sizeof b), 8);
  const LinkDirectionStats toRobot = bench.link->toRobotStats(), toBridge = bench.link->toBridgeStats();
  EXPECT_EQ(toRobot.outage_dropped, 50u);
  EXPECT_EQ(toBridge.outage_dropped, 20u);
  EXPECT_EQ(toBridge.delivered, 1u);
}

TEST(FaultyLink, ScheduledOutageCoversItsInterval) {
  FaultyLinkParams p;
  p.outages = {{0.3, 0.4}};
  LinkBench bench(p);
  while (bench.link->startNanoseconds() == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const double t0 = static_cast<double>(bench.link->startNanoseconds()) * 1e-9;  // the outages' origin
  const std::vector<Arrival> got = bench.send(250, 5, 0.02, 0.05);  // 1 s of sends
  const LinkDirectionStats s = bench.link->toRobotStats();
  EXPECT_EQ(got.size() + s.outage_dropped, 250u);
  // 0.4 s of 250 datagrams per second: about 100 lost, none outside [0.3, 0.7] s after the start.
  EXPECT_NEAR(static_cast<double>(s.outage_dropped), 100.0, 12.0);
  for (const Arrival& a : got) EXPECT_FALSE(a.sent - t0 > 0.31 && a.sent - t0 < 0.69) << a.sent - t0;
}
