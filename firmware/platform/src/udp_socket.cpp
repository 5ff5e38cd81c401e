#include "ergolift/platform/udp_socket.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ergolift::platform {

bool parse_udp_ports(const std::string& text, std::uint16_t& local, std::uint16_t& peer) {
  auto port = [](const std::string& p) {
    char* end = nullptr;
    const long v = std::strtol(p.c_str(), &end, 10);
    return !p.empty() && p[0] != '-' && p[0] != '+' && *end == '\0' && v > 0 && v < 65536 ? static_cast<int>(v) : -1;
  };
  if (text.rfind("udp:", 0) != 0) return false;
  const auto colon = text.find(':', 4);
  if (colon == std::string::npos) return false;
  const int l = port(text.substr(4, colon - 4)), p = port(text.substr(colon + 1));
  if (l < 0 || p < 0) return false;
  local = static_cast<std::uint16_t>(l);
  peer = static_cast<std::uint16_t>(p);
  return true;
}

std::unique_ptr<UdpSocket> UdpSocket::open(const std::string& address, std::uint16_t local_port,
                                           std::uint16_t peer_port, std::string& error) {
  in_addr ip{};
  if (inet_pton(AF_INET, address.c_str(), &ip) != 1) {
    error = "udp: address '" + address + "' is not an IPv4 address";
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("udp: socket(AF_INET, SOCK_DGRAM) failed: ") + std::strerror(errno);
    return nullptr;
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr = ip;
  local.sin_port = htons(local_port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    error = "udp: bind " + address + ":" + std::to_string(local_port) + " failed: " + std::strerror(errno);
    ::close(fd);
    return nullptr;
  }
  socklen_t length = sizeof local;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &length);
  std::unique_ptr<UdpSocket> s(new UdpSocket());
  s->fd_ = fd;
  s->peer_address_ = ip.s_addr;
  s->peer_port_ = peer_port;
  s->local_port_ = ntohs(local.sin_port);
  return s;
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

UdpSocket::Result UdpSocket::send(const void* data, std::size_t size) noexcept {
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_addr.s_addr = peer_address_;
  peer.sin_port = htons(peer_port_);
  for (;;) {
    const ssize_t sent = ::sendto(fd_, data, size, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
    if (sent == static_cast<ssize_t>(size)) return Result::ok;
    if (sent < 0 && errno == EINTR) continue;
    last_errno_ = errno;
    if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS) return Result::would_block;
    return Result::io_error;
  }
}

UdpSocket::Result UdpSocket::receive(void* data, std::size_t capacity, std::size_t& size) noexcept {
  for (;;) {
    sockaddr_in from{};
    socklen_t from_length = sizeof from;
    const ssize_t n = ::recvfrom(fd_, data, capacity, MSG_DONTWAIT | MSG_TRUNC, reinterpret_cast<sockaddr*>(&from),
                                 &from_length);
    if (n >= 0) {
      if (peer_port_ != 0 && (from.sin_addr.s_addr != peer_address_ || ntohs(from.sin_port) != peer_port_)) {
        ++foreign_;
        continue;
      }
      size = static_cast<std::size_t>(n);
      return Result::ok;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return Result::empty;
    // EINTR, and ECONNREFUSED: the peer was not listening when we last sent.
    if (errno == EINTR || errno == ECONNREFUSED) continue;
    last_errno_ = errno;
    return Result::io_error;
  }
}

bool UdpSocket::wait_readable(int timeout_ms) noexcept {
  pollfd p{fd_, POLLIN, 0};
  for (;;) {
    const int r = ::poll(&p, 1, timeout_ms);
    if (r < 0 && errno == EINTR) continue;
    return r > 0 && (p.revents & POLLIN) != 0;
  }
}

}  // namespace ergolift::platform
