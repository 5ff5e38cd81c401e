#pragma once
// SocketCAN backend: one CAN_RAW socket per interface (channel), classic CAN or CAN FD,
// error frames enabled (bus-off, error passive, ... arrive as Frame with frame_flag::error),
// kernel receive timestamps (SO_TIMESTAMPNS, CLOCK_REALTIME). Non-blocking.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/platform/transport.hpp"

namespace ergolift::platform {

struct SocketCanChannel {
  std::string interface;  // e.g. "can0"
  can::pdo::BusKind kind = can::pdo::BusKind::can;
};

class SocketCanTransport final : public Transport {
 public:
  // Whether this kernel offers SocketCAN at all: false and the reason (the failing
  // socket(PF_CAN, SOCK_RAW, CAN_RAW) call and its errno text) otherwise.
  static bool available(std::string& reason);

  // Setup. nullptr and a one-line `error` naming the interface when one cannot be opened.
  static std::unique_ptr<SocketCanTransport> open(const std::vector<SocketCanChannel>& channels,
                                                  std::string& error);
  ~SocketCanTransport() override;
  SocketCanTransport(const SocketCanTransport&) = delete;
  SocketCanTransport& operator=(const SocketCanTransport&) = delete;

  [[nodiscard]] std::size_t channel_count() const noexcept override { return sockets_.size(); }
  can::TransportStatus send(const can::Frame& frame) noexcept override;
  can::TransportStatus receive(can::Frame& frame) noexcept override;
  [[nodiscard]] int last_errno() const noexcept { return last_errno_; }

 private:
  SocketCanTransport() = default;
  struct Socket {
    int fd = -1;
    can::pdo::BusKind kind = can::pdo::BusKind::can;
  };
  std::vector<Socket> sockets_;
  std::size_t next_ = 0;  // round-robin start of receive
  int last_errno_ = 0;
};

}  // namespace ergolift::platform
