#include "kinonav/bridge/Ipv4Endpoint.h"

#include <gtest/gtest.h>

#include <stdexcept>

using namespace kinonav::bridge;

TEST(Ipv4Endpoint, ParsesNumericAddresses) {
  const Ipv4Endpoint e = Ipv4Endpoint::parse("192.168.1.120:43893");
  EXPECT_EQ(e.address, 0xc0a80178u);
  EXPECT_EQ(e.port, 43893);
  EXPECT_EQ(e.toString(), "192.168.1.120:43893");
  EXPECT_EQ(Ipv4Endpoint::parse("127.0.0.1:0"), Ipv4Endpoint::loopback(0));
  EXPECT_EQ(Ipv4Endpoint::parse("0.0.0.0:65535").port, 65535);
}

TEST(Ipv4Endpoint, RejectsEverythingElseWithAReason) {
  for (const char* bad : {"", "127.0.0.1", "127.0.0.1:", ":43893", "localhost:43893", "127.0.0.1:65536",
                          "127.0.0.1:-1", "127.0.0.1:4e3", "256.0.0.1:1", "1.2.3:4", "127.0.0.1:123456",
                          "[::1]:43893", "127.0.0.1:80x", " 127.0.0.1:80"}) {
    Ipv4Endpoint e;
    std::string why;
    EXPECT_FALSE(Ipv4Endpoint::tryParse(bad, e, &why)) << bad;
    EXPECT_FALSE(why.empty()) << bad;
    EXPECT_THROW(Ipv4Endpoint::parse(bad), std::invalid_argument) << bad;
  }
}
