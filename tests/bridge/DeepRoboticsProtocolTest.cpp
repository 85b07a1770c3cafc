#include "kinonav/bridge/DeepRoboticsProtocol.h"
#include "kinonav/bridge/LittleEndian.h"

#include "TestSupport.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <limits>
#include <random>
#include <vector>

using namespace kinonav;
using namespace kinonav::bridge;
using namespace kinonav::bridge::deeprobotics;

namespace {

Odometry sampleOdometry(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  Odometry o;
  double* fields[] = {&o.stamp,    &o.roll,     &o.pitch,    &o.yaw,      &o.roll_rate, &o.pitch_rate, &o.yaw_rate,
                      &o.ax,       &o.ay,       &o.az,       &o.x,        &o.y,         &o.z,          &o.vx_world,
                      &o.vy_world, &o.vz_world, &o.vx_body,  &o.vy_body,  &o.vz_body};
  for (double* f : fields) *f = u(rng);
  return o;
}

void expectSame(const Odometry& a, const Odometry& b) {
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
}

}  // namespace

TEST(LittleEndian, WritesLeastSignificantByteFirst) {
  std::uint8_t b[8];
  putInt32LE(b, 0x21040001);
  EXPECT_EQ(b[0], 0x01);
  EXPECT_EQ(b[1], 0x00);
  EXPECT_EQ(b[2], 0x04);
  EXPECT_EQ(b[3], 0x21);
  putInt32LE(b, -2);
  EXPECT_EQ(b[0], 0xfe);
  EXPECT_EQ(b[3], 0xff);
  EXPECT_EQ(getInt32LE(b), -2);
  putInt32LE(b, std::numeric_limits<std::int32_t>::min());
  EXPECT_EQ(getInt32LE(b), std::numeric_limits<std::int32_t>::min());
  putDoubleLE(b, 1.0);  // 0x3FF0000000000000
  const std::uint8_t one[8] = {0, 0, 0, 0, 0, 0, 0xf0, 0x3f};
  EXPECT_EQ(std::memcmp(b, one, 8), 0);
  EXPECT_EQ(getDoubleLE(one), 1.0);
}

TEST(DeepRoboticsProtocol, SimpleCommandBytesAreTheVendorLayout) {
  std::uint8_t b[kSimpleCommandSize];
  encodeSimpleCommand(kAutonomousMode, 0, b);
  const std::uint8_t expected[12] = {0x03, 0x0c, 0x01, 0x21, 0, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_EQ(std::memcmp(b, expected, 12), 0);
  const CommandParse p = parseCommand(b, sizeof b);
  ASSERT_EQ(p.error, PacketError::kNone);
  EXPECT_EQ(p.command.code, kAutonomousMode);
  EXPECT_EQ(p.command.type, kTypeSimple);
  EXPECT_EQ(p.command.value, 0);
}

TEST(DeepRoboticsProtocol, PayloadCommandBytesAreTheVendorLayout) {
  std::uint8_t b[kPayloadCommandSize];
  encodePayloadCommand(kVelocityX, -0.5, b);
  // code 320 = 0x140, size 8, type 1, then -0.5 = 0xBFE0000000000000 little-endian.
  const std::uint8_t expected[20] = {0x40, 0x01, 0, 0, 8, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xe0, 0xbf};
  EXPECT_EQ(std::memcmp(b, expected, 20), 0);
  const CommandParse p = parseCommand(b, sizeof b);
  ASSERT_EQ(p.error, PacketError::kNone);
  EXPECT_EQ(p.command.code, kVelocityX);
  EXPECT_EQ(p.command.type, kTypePayload);
  EXPECT_EQ(p.command.payload, -0.5);
}

TEST(DeepRoboticsProtocol, EveryCommandRoundTrips) {
  for (std::int32_t code : {kHeartbeat, kStandToggle, kManualMode, kAutonomousMode, kSoftEmergencyStop}) {
    for (std::int32_t value : {0, 1, -1, 123456789}) {
      std::uint8_t b[kSimpleCommandSize];
      encodeSimpleCommand(code, value, b);
      const CommandParse p = parseCommand(b, sizeof b);
      ASSERT_EQ(p.error, PacketError::kNone) << code;
      EXPECT_EQ(p.command.code, code);
      EXPECT_EQ(p.command.value, value);
    }
  }
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (std::int32_t code : {kVelocityX, kVelocityY, kYawRate}) {
    for (int k = 0; k < 200; ++k) {
      const double v = k == 0 ? -0.0 : (k == 1 ? std::numeric_limits<double>::denorm_min() : u(rng));
      std::uint8_t b[kPayloadCommandSize];
      encodePayloadCommand(code, v, b);
      const CommandParse p = parseCommand(b, sizeof b);
      ASSERT_EQ(p.error, PacketError::kNone);
      EXPECT_EQ(p.command.code, code);
      EXPECT_EQ(std::memcmp(&p.command.payload, &v, 8), 0);  // bit for bit, -0.0 included
    }
  }
}

TEST(DeepRoboticsProtocol, CommandRejectsCarryTheirReason) {
  std::uint8_t simple[kSimpleCommandSize], payload[kPayloadCommandSize];
  encodeSimpleCommand(kHeartbeat, 0, simple);
  encodePayloadCommand(kYawRate, 0.25, payload);
  for (std::size_t n = 0; n <= 64; ++n) {
    if (n == kSimpleCommandSize || n == kPayloadCommandSize) continue;
    std::vector<std::uint8_t> buf(n + 1, 0);
    EXPECT_EQ(parseCommand(buf.data(), n).error, PacketError::kWrongSize) << n;
  }
  EXPECT_EQ(parseCommand(nullptr, 12).error, PacketError::kWrongSize);
  std::uint8_t b[kPayloadCommandSize];
  std::memcpy(b, simple, 12);
  putInt32LE(b, 0x12345678);
  EXPECT_EQ(parseCommand(b, 12).error, PacketError::kUnknownCode);
  std::memcpy(b, simple, 12);
  putInt32LE(b + 8, 1);
  EXPECT_EQ(parseCommand(b, 12).error, PacketError::kWrongType);
  // A velocity code without payload, a simple code padded to 20 bytes.
  encodeSimpleCommand(kVelocityX, 1, b);
  EXPECT_EQ(parseCommand(b, 12).error, PacketError::kWrongSize);
  std::memcpy(b, payload, 20);
  putInt32LE(b, kHeartbeat);
  EXPECT_EQ(parseCommand(b, 20).error, PacketError::kWrongSize);
  std::memcpy(b, payload, 20);
  putInt32LE(b + 8, 0);
  EXPECT_EQ(parseCommand(b, 20).error, PacketError::kWrongType);
  std::memcpy(b, payload, 20);
  putInt32LE(b + 4, 4);
  EXPECT_EQ(parseCommand(b, 20).error, PacketError::kWrongPayloadSize);
  for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
    encodePayloadCommand(kVelocityY, bad, b);
    EXPECT_EQ(parseCommand(b, 20).error, PacketError::kNonFinite);
  }
}

TEST(DeepRoboticsProtocol, StatePacketRoundTripsBitForBit) {
  std::mt19937_64 rng(17);
  for (int k = 0; k < 500; ++k) {
    const Odometry o = sampleOdometry(rng);
    std::uint8_t b[kStatePacketSize];
    encodeState(o, b);
    EXPECT_EQ(getInt32LE(b), 2305);
    EXPECT_EQ(getInt32LE(b + 4), 152);
    EXPECT_EQ(getInt32LE(b + 8), 1);
    const StateParse p = parseState(b, sizeof b);
    ASSERT_EQ(p.error, PacketError::kNone);
    expectSame(p.odometry, o);
  }
}

TEST(DeepRoboticsProtocol, StatePayloadOffsetsAreTheDocumentedOnes) {
  // docs/driver-protocol.md, "State packet": byte offset of each double.
  Odometry o;
  o.stamp = 1;
  o.roll = 2;
  o.pitch = 3;
  o.yaw = 4;
  o.roll_rate = 5;
  o.pitch_rate = 6;
  o.yaw_rate = 7;
  o.ax = 8;
  o.ay = 9;
  o.az = 10;
  o.x = 11;
  o.y = 12;
  o.z = 13;
  o.vx_world = 14;
  o.vy_world = 15;
  o.vz_world = 16;
  o.vx_body = 17;
  o.vy_body = 18;
  o.vz_body = 19;
  std::uint8_t b[kStatePacketSize];
  encodeState(o, b);
  for (int i = 0; i < 19; ++i) EXPECT_EQ(getDoubleLE(b + 12 + 8 * i), i + 1.0) << "offset " << 12 + 8 * i;
}

TEST(DeepRoboticsProtocol, StateRejectsCarryTheirReason) {
  std::mt19937_64 rng(3);
  std::uint8_t good[kStatePacketSize];
  encodeState(sampleOdometry(rng), good);
  std::vector<std::uint8_t> buf(400, 0);
  std::memcpy(buf.data(), good, sizeof good);
  for (std::size_t n = 0; n < 400; ++n) {
    if (n == kStatePacketSize) continue;
    const PacketError e = parseState(buf.data(), n).error;
    EXPECT_EQ(e, PacketError::kWrongSize) << n;
  }
  std::uint8_t b[kStatePacketSize];
  std::memcpy(b, good, sizeof b);
  putInt32LE(b, 2306);
  EXPECT_EQ(parseState(b, sizeof b).error, PacketError::kUnknownCode);
  std::memcpy(b, good, sizeof b);
  putInt32LE(b + 8, 0);
  EXPECT_EQ(parseState(b, sizeof b).error, PacketError::kWrongType);
  std::memcpy(b, good, sizeof b);
  putInt32LE(b + 4, 144);
  EXPECT_EQ(parseState(b, sizeof b).error, PacketError::kWrongPayloadSize);
  // A command sent to the state port is an unknown code there.
  std::uint8_t cmd[kPayloadCommandSize];
  encodePayloadCommand(kVelocityX, 0.1, cmd);
  EXPECT_EQ(parseState(cmd, sizeof cmd).error, PacketError::kUnknownCode);
  // NaN or infinity in any field.
  for (std::size_t i = 0; i < kStateDoubles; ++i)
    for (double bad : {std::nan(""), HUGE_VAL, -HUGE_VAL}) {
      std::memcpy(b, good, sizeof b);
      putDoubleLE(b + kStateHeaderSize + 8 * i, bad);
      const StateParse p = parseState(b, sizeof b);
      EXPECT_EQ(p.error, PacketError::kNonFinite) << "field " << i;
    }
}

TEST(DeepRoboticsProtocol, RandomBytesNeverParseAsAnythingButWellFormedPackets) {
  std::mt19937_64 rng(99);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 200);
  int accepted = 0;
  for (int k = 0; k < 20000; ++k) {
    std::vector<std::uint8_t> buf(static_cast<std::size_t>(len(rng)) + 1);
    for (auto& x : buf) x = static_cast<std::uint8_t>(byte(rng));
    const std::size_t n = buf.size() - 1;
    const StateParse s = parseState(buf.data(), n);
    const CommandParse c = parseCommand(buf.data(), n);
    if (s.error == PacketError::kNone) ++accepted;
    if (c.error == PacketError::kNone) ++accepted;
  }
  EXPECT_EQ(accepted, 0);  // a random code matches a known one with probability ~1e-9
}

TEST(DeepRoboticsProtocol, RejectCounterCountsPerReason) {
  RejectCounter c;
  c.add(PacketError::kWrongSize);
  c.add(PacketError::kWrongSize);
  c.add(PacketError::kNonFinite);
  c.add(PacketError::kNone);  // not a rejection
  EXPECT_EQ(c.count(PacketError::kWrongSize), 2u);
  EXPECT_EQ(c.count(PacketError::kNonFinite), 1u);
  EXPECT_EQ(c.count(PacketError::kUnknownCode), 0u);
  EXPECT_EQ(c.total(), 3u);
  EXPECT_STREQ(describe(PacketError::kNonFinite), "NaN or infinite value");
}

TEST(DeepRoboticsProtocol, SeedCorpusMatchesTheDocumentedLayout) {
  // tests/fuzz/make_corpus.py writes these with Python's struct module from the layout in
  // docs/driver-protocol.md: an independent encoder to check ours against.
  auto read = [](const std::string& name) {
    std::ifstream in(test::sourcePath("tests/fuzz/corpus/packets/" + name), std::ios::binary);
    EXPECT_TRUE(in.good()) << name;
    return std::vector<std::uint8_t>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  const auto valid = read("state_valid");
  const StateParse s = parseState(valid.data(), valid.size());
  ASSERT_EQ(s.error, PacketError::kNone);
  EXPECT_EQ(s.odometry.stamp, 12.5);
  EXPECT_EQ(s.odometry.yaw, 1.2);
  EXPECT_EQ(s.odometry.yaw_rate, 0.3);
  EXPECT_EQ(s.odometry.ax, 0.1);
  EXPECT_EQ(s.odometry.x, 1.0);
  EXPECT_EQ(s.odometry.y, 2.0);
  EXPECT_EQ(s.odometry.vx_world, 0.4);
  EXPECT_EQ(s.odometry.vx_body, 0.35);
  EXPECT_EQ(s.odometry.vy_body, -0.2);
  std::uint8_t again[kStatePacketSize];
  encodeState(s.odometry, again);
  EXPECT_EQ(std::memcmp(again, valid.data(), kStatePacketSize), 0);
  const std::pair<const char*, PacketError> states[] = {
      {"state_nan_x", PacketError::kNonFinite},           {"state_inf_vx_body", PacketError::kNonFinite},
      {"state_truncated", PacketError::kWrongSize},       {"state_wrong_payload_size", PacketError::kWrongPayloadSize},
      {"state_wrong_type", PacketError::kWrongType},      {"state_header_only", PacketError::kWrongSize},
      {"cmd_vx", PacketError::kUnknownCode},              {"empty", PacketError::kWrongSize}};
  for (const auto& [name, error] : states) {
    const auto b = read(name);
    EXPECT_EQ(parseState(b.data(), b.size()).error, error) << name;
  }
  const std::pair<const char*, std::int32_t> commands[] = {
      {"cmd_heartbeat", kHeartbeat},   {"cmd_autonomous", kAutonomousMode}, {"cmd_manual", kManualMode},
      {"cmd_stand_toggle", kStandToggle}, {"cmd_soft_estop", kSoftEmergencyStop}, {"cmd_vx", kVelocityX},
      {"cmd_vy", kVelocityY},          {"cmd_yaw_rate", kYawRate}};
  for (const auto& [name, code] : commands) {
    const auto b = read(name);
    const CommandParse c = parseCommand(b.data(), b.size());
    ASSERT_EQ(c.error, PacketError::kNone) << name;
    EXPECT_EQ(c.command.code, code) << name;
  }
  const auto vy = read("cmd_vy");
  EXPECT_EQ(parseCommand(vy.data(), vy.size()).command.payload, -0.25);
  for (const auto& [name, error] : std::vector<std::pair<const char*, PacketError>>{
           {"cmd_vx_nan", PacketError::kNonFinite},
           {"cmd_vx_wrong_size_field", PacketError::kWrongPayloadSize},
           {"cmd_unknown_code", PacketError::kUnknownCode},
           {"state_valid", PacketError::kWrongSize}}) {
    const auto b = read(name);
    EXPECT_EQ(parseCommand(b.data(), b.size()).error, error) << name;
  }
}
