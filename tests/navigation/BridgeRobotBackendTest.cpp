// The navigation loop driving a simulated DeepRobotics motion host over UDP on loopback through the
// driver bridge (CommandStreamer), in real time, with stand-in planners. The same through a faulty
// link (loss, delay, reordering, duplication, an outage, a restart) is in BridgeFaultTest.cpp.

#include "kinonav/navigation/BridgeRobotBackend.h"

#include "kinonav/bridge/DeepRoboticsSimPeer.h"
#include "kinonav/common/InputError.h"
#include "kinonav/navigation/Simulation.h"
#include "kinonav/navigation/TebLocalPlanner.h"

#include "NavigationLoop.h"
#include "StandInPlanners.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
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
  LidarParams lp;
  lp.beams = 90;
  const NavigationGoal goal{1.0 + 1.5 * std::cos(0.5), 1.0 + 1.5 * std::sin(0.5), 0.5, 0.0};
  NavigationLoop loop(robot, known, SimWorld(known), std::make_unique<StraightLinePlanner>(), std::make_unique<CopyBand>(),
                      {goal}, NavigatorParams{}, lp);
  loop.settings.time_limit = 15.0;
  loop.settings.frame_period = 0.0;
  const SimulationReport r = loop.run(backend);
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
