#pragma once
/// \file
/// Explicit little-endian (de)serialisation of wire fields, byte by byte: the result does not
/// depend on the host's byte order or on struct layout (no struct punning).

#include <cstdint>
#include <cstring>

namespace kinonav::bridge {

inline void putUint32LE(std::uint8_t* out, std::uint32_t v) {
  out[0] = static_cast<std::uint8_t>(v);
  out[1] = static_cast<std::uint8_t>(v >> 8);
  out[2] = static_cast<std::uint8_t>(v >> 16);
  out[3] = static_cast<std::uint8_t>(v >> 24);
}

inline std::uint32_t getUint32LE(const std::uint8_t* in) {
  return static_cast<std::uint32_t>(in[0]) | (static_cast<std::uint32_t>(in[1]) << 8) |
         (static_cast<std::uint32_t>(in[2]) << 16) | (static_cast<std::uint32_t>(in[3]) << 24);
}

/// Two's complement int32 (the conversion to and from uint32 is value-preserving modulo 2^32).
inline void putInt32LE(std::uint8_t* out, std::int32_t v) { putUint32LE(out, static_cast<std::uint32_t>(v)); }

inline std::int32_t getInt32LE(const std::uint8_t* in) {
  const std::uint32_t u = getUint32LE(in);
  // Avoids implementation-defined narrowing of values >= 2^31.
  return u <= 0x7fffffffu ? static_cast<std::int32_t>(u)
                          : static_cast<std::int32_t>(static_cast<std::int64_t>(u) - 0x100000000LL);
}

inline void putUint64LE(std::uint8_t* out, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline std::uint64_t getUint64LE(const std::uint8_t* in) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(in[i]) << (8 * i);
  return v;
}

/// IEEE-754 binary64, little-endian: the bit pattern is copied into an integer (memcpy is the
/// defined way to reinterpret it), then written byte by byte.
inline void putDoubleLE(std::uint8_t* out, double v) {
  static_assert(sizeof(double) == 8, "IEEE-754 binary64 expected");
  std::uint64_t bits;
  std::memcpy(&bits, &v, 8);
  putUint64LE(out, bits);
}

inline double getDoubleLE(const std::uint8_t* in) {
  const std::uint64_t bits = getUint64LE(in);
  double v;
  std::memcpy(&v, &bits, 8);
  return v;
}

}  // namespace kinonav::bridge
