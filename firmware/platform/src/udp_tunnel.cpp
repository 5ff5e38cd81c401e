#include "ergolift/platform/udp_tunnel.hpp"

#include <arpa/inet.h>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

namespace ergolift::platform {
namespace {

constexpr std::uint8_t kMagic[4] = {'E', 'L', 'C', 'F'};
constexpr std::uint8_t kVersion = 1;

std::int64_t realtime_ns() noexcept {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace

std::unique_ptr<UdpTunnel> UdpTunnel::open(const UdpTunnelSettings& settings, std::string& error) {
  in_addr address{};
  if (inet_pton(AF_INET, settings.address.c_str(), &address) != 1) {
    error = "udp tunnel: address '" + settings.address + "' is not an IPv4 address";
    return nullptr;
  }
  if (settings.channels.empty() || settings.channels.size() > 255) {
    error = "udp tunnel: needs 1 to 255 channels, got " + std::to_string(settings.channels.size());
    return nullptr;
  }
  const int fd = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) {
    error = std::string("udp tunnel: socket(AF_INET, SOCK_DGRAM) failed: ") + std::strerror(errno);
    return nullptr;
  }
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr = address;
  local.sin_port = htons(settings.local_port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&local), sizeof local) != 0) {
    error = "udp tunnel: bind " + settings.address + ":" + std::to_string(settings.local_port) +
            " failed: " + std::strerror(errno);
    ::close(fd);
    return nullptr;
  }
  socklen_t length = sizeof local;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&local), &length);
  std::unique_ptr<UdpTunnel> t(new UdpTunnel());
  t->fd_ = fd;
  t->channels_ = settings.channels;
  t->peer_address_ = address.s_addr;
  t->peer_port_ = settings.peer_port;
  t->local_port_ = ntohs(local.sin_port);
  return t;
}

UdpTunnel::~UdpTunnel() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpTunnel::set_peer_port(std::uint16_t port) noexcept { peer_port_ = port; }

std::size_t UdpTunnel::encode(const can::Frame& f, std::uint8_t* out) noexcept {
  std::memcpy(out, kMagic, 4);
  out[4] = kVersion;
  out[5] = f.bus;
  out[6] = f.flags;
  out[7] = f.length;
  can::put_u32(out + 8, f.id);
  can::put_u32(out + 12, static_cast<std::uint32_t>(static_cast<std::uint64_t>(f.timestamp_ns)));
  can::put_u32(out + 16,
               static_cast<std::uint32_t>(static_cast<std::uint64_t>(f.timestamp_ns) >> 32));
  std::memcpy(out + kHeaderBytes, f.data.data(), f.length);
  return kHeaderBytes + f.length;
}

bool UdpTunnel::decode(const std::uint8_t* in, std::size_t size, can::Frame& f) noexcept {
  if (size < kHeaderBytes || std::memcmp(in, kMagic, 4) != 0 || in[4] != kVersion) return false;
  const std::uint8_t length = in[7];
  const std::uint8_t flags = in[6];
  const bool fd = (flags & can::frame_flag::fd) != 0;
  if (fd ? !can::is_valid_fd_length(length) : length > can::kClassicMaxLength) return false;
  if (size != kHeaderBytes + length) return false;
  f = can::Frame{};
  f.bus = in[5];
  f.flags = flags;
  f.length = length;
  f.id = can::get_u32(in + 8);
  f.timestamp_ns = static_cast<std::int64_t>(static_cast<std::uint64_t>(can::get_u32(in + 12)) |
                                             (static_cast<std::uint64_t>(can::get_u32(in + 16)) << 32));
  std::memcpy(f.data.data(), in + kHeaderBytes, length);
  return true;
}

can::TransportStatus UdpTunnel::send(const can::Frame& frame) noexcept {
  if (fd_ < 0) return can::TransportStatus::not_open;
  if (frame.bus >= channels_.size()) return can::TransportStatus::bad_channel;
  if (!fits_channel(frame, channels_[frame.bus])) return can::TransportStatus::frame_too_long;
  std::uint8_t buffer[kHeaderBytes + can::kFdMaxLength];
  const std::size_t n = encode(frame, buffer);
  sockaddr_in peer{};
  peer.sin_family = AF_INET;
  peer.sin_addr.s_addr = peer_address_;
  peer.sin_port = htons(peer_port_);
  const ssize_t sent =
      ::sendto(fd_, buffer, n, 0, reinterpret_cast<const sockaddr*>(&peer), sizeof peer);
  if (sent == static_cast<ssize_t>(n)) return can::TransportStatus::ok;
  last_errno_ = errno;
  if (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)
    return can::TransportStatus::would_block;
  return can::TransportStatus::io_error;
}

can::TransportStatus UdpTunnel::receive(can::Frame& frame) noexcept {
  if (fd_ < 0) return can::TransportStatus::not_open;
  std::uint8_t buffer[kHeaderBytes + can::kFdMaxLength + 1];
  for (;;) {
    const ssize_t n = ::recv(fd_, buffer, sizeof buffer, MSG_DONTWAIT);
    if (n < 0) {
      if (errno == EAGAIN || errno == EWOULDBLOCK) return can::TransportStatus::empty;
      if (errno == EINTR) continue;
      // ECONNREFUSED: the peer was not listening when we last sent; not a receive error.
      if (errno == ECONNREFUSED) continue;
      last_errno_ = errno;
      return can::TransportStatus::io_error;
    }
    if (!decode(buffer, static_cast<std::size_t>(n), frame) || frame.bus >= channels_.size()) {
      ++malformed_;
      continue;
    }
    frame.timestamp_ns = realtime_ns();
    return can::TransportStatus::ok;
  }
}

}  // namespace ergolift::platform
