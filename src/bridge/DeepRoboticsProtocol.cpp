#include "kinonav/bridge/DeepRoboticsProtocol.h"

#include "kinonav/bridge/LittleEndian.h"

#include <cmath>

namespace kinonav::bridge::deeprobotics {

namespace {

// The state payload in wire order (docs/driver-protocol.md, "State packet"): one table used by
// both the encoder and the parser so the two cannot disagree.
double Odometry::*const kStateFields[kStateDoubles] = {
    &Odometry::stamp,    &Odometry::roll,       &Odometry::pitch,    &Odometry::yaw,      &Odometry::roll_rate,
    &Odometry::pitch_rate, &Odometry::yaw_rate, &Odometry::ax,       &Odometry::ay,       &Odometry::az,
    &Odometry::x,        &Odometry::y,          &Odometry::z,        &Odometry::vx_world, &Odometry::vy_world,
    &Odometry::vz_world, &Odometry::vx_body,    &Odometry::vy_body,  &Odometry::vz_body};

}  // namespace

const char* describe(PacketError e) {
  switch (e) {
    case PacketError::kNone: return "ok";
    case PacketError::kWrongSize: return "wrong size";
    case PacketError::kUnknownCode: return "unknown code";
    case PacketError::kWrongType: return "wrong type field";
    case PacketError::kWrongPayloadSize: return "wrong payload size field";
    case PacketError::kNonFinite: return "NaN or infinite value";
    case PacketError::kCount: break;
  }
  return "invalid reason";
}

bool isSimpleCommandCode(std::int32_t code) {
  switch (code) {
    case kHeartbeat:
    case kStandToggle:
    case kManualMode:
    case kAutonomousMode:
    case kSoftEmergencyStop: return true;
    default: return false;
  }
}

bool isPayloadCommandCode(std::int32_t code) { return code == kVelocityX || code == kVelocityY || code == kYawRate; }

void encodeSimpleCommand(std::int32_t code, std::int32_t value, std::uint8_t out[kSimpleCommandSize]) {
  putInt32LE(out + 0, code);
  putInt32LE(out + 4, value);
  putInt32LE(out + 8, kTypeSimple);
}

void encodePayloadCommand(std::int32_t code, double value, std::uint8_t out[kPayloadCommandSize]) {
  putInt32LE(out + 0, code);
  putInt32LE(out + 4, 8);
  putInt32LE(out + 8, kTypePayload);
  putDoubleLE(out + 12, value);
}

CommandParse parseCommand(const std::uint8_t* data, std::size_t size) {
  CommandParse r;
  if (data == nullptr || (size != kSimpleCommandSize && size != kPayloadCommandSize)) {
    r.error = PacketError::kWrongSize;
    return r;
  }
  Command& c = r.command;
  c.code = getInt32LE(data);
  c.type = getInt32LE(data + 8);
  if (!isSimpleCommandCode(c.code) && !isPayloadCommandCode(c.code)) {
    r.error = PacketError::kUnknownCode;
    return r;
  }
  if (size == kSimpleCommandSize) {
    if (!isSimpleCommandCode(c.code)) {  // a velocity code without its payload
      r.error = PacketError::kWrongSize;
      return r;
    }
    if (c.type != kTypeSimple) {
      r.error = PacketError::kWrongType;
      return r;
    }
    c.value = getInt32LE(data + 4);
    return r;
  }
  if (!isPayloadCommandCode(c.code)) {
    r.error = PacketError::kWrongSize;
    return r;
  }
  if (c.type != kTypePayload) {
    r.error = PacketError::kWrongType;
    return r;
  }
  if (getInt32LE(data + 4) != 8) {
    r.error = PacketError::kWrongPayloadSize;
    return r;
  }
  c.value = 8;
  c.payload = getDoubleLE(data + 12);
  if (!std::isfinite(c.payload)) r.error = PacketError::kNonFinite;
  return r;
}

void encodeState(const Odometry& odometry, std::uint8_t out[kStatePacketSize]) {
  putInt32LE(out + 0, kRobotState);
  putInt32LE(out + 4, static_cast<std::int32_t>(kStatePayloadSize));
  putInt32LE(out + 8, kTypePayload);
  for (std::size_t i = 0; i < kStateDoubles; ++i) putDoubleLE(out + kStateHeaderSize + 8 * i, odometry.*kStateFields[i]);
}

StateParse parseState(const std::uint8_t* data, std::size_t size) {
  StateParse r;
  if (data == nullptr || size < kStateHeaderSize) {
    r.error = PacketError::kWrongSize;
    return r;
  }
  if (getInt32LE(data) != kRobotState) {
    r.error = PacketError::kUnknownCode;
    return r;
  }
  if (getInt32LE(data + 8) != kTypePayload) {
    r.error = PacketError::kWrongType;
    return r;
  }
  if (getInt32LE(data + 4) != static_cast<std::int32_t>(kStatePayloadSize)) {
    r.error = PacketError::kWrongPayloadSize;
    return r;
  }
  if (size != kStatePacketSize) {
    r.error = PacketError::kWrongSize;
    return r;
  }
  for (std::size_t i = 0; i < kStateDoubles; ++i) {
    const double v = getDoubleLE(data + kStateHeaderSize + 8 * i);
    if (!std::isfinite(v)) {
      r.error = PacketError::kNonFinite;
      r.odometry = Odometry{};
      return r;
    }
    r.odometry.*kStateFields[i] = v;
  }
  return r;
}

void RejectCounter::add(PacketError e) {
  const auto i = static_cast<std::size_t>(e);
  if (e != PacketError::kNone && i < counts_.size()) counts_[i].fetch_add(1, std::memory_order_relaxed);
}

std::uint64_t RejectCounter::count(PacketError e) const {
  const auto i = static_cast<std::size_t>(e);
  return i < counts_.size() ? counts_[i].load(std::memory_order_relaxed) : 0;
}

std::uint64_t RejectCounter::total() const {
  std::uint64_t n = 0;
  for (std::size_t i = 1; i < counts_.size(); ++i) n += counts_[i].load(std::memory_order_relaxed);
  return n;
}

}  // namespace kinonav::bridge::deeprobotics
