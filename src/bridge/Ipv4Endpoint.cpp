#include "kinonav/bridge/Ipv4Endpoint.h"

#include <arpa/inet.h>

#include <cctype>
#include <stdexcept>

namespace kinonav::bridge {

bool Ipv4Endpoint::tryParse(const std::string& text, Ipv4Endpoint& out, std::string* why) {
  auto fail = [&](const std::string& reason) {
    if (why) *why = reason;
    return false;
  };
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) return fail("expected HOST:PORT with a numeric IPv4 host, e.g. 192.168.1.120:43893");
  const std::string host = text.substr(0, colon), port = text.substr(colon + 1);
  in_addr a{};
  // inet_pton accepts exactly dotted-quad decimal (no octal, no short forms, no names).
  if (host.empty() || inet_pton(AF_INET, host.c_str(), &a) != 1)
    return fail("host '" + host + "' is not a numeric IPv4 address (names are not resolved)");
  if (port.empty() || port.size() > 5) return fail("port '" + port + "' is not a number in 0..65535");
  unsigned long p = 0;
  for (char c : port) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return fail("port '" + port + "' is not a number in 0..65535");
    p = p * 10 + static_cast<unsigned long>(c - '0');
  }
  if (p > 65535) return fail("port '" + port + "' is not a number in 0..65535");
  out.address = ntohl(a.s_addr);
  out.port = static_cast<std::uint16_t>(p);
  return true;
}

Ipv4Endpoint Ipv4Endpoint::parse(const std::string& text) {
  Ipv4Endpoint e;
  std::string why;
  if (!tryParse(text, e, &why)) throw std::invalid_argument("'" + text + "': " + why);
  return e;
}

std::string Ipv4Endpoint::addressString() const {
  return std::to_string((address >> 24) & 0xff) + "." + std::to_string((address >> 16) & 0xff) + "." +
         std::to_string((address >> 8) & 0xff) + "." + std::to_string(address & 0xff);
}

std::string Ipv4Endpoint::toString() const { return addressString() + ":" + std::to_string(port); }

}  // namespace kinonav::bridge
