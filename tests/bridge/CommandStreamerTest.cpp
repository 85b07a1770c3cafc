#include "kinonav/bridge/CommandStreamer.h"
#include "kinonav/bridge/LittleEndian.h"
#include "kinonav/bridge/SignalStop.h"
#include "kinonav/robot/VelocityLimits.h"
#include "kinonav/trajectory/Trajectory.h"

#include "LoopbackPeer.h"
#include "TestSupport.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <random>

using namespace kinonav;
using namespace kinonav::bridge;
using namespace kinonav::bridge::deeprobotics;
using kinonav::test::Loopback;
using kinonav::test::ReceivedVelocity;

namespace {

RobotModel lite3() { return RobotModel::fromYaml(test::sourcePath("robots/deeprobotics_lite3.yaml")); }

void sleepSeconds(double s) { std::this_thread::sleep_for(std::chrono::duration<double>(s)); }

bool isZero(const ReceivedVelocity& v) { return v.vx == 0.0 && v.vy == 0.0 && v.wz == 0.0; }

// Holds \p v as the setpoint for \p seconds, refreshing it at 20 Hz like a slow planner.
void holdSetpoint(CommandStreamer& s, const BodyVelocity& v, double seconds) {
  const double end = monotonicSeconds() + seconds;
  while (monotonicSeconds() < end) {
    s.setSetpoint(v);
    sleepSeconds(std::min(0.05, std::max(0.0, end - monotonicSeconds())));
  }
}

std::vector<double> timesOf(const std::vector<ReceivedVelocity>& v) {
  std::vector<double> t;
  for (const auto& x : v) t.push_back(x.t);
  return t;
}

int countCode(const std::vector<SimPeerEvent>& events, std::int32_t code) {
  return static_cast<int>(std::count_if(events.begin(), events.end(), [&](const SimPeerEvent& e) { return e.code == code; }));
}

// The stream ends with exit_zero_commands zero triples and then the manual-mode switch.
void expectSafeEnding(const std::vector<SimPeerEvent>& events, int zeros) {
  ASSERT_GE(events.size(), static_cast<std::size_t>(3 * zeros + 1));
  EXPECT_EQ(events.back().code, kManualMode);
  std::vector<SimPeerEvent> tail(events.end() - 1 - 3 * zeros, events.end() - 1);
  tail.erase(std::remove_if(tail.begin(), tail.end(), [](const SimPeerEvent& e) { return e.code == kHeartbeat; }),
             tail.end());
  const auto triples = test::velocityTriples(tail);
  ASSERT_GE(triples.size(), static_cast<std::size_t>(zeros - 1));
  for (const auto& t : triples) EXPECT_TRUE(isZero(t)) << t.vx << " " << t.vy << " " << t.wz;
}

}  // namespace

class StreamRate : public ::testing::TestWithParam<double> {};

TEST_P(StreamRate, ReceivedCommandStreamHasTheConfiguredRate) {
  const double rate = GetParam();
  Loopback loop(lite3());
  CommandStreamerParams p;
  p.rate_hz = rate;
  CommandStreamer streamer(*loop.driver, lite3(), p);
  streamer.start();
  holdSetpoint(streamer, {0.2, 0.0, 0.1}, 2.0);
  streamer.stop();
  loop.shutdown();
  const auto events = loop.peer->events();
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.front().code, kAutonomousMode);
  const auto triples = test::velocityTriples(events);
  // Leave out the three exit zeros: they are sent at the same rate but after stop().
  std::vector<double> times = timesOf(triples);
  times.resize(times.size() - 3);
  const test::RateStats r = test::rateOf(times, rate);
  std::printf("[ rate     ] nominal %.0f Hz: mean %.3f Hz over %zu intervals, jitter sd %.3f ms, max |dev| %.3f ms, "
              "max lateness %.3f ms\n",
              rate, r.mean_rate, r.intervals, r.jitter_sd * 1e3, r.max_deviation * 1e3,
              streamer.stats().max_lateness * 1e3);
  EXPECT_GE(r.intervals, static_cast<std::size_t>(1.5 * rate));
  EXPECT_NEAR(r.mean_rate, rate, 0.1 * rate);
  // Heartbeats on their own 5 Hz timer (>= 2 Hz is the robot's requirement).
  const double span = times.back() - times.front();
  const int heartbeats = countCode(events, kHeartbeat);
  std::printf("[ rate     ] heartbeats: %d in %.2f s (%.2f Hz)\n", heartbeats, span, heartbeats / span);
  EXPECT_GE(heartbeats / span, 4.0);
  EXPECT_LE(heartbeats / span, 6.5);
  expectSafeEnding(events, p.exit_zero_commands);
  const CommandStreamerStats s = streamer.stats();
  EXPECT_EQ(s.driver.packets_sent, 3 * s.cycles + s.heartbeats + 2);  // + autonomous and manual switches
  EXPECT_EQ(s.driver.send_failures, 0u);
  EXPECT_GT(s.driver.odometry_received, 50u);
}

INSTANTIATE_TEST_SUITE_P(Rates, StreamRate, ::testing::Values(20.0, 50.0, 100.0));

TEST(CommandStreamer, SendsTheTrajectorysBodyFrameVelocitiesAfterClampingAndSigns) {
  RobotModel robot = lite3();
  robot.driver_signs = {1, -1, -1};
  // A turning trajectory that exceeds every limit somewhere (vx 1, vy 0.5, wz 1.5, total 1).
  Trajectory traj;
  for (int k = 0; k <= 15; ++k) {
    const double t = 0.1 * k;
    TrajectorySample s;
    s.t = t;
    s.yaw = 0.8 * t - 0.3;
    s.vx = 1.4 * std::cos(0.3 * t);
    s.vy = 0.9 * std::sin(2.0 * t) - 0.2;
    s.wz = 2.0 - 2.5 * t;
    traj.append(s);
  }
  Loopback loop(robot);
  CommandStreamerParams p;
  p.odometry_timeout = 0.0;  // open loop: values must not depend on state packets
  CommandStreamer streamer(*loop.driver, robot, p);
  streamer.start();
  std::vector<ReceivedVelocity> expected;
  int clamped = 0;
  for (const auto& s : traj.samples()) {
    const BodyVelocity bv = toBodyFrame(s);
    double vx = bv.vx, vy = bv.vy, wz = bv.wz;
    clamped += clampToVelocityLimits(robot, vx, vy, wz) ? 1 : 0;
    expected.push_back({0.0, vx * robot.driver_signs.vx + 0.0, vy * robot.driver_signs.vy + 0.0,
                        wz * robot.driver_signs.wz + 0.0});
    holdSetpoint(streamer, bv, 0.08);  // four periods each
  }
  streamer.stop();
  loop.shutdown();
  EXPECT_GE(clamped, 5);
  const auto received = test::velocityTriples(loop.peer->events());
  // Every received command is zero (before the first setpoint, at the end) or exactly one of the
  // expected commands; the non-zero ones come in the trajectory's order, each at least twice.
  std::size_t next = 0;
  std::vector<int> seen(expected.size(), 0);
  for (const auto& r : received) {
    if (isZero(r)) continue;
    while (next < expected.size() &&
           !(expected[next].vx == r.vx && expected[next].vy == r.vy && expected[next].wz == r.wz))
      ++next;
    ASSERT_LT(next, expected.size()) << "unexpected command " << r.vx << ", " << r.vy << ", " << r.wz;
    ++seen[next];
  }
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_GE(seen[i], 2) << "sample " << i;
  const CommandStreamerStats s = streamer.stats();
  EXPECT_GT(s.clamped_cycles, 10u);
  EXPECT_EQ(s.setpoint_watchdog_trips, 0u);
}

TEST(CommandStreamer, MatchingSignTablesMoveTheRobotAsPlanned) {
  RobotModel robot = lite3();
  robot.driver_signs = {-1, -1, 1};
  SimPeerParams native;
  native.native_signs = robot.driver_signs;  // a robot whose native x and y point backwards and right
  Loopback loop(robot, native);
  CommandStreamer streamer(*loop.driver, robot);
  streamer.start();
  holdSetpoint(streamer, {0.3, 0.2, -0.4}, 1.2);  // > 5 time constants of the body's lag
  const Odometry o = loop.peer->odometry();
  streamer.stop();
  loop.shutdown();
  EXPECT_NEAR(o.vx_body, 0.3, 0.01);
  EXPECT_NEAR(o.vy_body, 0.2, 0.01);
  EXPECT_NEAR(o.yaw_rate, -0.4, 0.01);
  const auto received = test::velocityTriples(loop.peer->events());
  ASSERT_FALSE(received.empty());
  EXPECT_EQ(received[received.size() / 2].vx, -0.3);  // on the wire: the robot's own convention
  EXPECT_EQ(received[received.size() / 2].vy, -0.2);
}

TEST(CommandStreamer, StaleSetpointBecomesZeroWithinTheTimeoutPlusOnePeriod) {
  Loopback loop(lite3());
  CommandStreamerParams p;  // 50 Hz, 200 ms
  CommandStreamer streamer(*loop.driver, lite3(), p);
  streamer.start();
  holdSetpoint(streamer, {0.3, 0.1, 0.2}, 0.3);
  ASSERT_TRUE(streamer.setSetpoint({0.4, 0.0, 0.0}));  // the last one the "planner" ever sends
  const double t_last = monotonicSeconds();
  sleepSeconds(0.6);
  streamer.stop();
  loop.shutdown();
  const auto received = test::velocityTriples(loop.peer->events());
  double first_zero = -1.0, last_nonzero = -1.0;
  for (const auto& r : received) {
    if (r.t < t_last) continue;
    if (isZero(r) && first_zero < 0.0) first_zero = r.t;
    if (!isZero(r) && first_zero < 0.0) last_nonzero = r.t;
  }
  ASSERT_GT(first_zero, 0.0);
  ASSERT_GT(last_nonzero, 0.0);
  const double latency = first_zero - t_last;
  std::printf("[ watchdog ] setpoint age at the first zero command: %.1f ms (timeout 200 ms, period 20 ms)\n",
              latency * 1e3);
  EXPECT_LE(latency, 0.2 + 0.02 + 0.04);  // timeout + one period + scheduling slack
  EXPECT_GE(last_nonzero - t_last, 0.2 - 0.02 - 0.005);  // and not much earlier either
  for (const auto& r : received) {
    if (r.t > first_zero) {
      EXPECT_TRUE(isZero(r));
    }
  }
  EXPECT_EQ(streamer.stats().setpoint_watchdog_trips, 1u);
}

TEST(CommandStreamer, StopSendsZerosThenManualModeAndTheRobotStops) {
  Loopback loop(lite3());
  CommandStreamer streamer(*loop.driver, lite3());
  streamer.start();
  holdSetpoint(streamer, {0.5, 0.0, 0.0}, 0.5);
  ASSERT_TRUE(loop.peer->autonomous());
  double vx, vy, wz;
  loop.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.5);
  streamer.stop();
  EXPECT_FALSE(streamer.running());
  ASSERT_TRUE(test::waitFor([&] { return !loop.peer->autonomous(); }, 1.0));
  loop.peer->currentCommand(vx, vy, wz);
  EXPECT_EQ(vx, 0.0);
  loop.shutdown();
  expectSafeEnding(loop.peer->events(), 3);
  EXPECT_TRUE(loop.peer->timeouts().empty());  // a clean stop, not a robot-side timeout
  streamer.stop();                              // idempotent
}

TEST(CommandStreamer, SigintStopsTheStreamSafely) {
  SignalStop::reset();
  SignalStop::install();
  Loopback loop(lite3());
  CommandStreamerParams p;
  p.stop_flag = &SignalStop::flag();
  CommandStreamer streamer(*loop.driver, lite3(), p);
  streamer.start();
  holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.3);
  std::raise(SIGINT);
  EXPECT_TRUE(SignalStop::requested());
  EXPECT_EQ(SignalStop::signalNumber(), SIGINT);
  ASSERT_TRUE(test::waitFor([&] { return !streamer.running(); }, 1.0));
  ASSERT_TRUE(test::waitFor([&] { return !loop.peer->autonomous(); }, 1.0));
  streamer.stop();
  loop.shutdown();
  expectSafeEnding(loop.peer->events(), 3);
  SignalStop::reset();
  SignalStop::uninstall();
}

TEST(CommandStreamer, MissingOdometryZeroesTheCommandUnlessOpenLoop) {
  Loopback loop(lite3());
  CommandStreamerParams p;
  p.odometry_timeout = 0.15;
  CommandStreamer streamer(*loop.driver, lite3(), p);
  streamer.start();
  holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.4);
  loop.peer->setStateSending(false);
  const double t_mute = monotonicSeconds();
  holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.5);
  loop.peer->setStateSending(true);
  holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.4);
  streamer.stop();
  const auto received = test::velocityTriples(loop.peer->events());
  double first_zero = -1.0, resumed = -1.0;
  for (const auto& r : received) {
    if (r.t < t_mute) continue;
    if (isZero(r) && first_zero < 0.0) first_zero = r.t;
    if (!isZero(r) && first_zero > 0.0 && resumed < 0.0) resumed = r.t;
  }
  ASSERT_GT(first_zero, 0.0);
  ASSERT_GT(resumed, first_zero);
  std::printf("[ watchdog ] first zero %.1f ms after odometry stopped (timeout 150 ms)\n", (first_zero - t_mute) * 1e3);
  EXPECT_LE(first_zero - t_mute, 0.15 + 0.02 + 0.02 + 0.04);  // timeout + state period + stream period + slack
  EXPECT_EQ(streamer.stats().odometry_watchdog_trips, 1u);

  // Open loop: the same silence does not matter.
  loop.peer->setStateSending(false);
  CommandStreamerParams open = p;
  open.odometry_timeout = 0.0;
  open.enter_autonomous_on_start = false;
  CommandStreamer blind(*loop.driver, lite3(), open);
  blind.start();
  const double t0 = monotonicSeconds();
  holdSetpoint(blind, {0.2, 0.0, 0.0}, 0.4);
  blind.stop();
  loop.shutdown();
  int nonzero = 0;
  for (const auto& r : test::velocityTriples(loop.peer->events()))
    if (r.t > t0 && r.vx == 0.2) ++nonzero;
  EXPECT_GE(nonzero, 15);
  EXPECT_EQ(blind.stats().odometry_watchdog_trips, 0u);
}

TEST(CommandStreamer, NoOdometryYetMeansZero) {
  Loopback loop(lite3(), {}, /*state_on=*/false);
  CommandStreamer streamer(*loop.driver, lite3());
  streamer.start();
  holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.3);
  streamer.stop();
  loop.shutdown();
  const auto received = test::velocityTriples(loop.peer->events());
  ASSERT_GE(received.size(), 10u);
  for (const auto& r : received) EXPECT_TRUE(isZero(r));
  EXPECT_EQ(streamer.stats().zero_cycles, streamer.stats().cycles);
}

TEST(CommandStreamer, GarbageOnTheStatePortChangesNothingAndIsCounted) {
  Loopback loop(lite3());
  CommandStreamer streamer(*loop.driver, lite3());
  streamer.start();
  holdSetpoint(streamer, {0.2, 0.0, 0.0}, 0.3);
  loop.peer->setStateSending(false);
  sleepSeconds(0.1);  // let the last real state packet arrive
  Odometry before;
  ASSERT_TRUE(streamer.latestOdometry(before));
  const std::uint64_t count_before = streamer.odometryCount();
  const DriverStats stats_before = streamer.stats().driver;

  const Ipv4Endpoint port = loop.driver->localEndpoint();
  UdpSocket same_host(Ipv4Endpoint::loopback(0));              // the robot's address, another socket
  UdpSocket other_host(Ipv4Endpoint::parse("127.0.0.2:0"));    // another address
  std::mt19937_64 rng(1234);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 400);
  Odometry fake;
  fake.x = 42.0;
  fake.yaw = 1.0;
  std::uint8_t valid[kStatePacketSize];
  encodeState(fake, valid);
  int rejected = 0, foreign = 0;
  for (int k = 0; k < 60; ++k) {  // random bytes of random sizes
    std::vector<std::uint8_t> b(static_cast<std::size_t>(len(rng)) + 1);
    for (auto& x : b) x = static_cast<std::uint8_t>(byte(rng));
    if (k % 3 == 0 && b.size() >= 12) putInt32LE(b.data(), kRobotState);  // plausible header, wrong rest
    ASSERT_TRUE(same_host.sendTo(port, b.data(), b.size() - 1));
    ++rejected;
  }
  for (std::size_t field = 0; field < kStateDoubles; ++field) {  // NaN / inf payloads
    std::uint8_t b[kStatePacketSize];
    std::memcpy(b, valid, sizeof b);
    putDoubleLE(b + kStateHeaderSize + 8 * field, field % 2 ? std::nan("") : -INFINITY);
    ASSERT_TRUE(same_host.sendTo(port, b, sizeof b));
    ++rejected;
  }
  for (std::size_t n : {0, 1, 11, 12, 163, 165, 1000}) {  // wrong sizes around the real one
    std::vector<std::uint8_t> b(n + 1, 0);
    std::memcpy(b.data(), valid, std::min(n, sizeof valid));
    ASSERT_TRUE(same_host.sendTo(port, b.data(), n));
    ++rejected;
  }
  for (int k = 0; k < 10; ++k) {  // perfectly valid packets from the wrong address
    ASSERT_TRUE(other_host.sendTo(port, valid, sizeof valid));
    ++foreign;
  }
  ASSERT_TRUE(test::waitFor(
      [&] {
        const DriverStats s = streamer.stats().driver;
        return s.inbound_rejected - stats_before.inbound_rejected >= static_cast<std::uint64_t>(rejected) &&
               s.inbound_foreign - stats_before.inbound_foreign >= static_cast<std::uint64_t>(foreign);
      },
      2.0));
  sleepSeconds(0.05);
  Odometry after;
  ASSERT_TRUE(streamer.latestOdometry(after));
  EXPECT_EQ(std::memcmp(&before, &after, sizeof before), 0);
  EXPECT_EQ(streamer.odometryCount(), count_before);
  const DriverStats s = streamer.stats().driver;
  EXPECT_EQ(s.inbound_rejected - stats_before.inbound_rejected, static_cast<std::uint64_t>(rejected));
  EXPECT_EQ(s.inbound_foreign - stats_before.inbound_foreign, static_cast<std::uint64_t>(foreign));
  EXPECT_EQ(loop.driver->rejects().count(PacketError::kNonFinite), kStateDoubles);
  std::printf("[ garbage  ] rejected %d from the robot's address (%llu wrong size, %llu unknown code, %llu NaN/inf), "
              "%d foreign dropped\n",
              rejected, static_cast<unsigned long long>(loop.driver->rejects().count(PacketError::kWrongSize)),
              static_cast<unsigned long long>(loop.driver->rejects().count(PacketError::kUnknownCode)),
              static_cast<unsigned long long>(loop.driver->rejects().count(PacketError::kNonFinite)), foreign);
  streamer.stop();
  loop.shutdown();
}

TEST(CommandStreamer, RejectsNonFiniteSetpointsAndBadParameters) {
  Loopback loop(lite3());
  CommandStreamer streamer(*loop.driver, lite3());
  EXPECT_FALSE(streamer.setSetpoint({std::nan(""), 0.0, 0.0}));
  EXPECT_FALSE(streamer.setSetpoint({0.0, INFINITY, 0.0}));
  EXPECT_TRUE(streamer.setSetpoint({0.1, 0.0, 0.0}));
  EXPECT_EQ(streamer.stats().rejected_setpoints, 2u);
  for (auto mutate : std::vector<void (*)(CommandStreamerParams&)>{
           [](CommandStreamerParams& p) { p.rate_hz = 0.0; }, [](CommandStreamerParams& p) { p.rate_hz = NAN; },
           [](CommandStreamerParams& p) { p.heartbeat_hz = -1.0; },
           [](CommandStreamerParams& p) { p.setpoint_timeout = 0.0; },
           [](CommandStreamerParams& p) { p.odometry_timeout = INFINITY; },
           [](CommandStreamerParams& p) { p.exit_zero_commands = 0; }}) {
    CommandStreamerParams p;
    mutate(p);
    EXPECT_THROW(CommandStreamer(*loop.driver, lite3(), p), std::invalid_argument);
  }
}

// A motion host that restarted (or an operator's remote, if it silenced the state) is in manual mode
// when its state comes back: with reenter_autonomous_repeats the streamer switches it back after the
// odometry watchdog tripped; without, it leaves the mode alone.
TEST(CommandStreamer, ReentersAutonomousModeOnlyWhenOdometryReturnsAfterATrip) {
  for (const int repeats : {0, 3}) {
    Loopback loop(lite3());
    CommandStreamerParams p;
    p.odometry_timeout = 0.15;
    p.reenter_autonomous_repeats = repeats;
    CommandStreamer streamer(*loop.driver, lite3(), p);
    streamer.start();
    holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.3);
    ASSERT_TRUE(loop.peer->autonomous());
    // Manual mode while the state flows (an operator): never overridden.
    UdpSocket remote(Ipv4Endpoint::loopback(0));
    std::uint8_t manual[kSimpleCommandSize];
    encodeSimpleCommand(kManualMode, 0, manual);
    ASSERT_TRUE(remote.sendTo(loop.peer->localEndpoint(), manual, sizeof manual));
    holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.3);
    EXPECT_FALSE(loop.peer->autonomous()) << "repeats " << repeats;
    EXPECT_EQ(streamer.stats().autonomous_reentries, 0u);
    // The state stops for longer than the odometry timeout and comes back (a restart): re-entered.
    loop.peer->setStateSending(false);
    holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.4);
    loop.peer->setStateSending(true);
    holdSetpoint(streamer, {0.3, 0.0, 0.0}, 0.4);
    EXPECT_EQ(loop.peer->autonomous(), repeats > 0) << "repeats " << repeats;
    EXPECT_EQ(streamer.stats().autonomous_reentries, repeats > 0 ? 1u : 0u);
    EXPECT_EQ(streamer.stats().odometry_watchdog_trips, 1u);
    streamer.stop();
    loop.shutdown();
    int switches = 0;
    for (const auto& e : loop.peer->events()) switches += e.code == kAutonomousMode;
    EXPECT_EQ(switches, 1 + repeats);  // start(), then the repeats
  }
}
