#pragma once
// CAN frames tunnelled over UDP on loopback, to join ergolift-rt and ergolift sim across
// processes on machines without vcan. One datagram carries one frame:
//
//   offset size
//   0      4    magic "ELCF"
//   4      1    version (1)
//   5      1    channel (bus index)
//   6      1    Frame::flags
//   7      1    payload length (a valid length for the frame kind)
//   8      4    identifier, little-endian
//   12     8    sender timestamp [ns], little-endian (informational)
//   20     n    payload
//
// Each side binds its own port and sends to the peer's. Malformed datagrams are counted
// and skipped. Received frames are stamped with the receiver's CLOCK_REALTIME, or keep the
// sender's timestamp when both sides run on one simulated clock (lockstep simulation).

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/platform/transport.hpp"
#include "ergolift/platform/udp_socket.hpp"

namespace ergolift::platform {

struct UdpTunnelSettings {
  std::string address = "127.0.0.1";
  std::uint16_t local_port = 0;  // 0: the OS chooses (see UdpTunnel::local_port)
  std::uint16_t peer_port = 0;
  std::vector<can::pdo::BusKind> channels;
  bool keep_sender_timestamps = false;
};

class UdpTunnel final : public Transport {
 public:
  static constexpr std::size_t kHeaderBytes = 20;

  // Setup. nullptr and a one-line `error` when the socket cannot be opened or bound.
  static std::unique_ptr<UdpTunnel> open(const UdpTunnelSettings& settings, std::string& error);
  ~UdpTunnel() override = default;
  UdpTunnel(const UdpTunnel&) = delete;
  UdpTunnel& operator=(const UdpTunnel&) = delete;

  [[nodiscard]] std::size_t channel_count() const noexcept override { return channels_.size(); }
  can::TransportStatus send(const can::Frame& frame) noexcept override;
  can::TransportStatus receive(can::Frame& frame) noexcept override;

  [[nodiscard]] std::uint16_t local_port() const noexcept { return socket_->local_port(); }
  void set_peer_port(std::uint16_t port) noexcept { socket_->set_peer_port(port); }
  // Waits until a datagram is waiting or `timeout_ms` passed; true when one is waiting.
  bool wait_readable(int timeout_ms) noexcept { return socket_->wait_readable(timeout_ms); }
  [[nodiscard]] std::uint64_t malformed() const noexcept { return malformed_; }
  // Datagrams from another sender than the peer, dropped (UdpSocket::receive).
  [[nodiscard]] std::uint64_t foreign() const noexcept { return socket_->foreign(); }
  [[nodiscard]] int last_errno() const noexcept { return socket_->last_errno(); }

  // The datagram codec (also used by tests).
  static std::size_t encode(const can::Frame& frame, std::uint8_t* out) noexcept;
  static bool decode(const std::uint8_t* in, std::size_t size, can::Frame& frame) noexcept;

 private:
  UdpTunnel() = default;
  std::unique_ptr<UdpSocket> socket_;
  std::vector<can::pdo::BusKind> channels_;
  bool keep_sender_timestamps_ = false;
  std::uint64_t malformed_ = 0;
};

}  // namespace ergolift::platform
