#include "ergolift/platform/udp_tunnel.hpp"

#include <cerrno>
#include <cstring>
#include <ctime>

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
  if (settings.channels.empty() || settings.channels.size() > 255) {
    error = "udp tunnel: needs 1 to 255 channels, got " + std::to_string(settings.channels.size());
    return nullptr;
  }
  std::unique_ptr<UdpSocket> socket =
      UdpSocket::open(settings.address, settings.local_port, settings.peer_port, error);
  if (!socket) {
    error = "udp tunnel: " + error;
    return nullptr;
  }
  std::unique_ptr<UdpTunnel> t(new UdpTunnel());
  t->socket_ = std::move(socket);
  t->channels_ = settings.channels;
  t->keep_sender_timestamps_ = settings.keep_sender_timestamps;
  return t;
}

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
  if (frame.bus >= channels_.size()) return can::TransportStatus::bad_channel;
  if (!fits_channel(frame, channels_[frame.bus])) return can::TransportStatus::frame_too_long;
  std::uint8_t buffer[kHeaderBytes + can::kFdMaxLength];
  const std::size_t n = encode(frame, buffer);
  switch (socket_->send(buffer, n)) {
    case UdpSocket::Result::ok: return can::TransportStatus::ok;
    case UdpSocket::Result::would_block: return can::TransportStatus::would_block;
    default: return can::TransportStatus::io_error;
  }
}

can::TransportStatus UdpTunnel::receive(can::Frame& frame) noexcept {
  std::uint8_t buffer[kHeaderBytes + can::kFdMaxLength + 1];
  for (;;) {
    std::size_t n = 0;
    const UdpSocket::Result r = socket_->receive(buffer, sizeof buffer, n);
    if (r == UdpSocket::Result::empty) return can::TransportStatus::empty;
    if (r != UdpSocket::Result::ok) return can::TransportStatus::io_error;
    if (n > sizeof buffer || !decode(buffer, n, frame) || frame.bus >= channels_.size()) {
      ++malformed_;
      continue;
    }
    if (!keep_sender_timestamps_) frame.timestamp_ns = realtime_ns();
    return can::TransportStatus::ok;
  }
}

}  // namespace ergolift::platform
