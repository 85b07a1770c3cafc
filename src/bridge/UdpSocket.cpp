#include "kinonav/bridge/UdpSocket.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace kinonav::bridge {

namespace {

sockaddr_in toSockaddr(const Ipv4Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

[[noreturn]] void fail(const std::string& what, const Ipv4Endpoint& e, int err) {
  throw std::runtime_error("UDP socket " + e.toString() + ": " + what + ": " + std::strerror(err));
}

}  // namespace

UdpSocket::UdpSocket(const Ipv4Endpoint& local) : local_(local) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket()", local, errno);
  const sockaddr_in a = toSockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const int err = errno;
    ::close(fd_);
    fd_ = -1;
    fail("cannot bind", local, err);
  }
  sockaddr_in bound{};
  socklen_t len = sizeof bound;
  if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&bound), &len) == 0) local_.port = ntohs(bound.sin_port);
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::UdpSocket(UdpSocket&& other) noexcept
    : fd_(other.fd_), local_(other.local_), filter_(other.filter_), source_(other.source_) {
  dropped_foreign_.store(other.droppedForeign());
  receive_errors_.store(other.receiveErrors());
  other.fd_ = -1;
}

UdpSocket& UdpSocket::operator=(UdpSocket&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = other.fd_;
    local_ = other.local_;
    filter_ = other.filter_;
    source_ = other.source_;
    dropped_foreign_.store(other.droppedForeign());
    receive_errors_.store(other.receiveErrors());
    other.fd_ = -1;
  }
  return *this;
}

void UdpSocket::restrictSource(const Ipv4Endpoint& source) {
  filter_ = true;
  source_ = source;
}

void UdpSocket::acceptAnySource() { filter_ = false; }

bool UdpSocket::sendTo(const Ipv4Endpoint& to, const std::uint8_t* data, std::size_t size) {
  const sockaddr_in a = toSockaddr(to);
  ssize_t n;
  do {
    n = ::sendto(fd_, data, size, MSG_NOSIGNAL, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  } while (n < 0 && errno == EINTR);
  return n == static_cast<ssize_t>(size);
}

long UdpSocket::receive(std::uint8_t* buffer, std::size_t capacity, Ipv4Endpoint* from) {
  for (;;) {
    sockaddr_in src{};
    socklen_t len = sizeof src;
    // MSG_TRUNC: the return value is the datagram's real length, so oversized packets are seen
    // as such (and rejected by size) instead of being silently cut to a plausible length.
    const ssize_t n = ::recvfrom(fd_, buffer, capacity, MSG_TRUNC, reinterpret_cast<sockaddr*>(&src), &len);
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno != EAGAIN && errno != EWOULDBLOCK) receive_errors_.fetch_add(1, std::memory_order_relaxed);
      return -1;
    }
    const Ipv4Endpoint sender{ntohl(src.sin_addr.s_addr), ntohs(src.sin_port)};
    if (filter_ && (sender.address != source_.address || (source_.port != 0 && sender.port != source_.port))) {
      dropped_foreign_.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    if (from) *from = sender;
    return static_cast<long>(n);
  }
}

bool UdpSocket::waitReadable(std::int64_t timeout_ns) const {
  pollfd p{fd_, POLLIN, 0};
  timespec ts{};
  if (timeout_ns < 0) timeout_ns = 0;
  ts.tv_sec = static_cast<time_t>(timeout_ns / 1000000000LL);
  ts.tv_nsec = static_cast<long>(timeout_ns % 1000000000LL);
  const int r = ::ppoll(&p, 1, &ts, nullptr);
  return r > 0 && (p.revents & POLLIN);
}

}  // namespace kinonav::bridge
