#pragma once
/// \file
/// A numeric IPv4 address and UDP port ("192.168.1.120:43893").

#include <cstdint>
#include <string>

namespace kinonav::bridge {

/// IPv4 endpoint; address in host byte order. No name resolution: the bridge must never block
/// on DNS, and a robot on a dedicated network is addressed numerically anyway.
struct Ipv4Endpoint {
  std::uint32_t address = 0x7f000001u;  ///< 127.0.0.1
  std::uint16_t port = 0;

  /// Parses "A.B.C.D:PORT" (PORT 0..65535). On failure returns false and says why in \p why.
  static bool tryParse(const std::string& text, Ipv4Endpoint& out, std::string* why = nullptr);
  /// Parses or throws std::invalid_argument("'<text>': <why>").
  static Ipv4Endpoint parse(const std::string& text);
  static Ipv4Endpoint loopback(std::uint16_t port) { return Ipv4Endpoint{0x7f000001u, port}; }

  std::string addressString() const;  ///< "A.B.C.D"
  std::string toString() const;       ///< "A.B.C.D:PORT"
  bool operator==(const Ipv4Endpoint& o) const { return address == o.address && port == o.port; }
  bool operator!=(const Ipv4Endpoint& o) const { return !(*this == o); }
};

}  // namespace kinonav::bridge
