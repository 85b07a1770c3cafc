#include "kinonav/bridge/UdpSocket.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace kinonav::bridge;

TEST(UdpSocket, BindsToTheGivenAddressOnlyAndIsNonBlocking) {
  UdpSocket a(Ipv4Endpoint::loopback(0));
  EXPECT_NE(a.localEndpoint().port, 0);
  EXPECT_EQ(a.localEndpoint().address, 0x7f000001u);
  std::uint8_t buf[64];
  EXPECT_EQ(a.receive(buf, sizeof buf), -1);  // nothing pending: returns at once
  EXPECT_FALSE(a.waitReadable(1000000));
  // The same port again on the same address is refused, with the address in the message.
  try {
    UdpSocket b(a.localEndpoint());
    FAIL() << "second bind succeeded";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(a.localEndpoint().toString()), std::string::npos) << e.what();
  }
}

TEST(UdpSocket, DeliversDatagramsWithTheirRealLength) {
  UdpSocket a(Ipv4Endpoint::loopback(0)), b(Ipv4Endpoint::loopback(0));
  const std::uint8_t msg[40] = {1, 2, 3};
  ASSERT_TRUE(b.sendTo(a.localEndpoint(), msg, sizeof msg));
  ASSERT_TRUE(a.waitReadable(1000000000));
  std::uint8_t buf[16];
  Ipv4Endpoint from;
  EXPECT_EQ(a.receive(buf, sizeof buf, &from), 40);  // longer than the buffer: real length reported
  EXPECT_EQ(from, b.localEndpoint());
  EXPECT_EQ(buf[2], 3);
  EXPECT_EQ(a.receive(buf, sizeof buf), -1);
}

TEST(UdpSocket, DropsAndCountsDatagramsFromOtherSenders) {
  UdpSocket a(Ipv4Endpoint::loopback(0)), robot(Ipv4Endpoint::loopback(0));
  UdpSocket other(Ipv4Endpoint::parse("127.0.0.2:0"));  // the whole 127/8 is loopback on Linux
  a.restrictSource(Ipv4Endpoint{robot.localEndpoint().address, 0});
  const std::uint8_t x = 7, y = 8;
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(other.sendTo(a.localEndpoint(), &x, 1));
  ASSERT_TRUE(robot.sendTo(a.localEndpoint(), &y, 1));
  ASSERT_TRUE(a.waitReadable(1000000000));
  std::uint8_t buf[4] = {0};
  long n = -1;
  for (int tries = 0; tries < 100 && n < 0; ++tries) {
    n = a.receive(buf, sizeof buf);
    if (n < 0) a.waitReadable(10000000);
  }
  EXPECT_EQ(n, 1);
  EXPECT_EQ(buf[0], 8);
  EXPECT_EQ(a.droppedForeign(), 5u);
  // A port restriction drops the robot's other sockets too.
  UdpSocket robot2(Ipv4Endpoint::loopback(0));
  a.restrictSource(robot.localEndpoint());
  ASSERT_TRUE(robot2.sendTo(a.localEndpoint(), &y, 1));
  a.waitReadable(1000000000);
  EXPECT_EQ(a.receive(buf, sizeof buf), -1);
  EXPECT_EQ(a.droppedForeign(), 6u);
}
