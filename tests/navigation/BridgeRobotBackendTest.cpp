// The navigation loop driving a simulated DeepRobotics motion host over UDP on loopback through the
// driver bridge (CommandStreamer), in real time, with stand-in planners; and the same over a link
// that loses 30 % of the datagrams each way (issue 9), with the TEB local planner.

#include "kinonav/navigation/BridgeRobotBackend.h"

#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/common/InputError.h"
#include "kinonav/navigation/Simulation.h"
#include "kinonav/navigation/TebLocalPlanner.h"

#include "StandInPlanners.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <thread>

using namespace kinonav;
using namespace kinonav::test;

TEST(BridgeRobotBackend, ParsesEndpointsStrictly) {
  EXPECT_EQ(BridgeRobotBackend::parseEndpoint("127.0.0.1:43893", "--bridge").port, 43893);
  EXPECT_THROW(BridgeRobotBackend::parseEndpoint("localhost:43893", "--bridge"), InputError);
  EXPECT_THROW(BridgeRobotBackend::parseEndpoint("127.0.0.1:0", "--bridge"), InputError);
  EXPECT_THROW(BridgeRobotBackend::parseEndpoint("127.0.0.1", "--bridge"), InputError);
}

TEST(BridgeRobotBackend, NoRobotIsAClearError) {
  BridgeRobotBackendParams p;
  p.local = bridge::Ipv4Endpoint::loopback(0);
  p.connect_timeout = 0.3;
  BridgeRobotBackend backend(testRobot(), bridge::Ipv4Endpoint::loopback(9), PlanarPose{}, p);
  try {
    backend.waitForOdometry();
    FAIL() << "no robot, yet odometry";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:9"), std::string::npos) << e.what();
  }
}

TEST(BridgeRobotBackend, LoopDrivesSimulatedRobotOverUdp) {
  const RobotModel robot = testRobot();
  bridge::SimPeerParams peerParams;
  peerParams.listen = bridge::Ipv4Endpoint::loopback(0);
  peerParams.state_to = bridge::Ipv4Endpoint::loopback(9);  // replaced below, once the bridge is bound
  bridge::DeepRoboticsSimPeer peer(robot, peerParams);

  BridgeRobotBackendParams bp;
  bp.local = bridge::Ipv4Endpoint::loopback(0);
  // The map pose of the robot at its first report: odometry starts at (0, 0, 0) in the peer.
  const PlanarPose mapStart{1.0, 1.0, 0.5};
  BridgeRobotBackend backend(robot, peer.localEndpoint(), mapStart, bp);
  peer.setStateDestination(backend.localEndpoint());
  std::atomic<bool> stop{false};
  std::thread peerThread([&] { peer.run(stop); });
  backend.waitForOdometry();
  const Odometry first = backend.odometry();
  EXPECT_NEAR(first.x, 1.0, 1e-9);
  EXPECT_NEAR(first.yaw, 0.5, 1e-9);

  OccupancyGrid known(100, 80, 0.05);
  SimWorld world(known);
  LidarParams lp;
  lp.beams = 90;
  LidarSensor lidar(lp);
  CostmapUpdater updater(known, robot);
  const NavigationGoal goal{1.0 + 1.5 * std::cos(0.5), 1.0 + 1.5 * std::sin(0.5), 0.5, 0.0};
  Navigator navigator(robot, NavigatorParams{}, LocalPlannerSettings{}, GlobalPlannerSettings{},
                      std::make_unique<StraightLinePlanner>(), std::make_unique<CopyBand>(), {goal});
  SimulationSettings settings;
  settings.time_limit = 15.0;
  settings.frame_period = 0.0;
  Simulation sim(world, robot, lidar, updater, navigator, backend, settings);
  const SimulationReport r = sim.run();
  stop = true;
  peerThread.join();

  EXPECT_TRUE(r.success) << r.error;
  EXPECT_EQ(r.collisions, 0u);
  const TrajectorySample& end = r.executed.back();
  EXPECT_NEAR(end.x, goal.x, 0.2);
  EXPECT_NEAR(end.y, goal.y, 0.2);
  // In the robot's own odometry frame it walked 1.5 m straight ahead.
  const Odometry o = peer.odometry();
  EXPECT_NEAR(o.x, 1.5, 0.2);
  EXPECT_NEAR(o.y, 0.0, 0.2);
  EXPECT_GT(backend.streamer().stats().cycles, 50u);
  EXPECT_GT(peer.stats().commands, 100u);
}

namespace {
/// A UDP relay between the bridge and the robot that drops each datagram with probability \p loss
/// (seeded), both ways. The bridge sends its commands to bridgeSide() and receives the robot's state
/// from it (same address as the robot: the driver's source filter accepts it); the robot sends its
/// state to robotSide().
class LossyLink {
public:
  LossyLink(const bridge::Ipv4Endpoint& robot, double loss, unsigned seed)
      : bridgeSide_(bridge::Ipv4Endpoint::loopback(0)),
        robotSide_(bridge::Ipv4Endpoint::loopback(0)),
        robot_(robot),
        loss_(loss),
        rng_(seed) {}
  bridge::Ipv4Endpoint bridgeSide() const { return bridgeSide_.localEndpoint(); }
  bridge::Ipv4Endpoint robotSide() const { return robotSide_.localEndpoint(); }
  void setBridge(const bridge::Ipv4Endpoint& bridge) { bridge_ = bridge; }

  void run(const std::atomic<bool>& stop) {
    std::uint8_t buffer[2048];
    while (!stop) {
      bool any = false;
      long n;
      while ((n = bridgeSide_.receive(buffer, sizeof buffer)) >= 0) {
        any = true;
        forward(robotSide_, robot_, buffer, static_cast<std::size_t>(n), commandsIn, commandsDropped);
      }
      while ((n = robotSide_.receive(buffer, sizeof buffer)) >= 0) {
        any = true;
        forward(bridgeSide_, bridge_, buffer, static_cast<std::size_t>(n), statesIn, statesDropped);
      }
      if (!any) bridgeSide_.waitReadable(500000);  // 0.5 ms: the robot side is polled as often
    }
  }

  std::atomic<std::uint64_t> commandsIn{0}, commandsDropped{0}, statesIn{0}, statesDropped{0};

private:
  void forward(bridge::UdpSocket& out, const bridge::Ipv4Endpoint& to, const std::uint8_t* data, std::size_t size,
               std::atomic<std::uint64_t>& in, std::atomic<std::uint64_t>& dropped) {
    ++in;
    if (std::uniform_real_distribution<double>(0.0, 1.0)(rng_) < loss_) {
      ++dropped;
      return;
    }
    out.sendTo(to, data, size);
  }

  bridge::UdpSocket bridgeSide_, robotSide_;
  bridge::Ipv4Endpoint robot_, bridge_;
  double loss_;
  std::mt19937 rng_;
};
}  // namespace

TEST(BridgeRobotBackend, ThirtyPercentPacketLossStillReachesTheGoalOrStopsSafely) {
  const RobotModel robot = testRobot();
  bridge::SimPeerParams peerParams;
  peerParams.listen = bridge::Ipv4Endpoint::loopback(0);
  peerParams.state_to = bridge::Ipv4Endpoint::loopback(9);  // replaced below
  bridge::DeepRoboticsSimPeer peer(robot, peerParams);
  // Seed 11 drops the link's first command datagram, the streamer's one autonomous-mode switch:
  // without the backend's repeats the robot stays in manual mode and never moves.
  LossyLink link(peer.localEndpoint(), 0.3, 11);

  BridgeRobotBackendParams bp;
  bp.local = bridge::Ipv4Endpoint::loopback(0);
  const PlanarPose mapStart{1.0, 2.0, 0.0};
  BridgeRobotBackend backend(robot, link.bridgeSide(), mapStart, bp);
  link.setBridge(backend.localEndpoint());
  peer.setStateDestination(link.robotSide());
  std::atomic<bool> stop{false};
  std::thread peerThread([&] { peer.run(stop); });
  std::thread linkThread([&] { link.run(stop); });
  backend.waitForOdometry();

  // A wall beside the route (the band must keep its distance), 2.5 m to go, the real TEB.
  OccupancyGrid known(100, 80, 0.05);
  for (int cx = 20; cx < 80; ++cx) known.set(cx, 55, CellState::Occupied);  // y = 2.75 m
  SimWorld world(known);
  LidarParams lp;
  lp.beams = 90;
  LidarSensor lidar(lp);
  CostmapUpdater updater(known, robot);
  const NavigationGoal goal{3.5, 2.0, 0.0, 0.0};
  Navigator navigator(robot, NavigatorParams{}, LocalPlannerSettings{}, GlobalPlannerSettings{},
                      std::make_unique<StraightLinePlanner>(), std::make_unique<TebLocalPlanner>(robot, TebConfig{}),
                      {goal});
  SimulationSettings settings;
  settings.time_limit = 20.0;
  settings.frame_period = 0.0;
  Simulation sim(world, robot, lidar, updater, navigator, backend, settings);
  const SimulationReport r = sim.run();
  stop = true;
  peerThread.join();
  linkThread.join();

  // The link really lost about 30 % each way.
  ASSERT_GT(link.commandsIn.load(), 200u);
  ASSERT_GT(link.statesIn.load(), 200u);
  const double commandLoss = double(link.commandsDropped) / double(link.commandsIn);
  const double stateLoss = double(link.statesDropped) / double(link.statesIn);
  EXPECT_NEAR(commandLoss, 0.3, 0.08);
  EXPECT_NEAR(stateLoss, 0.3, 0.08);
  // Never a collision; either the goal, or at rest (the watchdogs zeroed the commands).
  EXPECT_EQ(r.collisions, 0u);
  // With 50 Hz streams and the robot's 0.25 s command timeout a 30 % loss still gets it there: the
  // goal is required, and either way the robot ends at rest.
  EXPECT_TRUE(r.success) << r.error;
  const TrajectorySample& end = r.executed.back();
  EXPECT_NEAR(end.x, goal.x, 0.2);
  EXPECT_NEAR(end.y, goal.y, 0.2);
  EXPECT_LT(std::hypot(end.vx, end.vy), 0.06);
  // What the robot itself reports: it walked the 2.5 m (its odometry starts at its own origin).
  EXPECT_NEAR(peer.odometry().x, 2.5, 0.2);
  EXPECT_NEAR(peer.odometry().y, 0.0, 0.2);
  EXPECT_TRUE(peer.autonomous());
}
