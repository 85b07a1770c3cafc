#include "kinonav/bridge/DeepRoboticsDriver.h"
#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/LittleEndian.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <thread>
#include <cstring>
#include <vector>

using namespace kinonav;
using namespace kinonav::bridge;
using namespace kinonav::bridge::deeprobotics;

namespace {

struct FakeRobot {
  UdpSocket socket{Ipv4Endpoint::loopback(0)};
  std::vector<std::vector<std::uint8_t>> receiveAll(std::size_t expected) {
    std::vector<std::vector<std::uint8_t>> out;
    for (int tries = 0; tries < 200 && out.size() < expected; ++tries) {
      socket.waitReadable(5000000);
      std::uint8_t buf[256];
      long n;
      while ((n = socket.receive(buf, sizeof buf)) >= 0) out.emplace_back(buf, buf + n);
    }
    return out;
  }
};

DeepRoboticsDriverConfig configFor(const FakeRobot& robot) {
  DeepRoboticsDriverConfig c;
  c.robot = robot.socket.localEndpoint();
  c.local = Ipv4Endpoint::loopback(0);
  return c;
}

}  // namespace

TEST(DeepRoboticsDriver, VelocityIsThreePayloadPacketsInOrder) {
  FakeRobot robot;
  DeepRoboticsDriver driver(configFor(robot));
  EXPECT_STREQ(driver.name(), "deeprobotics");
  ASSERT_TRUE(driver.sendVelocity(0.25, -0.125, 0.5));
  const auto packets = robot.receiveAll(3);
  ASSERT_EQ(packets.size(), 3u);
  const std::int32_t codes[3] = {320, 325, 321};
  const double values[3] = {0.25, -0.125, 0.5};
  for (int i = 0; i < 3; ++i) {
    ASSERT_EQ(packets[i].size(), 20u);
    EXPECT_EQ(getInt32LE(packets[i].data()), codes[i]);
    EXPECT_EQ(getInt32LE(packets[i].data() + 4), 8);
    EXPECT_EQ(getInt32LE(packets[i].data() + 8), 1);
    EXPECT_EQ(getDoubleLE(packets[i].data() + 12), values[i]);
  }
  EXPECT_EQ(driver.stats().packets_sent, 3u);
  EXPECT_EQ(driver.stats().send_failures, 0u);
}

TEST(DeepRoboticsDriver, HeartbeatModesAndEmergencyStopAreSimpleCommands) {
  FakeRobot robot;
  DeepRoboticsDriver driver(configFor(robot));
  ASSERT_TRUE(driver.sendHeartbeat());
  ASSERT_TRUE(driver.setMode(DriverMode::kAutonomous));
  ASSERT_TRUE(driver.setMode(DriverMode::kManual));
  ASSERT_TRUE(driver.setMode(DriverMode::kStandToggle));
  ASSERT_TRUE(driver.emergencyStop());
  const auto packets = robot.receiveAll(5);
  ASSERT_EQ(packets.size(), 5u);
  const std::int32_t codes[5] = {0x21040001, 0x21010C03, 0x21010C02, 0x21010202, 0x21020C0E};
  for (int i = 0; i < 5; ++i) {
    ASSERT_EQ(packets[i].size(), 12u);
    EXPECT_EQ(getInt32LE(packets[i].data()), codes[i]) << i;
    EXPECT_EQ(getInt32LE(packets[i].data() + 4), 0);
    EXPECT_EQ(getInt32LE(packets[i].data() + 8), 0);
  }
}

TEST(DeepRoboticsDriver, PollDeliversStateAndCountsEverythingElse) {
  FakeRobot robot;
  DeepRoboticsDriver driver(configFor(robot));
  std::vector<Odometry> got;
  driver.setOdometryCallback([&](const Odometry& o) { got.push_back(o); });
  Odometry o;
  o.x = 1.5;
  o.yaw = -0.25;
  o.vx_body = 0.3;
  std::uint8_t good[kStatePacketSize], bad[kStatePacketSize];
  encodeState(o, good);
  std::memcpy(bad, good, sizeof bad);
  putDoubleLE(bad + 12 + 8 * 10, std::nan(""));  // x = NaN
  const Ipv4Endpoint to = driver.localEndpoint();
  ASSERT_TRUE(robot.socket.sendTo(to, good, sizeof good));
  ASSERT_TRUE(robot.socket.sendTo(to, bad, sizeof bad));
  ASSERT_TRUE(robot.socket.sendTo(to, good, 100));          // truncated
  std::vector<std::uint8_t> huge(3000, 0);
  std::memcpy(huge.data(), good, sizeof good);
  ASSERT_TRUE(robot.socket.sendTo(to, huge.data(), huge.size()));  // longer than the receive buffer
  UdpSocket stranger(Ipv4Endpoint::parse("127.0.0.2:0"));
  ASSERT_TRUE(stranger.sendTo(to, good, sizeof good));      // valid bytes, wrong sender
  int delivered = 0;
  for (int tries = 0; tries < 200 && driver.stats().inbound_rejected + driver.stats().inbound_foreign +
                                             driver.stats().odometry_received < 5; ++tries) {
    delivered += driver.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_EQ(delivered, 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].x, 1.5);
  EXPECT_EQ(got[0].yaw, -0.25);
  EXPECT_EQ(got[0].vx_body, 0.3);
  const DriverStats s = driver.stats();
  EXPECT_EQ(s.odometry_received, 1u);
  EXPECT_EQ(s.inbound_rejected, 3u);
  EXPECT_EQ(s.inbound_foreign, 1u);
  EXPECT_EQ(s.inboundDropped(), 4u);
  EXPECT_EQ(driver.rejects().count(PacketError::kNonFinite), 1u);
  EXPECT_EQ(driver.rejects().count(PacketError::kWrongSize), 2u);
}

TEST(DeepRoboticsDriver, BindFailureNamesTheAddress) {
  FakeRobot robot;
  DeepRoboticsDriverConfig c = configFor(robot);
  c.local = robot.socket.localEndpoint();  // taken
  try {
    DeepRoboticsDriver d(c);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(c.local.toString()), std::string::npos) << e.what();
  }
}

// State packets carry the robot's stamp: a duplicate or one overtaken by a newer one must not move
// odometry back in time; a stamp far in the past is a restarted robot clock and is followed.
TEST(DeepRoboticsDriver, DropsDuplicatedAndReorderedStateButFollowsAClockRestart) {
  FakeRobot robot;
  DeepRoboticsDriverConfig c = configFor(robot);
  c.stale_window = 1.0;
  DeepRoboticsDriver driver(c);
  std::vector<double> got;
  driver.setOdometryCallback([&](const Odometry& o) { got.push_back(o.stamp); });
  const std::vector<double> sent = {10.0, 10.02, 10.02, 10.06, 10.04, 10.08, 9.5, 10.1, 2.0, 2.02, 1.99, 2.06};
  for (double stamp : sent) {
    Odometry o;
    o.stamp = stamp;
    o.x = stamp;
    std::uint8_t b[kStatePacketSize];
    encodeState(o, b);
    ASSERT_TRUE(robot.socket.sendTo(driver.localEndpoint(), b, sizeof b));
  }
  for (int tries = 0; tries < 200 && driver.stats().odometry_received + driver.stats().inbound_stale < sent.size();
       ++tries) {
    driver.poll();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  // 10.02 again: duplicate; 10.04 after 10.06 and 9.5 after 10.08: overtaken; 2.0: 8 s back, a
  // restart; from then on the new clock's order counts (1.99 after 2.02: overtaken).
  const std::vector<double> expected = {10.0, 10.02, 10.06, 10.08, 10.1, 2.0, 2.02, 2.06};
  EXPECT_EQ(got, expected);
  EXPECT_EQ(driver.stats().inbound_stale, 4u);  // 10.02, 10.04, 9.5, 1.99
  EXPECT_EQ(driver.clockRestarts(), 1u);
  EXPECT_EQ(driver.stats().inboundDropped(), 4u);
  c.stale_window = 0.0;
  EXPECT_THROW(DeepRoboticsDriver bad(c), std::invalid_argument);
}
