#pragma once
/// \file
/// A non-blocking POSIX UDP socket bound to one local IPv4 address, with a source filter.

#include "kinonav/bridge/Ipv4Endpoint.h"

#include <atomic>
#include <cstddef>
#include <cstdint>

namespace kinonav::bridge {

/// Non-blocking UDP/IPv4 socket. It binds only to the address it is given (never INADDR_ANY
/// unless asked for 0.0.0.0 explicitly), so a bridge on 127.0.0.1 is unreachable from the
/// network. With a source filter, datagrams from any other sender are read and dropped (and
/// counted) instead of being returned. send/receive do not allocate.
class UdpSocket {
public:
  /// Binds to \p local (port 0 = an ephemeral port). Throws std::runtime_error naming the
  /// address and the system error.
  explicit UdpSocket(const Ipv4Endpoint& local);
  ~UdpSocket();
  UdpSocket(UdpSocket&& other) noexcept;
  UdpSocket& operator=(UdpSocket&& other) noexcept;
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// The bound address (with the actual port when bound to port 0).
  Ipv4Endpoint localEndpoint() const { return local_; }

  /// Accepts only datagrams whose source address equals \p source.address and, when
  /// source.port != 0, whose source port equals source.port. Configure before other threads
  /// receive (the filter itself is not synchronised).
  void restrictSource(const Ipv4Endpoint& source);
  void acceptAnySource();

  /// Sends one datagram; false when the kernel refused it (buffer full, no route, ...).
  bool sendTo(const Ipv4Endpoint& to, const std::uint8_t* data, std::size_t size);

  /// Reads the next accepted datagram without blocking. Returns its real length (which may be
  /// larger than \p capacity: then only \p capacity bytes were stored), or -1 when nothing
  /// acceptable is pending. Datagrams failing the source filter are dropped and counted.
  long receive(std::uint8_t* buffer, std::size_t capacity, Ipv4Endpoint* from = nullptr);

  /// Blocks until a datagram is pending or \p timeout_ns (relative, >= 0) elapsed.
  bool waitReadable(std::int64_t timeout_ns) const;

  std::uint64_t droppedForeign() const { return dropped_foreign_.load(std::memory_order_relaxed); }
  std::uint64_t receiveErrors() const { return receive_errors_.load(std::memory_order_relaxed); }
  int fd() const { return fd_; }

private:
  int fd_ = -1;
  Ipv4Endpoint local_;
  bool filter_ = false;
  Ipv4Endpoint source_;
  std::atomic<std::uint64_t> dropped_foreign_{0};
  std::atomic<std::uint64_t> receive_errors_{0};
};

}  // namespace kinonav::bridge
