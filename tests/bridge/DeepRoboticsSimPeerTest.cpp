#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/bridge/DeepRoboticsProtocol.h"

#include "LoopbackPeer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

using namespace kinonav;
using namespace kinonav::bridge;
using namespace kinonav::bridge::deeprobotics;

namespace {

RobotModel lite3() { return RobotModel::fromYaml(test::sourcePath("robots/deeprobotics_lite3.yaml")); }

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

struct Peer {
  explicit Peer(SimPeerParams p = {}) {
    p.listen = Ipv4Endpoint::loopback(0);
    p.state_to = state.localEndpoint();
    peer = std::make_unique<DeepRoboticsSimPeer>(lite3(), p);
    thread = std::thread([this] { peer->run(stop); });
  }
  ~Peer() { shutdown(); }
  void shutdown() {
    stop = true;
    if (thread.joinable()) thread.join();
  }
  void simple(std::int32_t code) {
    std::uint8_t b[kSimpleCommandSize];
    encodeSimpleCommand(code, 0, b);
    ASSERT_TRUE(commander.sendTo(peer->localEndpoint(), b, sizeof b));
  }
  void velocity(double vx, double vy, double wz) {
    std::uint8_t b[kPayloadCommandSize];
    const std::int32_t codes[3] = {kVelocityX, kVelocityY, kYawRate};
    const double v[3] = {vx, vy, wz};
    for (int i = 0; i < 3; ++i) {
      encodePayloadCommand(codes[i], v[i], b);
      ASSERT_TRUE(commander.sendTo(peer->localEndpoint(), b, sizeof b));
    }
  }
  // Waits until the peer logged \p n commands.
  void settle(std::size_t n) {
    test::waitFor([&] { return peer->events().size() + peer->stats().rejected >= n; }, 2.0);
  }
  UdpSocket commander{Ipv4Endpoint::loopback(0)};
  UdpSocket state{Ipv4Endpoint::loopback(0)};
  std::atomic<bool> stop{false};
  std::unique_ptr<DeepRoboticsSimPeer> peer;
  std::thread thread;
};

}  // namespace

TEST(DeepRoboticsSimPeer, VelocityActsOnlyInAutonomousModeWhileStanding) {
  Peer p;
  double vx, vy, wz;
  p.velocity(0.3, 0.1, 0.2);
  p.settle(3);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(p.peer->stats().ignored_velocity, 3u);
  p.simple(kAutonomousMode);
  p.velocity(0.3, 0.1, 0.2);
  p.settle(7);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.3);
  EXPECT_EQ(vy, 0.1);
  EXPECT_EQ(wz, 0.2);
  p.simple(kStandToggle);  // lie down: stops and ignores velocity
  p.velocity(0.3, 0.1, 0.2);
  p.settle(11);
  EXPECT_FALSE(p.peer->standing());
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  p.simple(kStandToggle);
  p.velocity(0.2, 0.0, 0.0);
  p.settle(15);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.2);
  p.simple(kSoftEmergencyStop);
  p.velocity(0.2, 0.0, 0.0);
  p.settle(19);
  EXPECT_FALSE(p.peer->autonomous());
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  p.simple(kAutonomousMode);
  p.velocity(2.0, 0.0, 0.0);  // beyond the limit: the body clamps it
  p.settle(23);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 1.0);
  p.simple(kManualMode);
  p.settle(24);
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(p.peer->stats().commands, 24u);
}

TEST(DeepRoboticsSimPeer, StopsWithinItsTimeoutWhenTheSenderDies) {
  Peer p;
  p.simple(kAutonomousMode);
  // A sender streaming at 50 Hz that is then killed (sends nothing more, not even zeros).
  for (int k = 0; k < 25; ++k) {
    p.velocity(0.5, 0.0, 0.3);
    sleepSeconds(0.02);
  }
  ASSERT_TRUE(test::waitFor([&] { return !p.peer->timeouts().empty(); }, 1.0));
  sleepSeconds(0.1);
  const auto timeouts = p.peer->timeouts();
  ASSERT_EQ(timeouts.size(), 1u);
  const double delay = timeouts[0].stopped_at - timeouts[0].last_command;
  std::printf("[ timeout  ] robot stopped %.1f ms after the last velocity command (timeout 250 ms)\n", delay * 1e3);
  EXPECT_GE(delay, 0.25);
  EXPECT_LE(delay, 0.25 + 0.04);  // scheduling slack
  double vx, vy, wz;
  p.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  EXPECT_EQ(wz, 0.0);
  // The body then decays with its lag / deceleration limit.
  ASSERT_TRUE(test::waitFor([&] { return std::fabs(p.peer->odometry().vx_body) < 1e-3; }, 2.0));
  EXPECT_EQ(p.peer->stats().timeouts, 1u);
}

TEST(DeepRoboticsSimPeer, SendsStateAtFiftyHertzThatIntegratesTheCommands) {
  Peer p;
  p.simple(kAutonomousMode);
  std::vector<double> stamps;
  Odometry last;
  const double end = monotonicSeconds() + 1.5;
  while (monotonicSeconds() < end) {
    p.velocity(0.4, 0.0, 0.0);
    const double until = monotonicSeconds() + 0.02;
    while (monotonicSeconds() < until) {
      p.state.waitReadable(2000000);
      std::uint8_t b[512];
      long n;
      while ((n = p.state.receive(b, sizeof b)) >= 0) {
        const StateParse s = parseState(b, static_cast<std::size_t>(n));
        ASSERT_EQ(s.error, PacketError::kNone) << describe(s.error);
        stamps.push_back(s.odometry.stamp);
        last = s.odometry;
      }
    }
  }
  const test::RateStats r = test::rateOf(stamps, 50.0);
  std::printf("[ state    ] %zu state packets: mean %.2f Hz, jitter sd %.3f ms\n", stamps.size(), r.mean_rate,
              r.jitter_sd * 1e3);
  EXPECT_NEAR(r.mean_rate, 50.0, 5.0);
  // 1.5 s at 0.4 m/s behind a 0.15 s lag (acceleration 1 m/s^2 is not reached: 0.4 / 0.15 > 1,
  // so a short ramp first): x between 0.4 (1.5 - 0.15 - 0.1) and 0.4 * 1.5.
  EXPECT_GT(last.x, 0.4 * 1.2);
  EXPECT_LT(last.x, 0.4 * 1.5);
  EXPECT_NEAR(last.vx_body, 0.4, 0.01);
  EXPECT_NEAR(last.vx_world, 0.4, 0.01);
  EXPECT_EQ(last.y, 0.0);
}

TEST(DeepRoboticsSimPeer, LogsEveryCommandAndCountsGarbage) {
  test::TempDir dir("simpeer");
  Peer p;
  p.simple(kHeartbeat);
  p.simple(kAutonomousMode);
  p.velocity(0.1, -0.2, 0.3);
  const std::uint8_t junk[7] = {1, 2, 3, 4, 5, 6, 7};
  ASSERT_TRUE(p.commander.sendTo(p.peer->localEndpoint(), junk, sizeof junk));
  std::uint8_t nan_cmd[kPayloadCommandSize];
  encodePayloadCommand(kVelocityX, std::nan(""), nan_cmd);
  ASSERT_TRUE(p.commander.sendTo(p.peer->localEndpoint(), nan_cmd, sizeof nan_cmd));
  p.settle(7);
  p.shutdown();
  EXPECT_EQ(p.peer->stats().rejected, 2u);
  const std::string path = dir.file("log.csv");
  p.peer->writeLog(path);
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,code,value");
  std::vector<std::pair<int, double>> rows;
  double prev_t = 0.0;
  while (std::getline(in, line)) {
    double t, v;
    int code;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%d,%lf", &t, &code, &v), 3) << line;
    EXPECT_GE(t, prev_t);
    prev_t = t;
    rows.emplace_back(code, v);
  }
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0].first, kHeartbeat);
  EXPECT_EQ(rows[1].first, kAutonomousMode);
  EXPECT_EQ(rows[2], std::make_pair(320, 0.1));
  EXPECT_EQ(rows[3], std::make_pair(325, -0.2));
  EXPECT_EQ(rows[4], std::make_pair(321, 0.3));
}

TEST(DeepRoboticsSimPeer, RejectsBadParameters) {
  SimPeerParams p;
  p.listen = Ipv4Endpoint::loopback(0);
  p.command_timeout = 0.0;
  EXPECT_THROW(DeepRoboticsSimPeer(lite3(), p), std::invalid_argument);
  p.command_timeout = 0.25;
  p.state_rate_hz = -1.0;
  EXPECT_THROW(DeepRoboticsSimPeer(lite3(), p), std::invalid_argument);
}
