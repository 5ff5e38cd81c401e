#pragma once
// One interface for every CAN transport: SocketCAN, the in-memory bus, the UDP tunnel and
// candump-log replay. A transport has numbered channels (one a bus); Frame::bus names the
// channel. send() and receive() never block, never allocate and never throw; opening a
// transport (setup) may do all three's allocation part and reports errors as text.

#include <cstddef>

#include "ergolift/can/frame.hpp"
#include "ergolift/can/pdo.hpp"
#include "ergolift/can/status.hpp"

namespace ergolift::platform {

class Transport {
 public:
  virtual ~Transport() = default;
  [[nodiscard]] virtual std::size_t channel_count() const noexcept = 0;
  // Sends `frame` on channel frame.bus.
  virtual can::TransportStatus send(const can::Frame& frame) noexcept = 0;
  // Takes the next received frame of any channel (frame.bus and frame.timestamp_ns set);
  // TransportStatus::empty when none is waiting.
  virtual can::TransportStatus receive(can::Frame& frame) noexcept = 0;
};

// True when `frame` may travel on a channel of `kind` (CAN FD frames need a CAN FD bus).
constexpr bool fits_channel(const can::Frame& frame, can::pdo::BusKind kind) noexcept {
  if (frame.is_fd())
    return kind == can::pdo::BusKind::canfd && can::is_valid_fd_length(frame.length);
  return frame.length <= can::kClassicMaxLength;
}

}  // namespace ergolift::platform
