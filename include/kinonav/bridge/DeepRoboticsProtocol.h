#pragma once
/// \file
/// The DeepRobotics (Jueying / Lite3) motion-host UDP protocol: command packets the bridge
/// sends, the state packet the robot (or kinonav-simrobot) sends back. Pure functions over
/// bytes; layouts are tabulated in docs/driver-protocol.md.

#include "kinonav/robot/Odometry.h"

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>

namespace kinonav::bridge::deeprobotics {

/// Command codes (int32 on the wire).
enum Code : std::int32_t {
  kVelocityX = 320,                  ///< 0x140, payload: forward speed [m/s]
  kYawRate = 321,                    ///< 0x141, payload: yaw rate [rad/s]
  kVelocityY = 325,                  ///< 0x145, payload: lateral speed [m/s]
  kHeartbeat = 0x21040001,           ///< simple; the robot expects it at >= 2 Hz
  kStandToggle = 0x21010202,         ///< simple; stand up / lie down
  kManualMode = 0x21010C02,          ///< simple; hand control back to the remote
  kAutonomousMode = 0x21010C03,      ///< simple; velocity codes are obeyed only in this mode
  kSoftEmergencyStop = 0x21020C0E,   ///< simple
  kRobotState = 2305,                ///< 0x901, state packet header code
};

constexpr std::size_t kSimpleCommandSize = 12;   ///< {int32 code, int32 value, int32 type = 0}
constexpr std::size_t kPayloadCommandSize = 20;  ///< {int32 code, int32 size = 8, int32 type = 1, double}
constexpr std::size_t kStateHeaderSize = 12;     ///< {int32 code = 2305, int32 payload size, int32 type = 1}
constexpr std::size_t kStateDoubles = 19;        ///< stamp, rpy, rates, acc, position, v_world, v_body
constexpr std::size_t kStatePayloadSize = kStateDoubles * 8;
constexpr std::size_t kStatePacketSize = kStateHeaderSize + kStatePayloadSize;  ///< 164 bytes
constexpr std::int32_t kTypeSimple = 0;
constexpr std::int32_t kTypePayload = 1;

/// Why a packet was rejected.
enum class PacketError : int {
  kNone = 0,
  kWrongSize,         ///< datagram length does not match the packet its header announces
  kUnknownCode,       ///< code not part of the protocol (or not expected on this port)
  kWrongType,         ///< type field is not what the code (or the packet size) requires
  kWrongPayloadSize,  ///< size field is not the payload size of the code
  kNonFinite,         ///< a NaN or infinite double
  kCount
};
/// Short English reason ("wrong size", ...).
const char* describe(PacketError e);

/// True for the codes of simple (12-byte) commands, respectively of payload (20-byte) commands.
bool isSimpleCommandCode(std::int32_t code);
bool isPayloadCommandCode(std::int32_t code);

/// A decoded command packet.
struct Command {
  std::int32_t code = 0;
  std::int32_t type = kTypeSimple;
  std::int32_t value = 0;     ///< simple commands
  double payload = 0.0;       ///< payload commands
};

void encodeSimpleCommand(std::int32_t code, std::int32_t value, std::uint8_t out[kSimpleCommandSize]);
void encodePayloadCommand(std::int32_t code, double value, std::uint8_t out[kPayloadCommandSize]);

struct CommandParse {
  PacketError error = PacketError::kNone;
  Command command;
};
/// Decodes a command datagram of \p size bytes: its size selects the shape (12 or 20 bytes),
/// the code must be a known code of that shape, type and size fields must match, payloads
/// must be finite.
CommandParse parseCommand(const std::uint8_t* data, std::size_t size);

/// Serialises odometry into a complete state packet (header + payload).
void encodeState(const Odometry& odometry, std::uint8_t out[kStatePacketSize]);

struct StateParse {
  PacketError error = PacketError::kNone;
  Odometry odometry;  ///< meaningful only when error == kNone
};
/// Decodes a state datagram: exactly kStatePacketSize bytes, code 2305, type 1, payload size
/// 152, every double finite. Anything else is rejected with the first failing reason.
StateParse parseState(const std::uint8_t* data, std::size_t size);

/// Thread-safe counters of rejected packets per reason.
class RejectCounter {
public:
  void add(PacketError e);
  std::uint64_t count(PacketError e) const;
  std::uint64_t total() const;

private:
  std::array<std::atomic<std::uint64_t>, static_cast<std::size_t>(PacketError::kCount)> counts_{};
};

}  // namespace kinonav::bridge::deeprobotics
