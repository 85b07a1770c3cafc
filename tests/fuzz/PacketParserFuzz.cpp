// libFuzzer target: the DeepRobotics packet parsers (state and command) over arbitrary bytes.
// Besides "no crash, no sanitizer report", every accepted packet must re-encode to exactly the
// bytes it was parsed from, and carry only finite values.

#include "kinonav/bridge/DeepRoboticsProtocol.h"

#include <cmath>
#include <cstdint>
#include <cstring>

using namespace kinonav::bridge::deeprobotics;

namespace {

bool finiteOdometry(const kinonav::Odometry& o) {
  const double v[] = {o.stamp,    o.roll,     o.pitch,    o.yaw,     o.roll_rate, o.pitch_rate, o.yaw_rate,
                      o.ax,       o.ay,       o.az,       o.x,       o.y,         o.z,          o.vx_world,
                      o.vy_world, o.vz_world, o.vx_body,  o.vy_body, o.vz_body};
  for (double x : v)
    if (!std::isfinite(x)) return false;
  return true;
}

void check(bool ok) {
  if (!ok) __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const StateParse s = parseState(data, size);
  check(static_cast<int>(s.error) >= 0 && s.error < PacketError::kCount);
  if (s.error == PacketError::kNone) {
    check(size == kStatePacketSize);
    check(finiteOdometry(s.odometry));
    std::uint8_t again[kStatePacketSize];
    encodeState(s.odometry, again);
    check(std::memcmp(again, data, kStatePacketSize) == 0);
  }

  const CommandParse c = parseCommand(data, size);
  check(static_cast<int>(c.error) >= 0 && c.error < PacketError::kCount);
  if (c.error == PacketError::kNone) {
    if (c.command.type == kTypeSimple) {
      check(size == kSimpleCommandSize && isSimpleCommandCode(c.command.code));
      std::uint8_t again[kSimpleCommandSize];
      encodeSimpleCommand(c.command.code, c.command.value, again);
      check(std::memcmp(again, data, kSimpleCommandSize) == 0);
    } else {
      check(size == kPayloadCommandSize && isPayloadCommandCode(c.command.code));
      check(std::isfinite(c.command.payload));
      std::uint8_t again[kPayloadCommandSize];
      encodePayloadCommand(c.command.code, c.command.payload, again);
      check(std::memcmp(again, data, kPayloadCommandSize) == 0);
    }
  }
  return 0;
}
