// The closed loop through the real bridge under network faults (issue 18): the Navigator with the
// TEB local planner drives a simulated DeepRobotics motion host over UDP on loopback, through a
// FaultyLink between the bridge and the robot, in real time. Each fault: the robot arrives without
// a collision; on an outage the robot's own watchdog zeroes its command within its timeout plus
// one period (read from the robot's side) and the navigator resumes; a restarted motion host
// (manual mode on boot) is switched back to autonomous mode when its state returns; duplicated
// and reordered state packets are dropped by the bridge (their stamps are not newer).

#include "kinonav/navigation/BridgeRobotBackend.h"

#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/bridge/FaultyLink.h"
#include "kinonav/bridge/MonotonicClock.h"
#include "kinonav/navigation/Simulation.h"
#include "kinonav/navigation/TebLocalPlanner.h"

#include "NavigationLoop.h"
#include "StandInPlanners.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <memory>
#include <thread>
#include <vector>

using namespace kinonav;
using namespace kinonav::test;

namespace {

constexpr double kPeerTimeout = 0.25;      // the robot's command timeout [s] (SimPeerParams default)
constexpr double kPeerPeriod = 0.02;       // its state period [s] (50 Hz): how often it checks
constexpr double kTriggerDistance = 0.8;   // [m] walked when an outage or a restart begins
constexpr double kOutage = 2.0;            // [s]
constexpr double kRestartDownTime = 1.0;   // [s] the motion host is gone (longer than the 0.5 s odometry timeout)
// The robot checks its timeout at least once a state period, so it stops within timeout + one
// period of wall time unless its thread wakes late; sanitizer builds on a loaded 2-core machine
// wake it up to several milliseconds late, so they get a second period.
#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
constexpr double kStopBound = kPeerTimeout + 2 * kPeerPeriod;
#else
constexpr double kStopBound = kPeerTimeout + kPeerPeriod;
#endif

struct FaultCase {
  bridge::LinkFaults to_robot, to_bridge;
  bool outage = false;
  bool restart = false;
  std::uint64_t seed = 1;
};

struct FaultRun {
  SimulationReport report;
  bridge::LinkDirectionStats to_robot, to_bridge;
  bridge::CommandStreamerStats streamer;
  std::vector<bridge::SimPeerEvent> events;     // every peer's, in order
  std::vector<bridge::SimPeerTimeout> timeouts;
  double fault_begin = 0.0, fault_end = 0.0;    // CLOCK_MONOTONIC [s]; 0 = no timed fault
  /// (time, |commanded velocity|) of the robot, sampled during the outage.
  std::vector<std::pair<double, double>> command_samples;
  double walked_x = 0.0, walked_y = 0.0;        // final pose in the robot's own odometry
  double x_at_fault_end = 0.0;                  // the robot's odometry x when the fault ended
  bool autonomous_at_end = false;
};

bridge::SimPeerParams peerParams(const bridge::Ipv4Endpoint& listen, const bridge::Ipv4Endpoint& stateTo) {
  bridge::SimPeerParams p;
  p.listen = listen;
  p.state_to = stateTo;
  p.command_timeout = kPeerTimeout;
  p.state_rate_hz = 1.0 / kPeerPeriod;
  return p;
}

FaultRun runThroughFaults(const FaultCase& fc) {
  const RobotModel robot = testRobot();
  FaultRun out;
  // The link's robot side must exist before the peer (its state goes there), the peer before the
  // link knows where commands go: bind the peer first to a placeholder destination.
  auto peer = std::make_unique<bridge::DeepRoboticsSimPeer>(
      robot, peerParams(bridge::Ipv4Endpoint::loopback(0), bridge::Ipv4Endpoint::loopback(9)));
  const bridge::Ipv4Endpoint peerEndpoint = peer->localEndpoint();
  bridge::FaultyLinkParams lp;
  lp.robot = peerEndpoint;
  lp.to_robot = fc.to_robot;
  lp.to_bridge = fc.to_bridge;
  lp.seed = fc.seed;
  bridge::FaultyLink link(lp);
  peer->setStateDestination(link.robotSide());

  BridgeRobotBackendParams bp;
  bp.local = bridge::Ipv4Endpoint::loopback(0);
  const PlanarPose mapStart{1.0, 2.0, 0.0};
  BridgeRobotBackend backend(robot, link.bridgeSide(), mapStart, bp);

  std::atomic<bool> stopLink{false}, stopPeer{false}, stopControl{false};
  std::thread linkThread([&] { link.run(stopLink); });
  std::thread peerThread([&, p = peer.get()] { p->run(stopPeer); });
  // Keeps a finished peer's logs (its socket closes with it).
  auto harvest = [&](const bridge::DeepRoboticsSimPeer& p) {
    const auto e = p.events();
    out.events.insert(out.events.end(), e.begin(), e.end());
    const auto t = p.timeouts();
    out.timeouts.insert(out.timeouts.end(), t.begin(), t.end());
  };

  // The fault controller: waits until the robot walked kTriggerDistance, then cuts the link or
  // restarts the motion host. Only this thread replaces `peer` while it runs.
  std::thread control([&] {
    if (!fc.outage && !fc.restart) return;
    while (!stopControl && peer->odometry().x < kTriggerDistance)
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    if (stopControl) return;
    if (fc.outage) {
      link.setDown(true);
      while (!link.down()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      out.fault_begin = bridge::monotonicSeconds();
      while (bridge::monotonicSeconds() < out.fault_begin + kOutage) {
        double vx, vy, wz;
        peer->currentCommand(vx, vy, wz);
        out.command_samples.push_back({bridge::monotonicSeconds(), std::abs(vx) + std::abs(vy) + std::abs(wz)});
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
      }
      link.setDown(false);
      out.fault_end = bridge::monotonicSeconds();
      out.x_at_fault_end = peer->odometry().x;
    } else {
      stopPeer = true;
      peerThread.join();
      out.fault_begin = bridge::monotonicSeconds();
      const Odometry o = peer->odometry();
      harvest(*peer);
      peer.reset();  // frees the port
      std::this_thread::sleep_for(std::chrono::duration<double>(kRestartDownTime));
      // The body stands where the old process left it; the new one boots in manual mode.
      bridge::SimPeerParams p = peerParams(peerEndpoint, link.robotSide());
      p.start = PlanarPose{o.x, o.y, o.yaw};
      peer = std::make_unique<bridge::DeepRoboticsSimPeer>(robot, p);
      stopPeer = false;
      peerThread = std::thread([&, p = peer.get()] { p->run(stopPeer); });
      out.fault_end = bridge::monotonicSeconds();
    }
  });

  backend.waitForOdometry();
  // A wall beside the route, 2 m to go.
  OccupancyGrid known(100, 80, 0.05);
  for (int cx = 20; cx < 80; ++cx) known.set(cx, 55, CellState::Occupied);  // y = 2.75 m
  LidarParams lidarParams;
  lidarParams.beams = 90;
  const NavigationGoal goal{3.0, 2.0, 0.0, 0.0};
  NavigationLoop loop(robot, known, SimWorld(known), std::make_unique<StraightLinePlanner>(),
                      std::make_unique<TebLocalPlanner>(robot, TebConfig{}), {goal}, NavigatorParams{}, lidarParams);
  loop.settings.time_limit = 25.0;
  loop.settings.frame_period = 0.0;
  out.report = loop.run(backend);
  stopControl = true;
  control.join();
  // Link first, so that the link's counts and the bridge's are of the same datagrams; then let
  // the streamer drain what the link delivered.
  stopLink = true;
  linkThread.join();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  out.streamer = backend.streamer().stats();
  stopPeer = true;
  peerThread.join();

  harvest(*peer);
  const Odometry end = peer->odometry();
  out.walked_x = end.x;
  out.walked_y = end.y;
  out.autonomous_at_end = peer->autonomous();
  out.to_robot = link.toRobotStats();
  out.to_bridge = link.toBridgeStats();
  std::printf("[ faults   ] arrived %d, collisions %zu, time %.2f s, min clearance %.3f m, robot timeouts %zu, "
              "odometry trips %llu, autonomous re-entries %llu, stale state dropped %llu, zero cycles %llu of %llu\n"
              "[ faults   ] %s",
              out.report.arrived ? 1 : 0, out.report.collisions, out.report.total_time_s, out.report.min_clearance_m,
              out.timeouts.size(), static_cast<unsigned long long>(out.streamer.odometry_watchdog_trips),
              static_cast<unsigned long long>(out.streamer.autonomous_reentries),
              static_cast<unsigned long long>(out.streamer.driver.inbound_stale),
              static_cast<unsigned long long>(out.streamer.zero_cycles),
              static_cast<unsigned long long>(out.streamer.cycles), link.summary().c_str());
  return out;
}

/// What every fault must keep: arrival at the goal, no collision, the robot at rest at the end,
/// and the robot's own odometry agreeing (it walked the 2 m along its x axis).
void expectArrivedSafely(const FaultRun& r) {
  EXPECT_EQ(r.report.collisions, 0u);
  EXPECT_TRUE(r.report.arrived) << r.report.error;
  EXPECT_TRUE(r.report.success) << r.report.error;
  ASSERT_FALSE(r.report.executed.empty());
  const TrajectorySample& end = r.report.executed.back();
  EXPECT_NEAR(end.x, 3.0, 0.2);
  EXPECT_NEAR(end.y, 2.0, 0.2);
  EXPECT_LT(std::hypot(end.vx, end.vy), 0.06);
  EXPECT_NEAR(r.walked_x, 2.0, 0.2);
  EXPECT_NEAR(r.walked_y, 0.0, 0.2);
  EXPECT_TRUE(r.autonomous_at_end);
}

/// The fraction part / whole of \p whole Bernoulli(p) draws is within four standard deviations of p.
void expectFraction(std::uint64_t part, std::uint64_t whole, double p) {
  ASSERT_GT(whole, 0u);
  const double sd = std::sqrt(p * (1.0 - p) / double(whole));
  EXPECT_NEAR(double(part) / double(whole), p, 4.0 * sd) << part << " of " << whole;
}

}  // namespace

TEST(BridgeFaults, TenPercentLossBothWays) {
  FaultCase fc;
  fc.to_robot.loss = fc.to_bridge.loss = 0.1;
  fc.seed = 3;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  expectFraction(r.to_robot.lost, r.to_robot.received, 0.1);
  expectFraction(r.to_bridge.lost, r.to_bridge.received, 0.1);
}

TEST(BridgeFaults, ThirtyPercentLossBothWays) {
  // Seed 10's first draw (0.033) loses the very first command datagram, the streamer's one
  // autonomous-mode switch: the backend's repeats at connection must make up for it.
  FaultCase fc;
  fc.to_robot.loss = fc.to_bridge.loss = 0.3;
  fc.seed = 10;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  EXPECT_GT(r.to_robot.received, 200u);
  expectFraction(r.to_robot.lost, r.to_robot.received, 0.3);
  expectFraction(r.to_bridge.lost, r.to_bridge.received, 0.3);
}

TEST(BridgeFaults, DelayTwentyToHundredMillisecondsWithJitterBothWays) {
  // Up to 200 ms round trip; 80 ms of jitter over 20 ms periods reorders datagrams both ways.
  FaultCase fc;
  fc.to_robot.delay_min = fc.to_bridge.delay_min = 0.02;
  fc.to_robot.delay_max = fc.to_bridge.delay_max = 0.1;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  EXPECT_GE(r.to_robot.max_delay, 0.08);
  EXPECT_GT(r.to_bridge.overtaken, 20u);
  // Every overtaken state packet is older than one already delivered: the bridge dropped it.
  EXPECT_EQ(r.streamer.driver.inbound_stale, r.to_bridge.overtaken);
}

TEST(BridgeFaults, ReorderedDatagramsBothWays) {
  // One datagram in five held back by 60 ms: three state packets and nine command datagrams
  // overtake it.
  FaultCase fc;
  fc.to_robot.reorder = fc.to_bridge.reorder = 0.2;
  fc.to_robot.reorder_delay = fc.to_bridge.reorder_delay = 0.06;
  fc.to_robot.delay_max = fc.to_bridge.delay_max = 0.002;
  fc.seed = 5;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  EXPECT_GT(r.to_bridge.held_back, 20u);
  EXPECT_GE(r.to_bridge.overtaken, r.to_bridge.held_back * 3 / 4);  // all but those a stall absorbed
  EXPECT_EQ(r.streamer.driver.inbound_stale, r.to_bridge.overtaken);
  EXPECT_GT(r.to_robot.overtaken, 50u);
}

TEST(BridgeFaults, DuplicatedDatagramsBothWays) {
  FaultCase fc;
  fc.to_robot.duplicate = fc.to_bridge.duplicate = 0.25;
  fc.to_robot.delay_max = fc.to_bridge.delay_max = 0.005;
  fc.seed = 9;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  expectFraction(r.to_bridge.duplicated, r.to_bridge.received, 0.25);
  // A copy is delivered after the original or after the next packet: never newer than what the
  // bridge has, so every copy (and every original its copy overtook) is dropped as stale, and the
  // odometry delivered is one report per packet the robot sent and the link did not lose.
  EXPECT_GE(r.streamer.driver.inbound_stale + 2, r.to_bridge.duplicated);  // a pair may straddle the end
  EXPECT_EQ(r.streamer.driver.odometry_received + r.streamer.driver.inbound_stale, r.to_bridge.delivered);
}

TEST(BridgeFaults, TwoSecondOutageStopsTheRobotByItsWatchdogAndTheRunResumes) {
  FaultCase fc;
  fc.outage = true;
  const FaultRun r = runThroughFaults(fc);
  expectArrivedSafely(r);
  ASSERT_GT(r.fault_begin, 0.0) << "the robot never walked " << kTriggerDistance << " m";
  ASSERT_GT(r.fault_end, r.fault_begin + kOutage - 0.01);
  EXPECT_GT(r.to_robot.outage_dropped, 250u);  // 2 s of 150 velocity datagrams per second
  EXPECT_GT(r.to_bridge.outage_dropped, 80u);  // and of 50 state packets per second
  // The last velocity command the robot received before the link came back...
  double lastCommand = 0.0;
  for (const auto& e : r.events)
    if (e.t < r.fault_end && (e.code == bridge::deeprobotics::kVelocityX || e.code == bridge::deeprobotics::kVelocityY ||
                              e.code == bridge::deeprobotics::kYawRate))
      lastCommand = std::max(lastCommand, e.t);
  ASSERT_GT(lastCommand, 0.0);
  EXPECT_LT(lastCommand, r.fault_begin + 0.005);  // nothing got through while the link was down
  // ...was followed by the robot's own timeout, within its timeout plus one period.
  const auto stop = std::find_if(r.timeouts.begin(), r.timeouts.end(),
                                 [&](const bridge::SimPeerTimeout& t) { return std::abs(t.last_command - lastCommand) < 1e-6; });
  ASSERT_NE(stop, r.timeouts.end()) << "no robot-side timeout after the last command";
  const double stoppedAfter = stop->stopped_at - stop->last_command;
  std::printf("[ faults   ] robot stopped by its watchdog %.1f ms after the last command (timeout %.0f ms)\n",
              stoppedAfter * 1e3, kPeerTimeout * 1e3);
  EXPECT_GT(stoppedAfter, kPeerTimeout);
  EXPECT_LE(stoppedAfter, kStopBound);
  // The commanded velocity, sampled on the robot: zero from then on until the link returned.
  std::vector<double> sampled;
  for (const auto& [t, v] : r.command_samples)
    if (t > std::max(lastCommand + kStopBound, stop->stopped_at)) {
      sampled.push_back(t);
      EXPECT_EQ(v, 0.0) << "commanded " << v << " at " << t - lastCommand << " s after the last command";
    }
  // The samples (every 5 ms, later under load) cover the rest of the outage without a gap.
  ASSERT_GT(sampled.size(), 20u);
  EXPECT_GT(sampled.back(), r.fault_end - 0.1);
  for (std::size_t i = 1; i < sampled.size(); ++i) EXPECT_LT(sampled[i] - sampled[i - 1], 0.1) << i;
  // The bridge's own odometry watchdog tripped too, and the navigator resumed when the link came
  // back: the robot, stopped about a metre short, walked the rest to the goal (above).
  EXPECT_GE(r.streamer.odometry_watchdog_trips, 1u);
  EXPECT_LT(r.x_at_fault_end, 1.5);
}

TEST(BridgeFaults, MotionHostRestartMidRunIsSwitchedBackToAutonomousMode) {
  FaultCase fc;
  fc.restart = true;
  const FaultRun r = runThroughFaults(fc);
  ASSERT_GT(r.fault_begin, 0.0) << "the robot never walked " << kTriggerDistance << " m";
  expectArrivedSafely(r);
  // The new process booted in manual mode; the bridge saw its odometry return after a trip and
  // switched it back (mode_repeats times), once.
  EXPECT_EQ(r.streamer.autonomous_reentries, 1u);
  EXPECT_GE(r.streamer.odometry_watchdog_trips, 1u);
  int switchesAfterRestart = 0;
  for (const auto& e : r.events)
    if (e.t > r.fault_end && e.code == bridge::deeprobotics::kAutonomousMode) ++switchesAfterRestart;
  EXPECT_EQ(switchesAfterRestart, BridgeRobotBackendParams{}.mode_repeats);
}
