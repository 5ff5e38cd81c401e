#pragma once
// One CAN or CAN FD frame as the drive protocol sees it, independent of any OS.
//
// The identifier is stored without flag bits; what Linux packs into can_id (extended,
// remote, error) is kept in `flags`. For error frames the identifier holds the error
// class bits and the data the details, with the values of linux/can/error.h, so that a
// SocketCAN error frame passes through unchanged.

#include <array>
#include <cstddef>
#include <cstdint>

namespace ergolift::can {

inline constexpr std::size_t kClassicMaxLength = 8;
inline constexpr std::size_t kFdMaxLength = 64;

// Bits of Frame::flags.
namespace frame_flag {
inline constexpr std::uint8_t extended = 0x01;  // 29-bit identifier
inline constexpr std::uint8_t remote = 0x02;    // remote request (classic CAN only)
inline constexpr std::uint8_t error = 0x04;     // error frame reported by the controller
inline constexpr std::uint8_t fd = 0x08;        // CAN FD frame
inline constexpr std::uint8_t bit_rate_switch = 0x10;   // CAN FD: data phase at data bitrate
inline constexpr std::uint8_t error_state = 0x20;       // CAN FD: ESI, sender error passive
}  // namespace frame_flag

// Error classes (identifier bits of an error frame) and controller details (data[1]),
// numerically equal to linux/can/error.h.
namespace error_class {
inline constexpr std::uint32_t tx_timeout = 0x001;
inline constexpr std::uint32_t lost_arbitration = 0x002;
inline constexpr std::uint32_t controller = 0x004;
inline constexpr std::uint32_t protocol = 0x008;
inline constexpr std::uint32_t transceiver = 0x010;
inline constexpr std::uint32_t no_ack = 0x020;
inline constexpr std::uint32_t bus_off = 0x040;
inline constexpr std::uint32_t bus_error = 0x080;
inline constexpr std::uint32_t restarted = 0x100;
}  // namespace error_class
namespace controller_error {
inline constexpr std::uint8_t rx_warning = 0x04;
inline constexpr std::uint8_t tx_warning = 0x08;
inline constexpr std::uint8_t rx_passive = 0x10;
inline constexpr std::uint8_t tx_passive = 0x20;
inline constexpr std::uint8_t active = 0x40;  // back to error active
}  // namespace controller_error

struct Frame {
  std::uint32_t id = 0;        // 11 or 29 bits, no flag bits
  std::uint8_t length = 0;     // payload bytes: 0..8 classic, a valid CAN FD length for FD
  std::uint8_t flags = 0;      // frame_flag bits
  std::uint8_t bus = 0;        // index of the bus (transport channel) it travels on
  std::int64_t timestamp_ns = 0;  // receive time (0: unknown); send time when recorded
  std::array<std::uint8_t, kFdMaxLength> data{};

  [[nodiscard]] constexpr bool is_fd() const noexcept { return (flags & frame_flag::fd) != 0; }
  [[nodiscard]] constexpr bool is_error() const noexcept {
    return (flags & frame_flag::error) != 0;
  }
  [[nodiscard]] constexpr bool is_remote() const noexcept {
    return (flags & frame_flag::remote) != 0;
  }
  [[nodiscard]] constexpr bool is_extended() const noexcept {
    return (flags & frame_flag::extended) != 0;
  }
};

// Payload comparison (identifier, flags, length and the used bytes; not bus or time).
constexpr bool same_content(const Frame& a, const Frame& b) noexcept {
  if (a.id != b.id || a.length != b.length || a.flags != b.flags) return false;
  for (std::size_t i = 0; i < a.length && i < kFdMaxLength; ++i)
    if (a.data[i] != b.data[i]) return false;
  return true;
}

// CAN FD carries 0..8, 12, 16, 20, 24, 32, 48 or 64 bytes.
constexpr bool is_valid_fd_length(std::size_t length) noexcept {
  return length <= 8 || length == 12 || length == 16 || length == 20 || length == 24 ||
         length == 32 || length == 48 || length == 64;
}
// The smallest CAN FD length that holds `bytes` (64 when more than 64 are asked for).
constexpr std::uint8_t fd_length_for(std::size_t bytes) noexcept {
  constexpr std::array<std::uint8_t, 7> steps{12, 16, 20, 24, 32, 48, 64};
  if (bytes <= 8) return static_cast<std::uint8_t>(bytes);
  for (auto s : steps)
    if (bytes <= s) return s;
  return 64;
}
// Data length code (0..15) of a valid length, and back.
constexpr std::uint8_t dlc_of_length(std::size_t length) noexcept {
  if (length <= 8) return static_cast<std::uint8_t>(length);
  switch (fd_length_for(length)) {
    case 12: return 9;
    case 16: return 10;
    case 20: return 11;
    case 24: return 12;
    case 32: return 13;
    case 48: return 14;
    default: return 15;
  }
}
constexpr std::uint8_t length_of_dlc(std::uint8_t dlc) noexcept {
  constexpr std::array<std::uint8_t, 16> lengths{0, 1, 2, 3, 4, 5, 6, 7,
                                                 8, 12, 16, 20, 24, 32, 48, 64};
  return lengths[dlc & 0x0F];
}

// A fixed-capacity list of frames (the frames one tick sends on one bus).
template <std::size_t Capacity>
class FrameBuffer {
 public:
  static constexpr std::size_t capacity = Capacity;
  // Returns a slot to fill, or nullptr when full (nothing is overwritten).
  [[nodiscard]] Frame* push() noexcept {
    if (size_ >= Capacity) {
      ++overflows_;
      return nullptr;
    }
    Frame& f = frames_[size_++];
    f = Frame{};
    return &f;
  }
  bool push(const Frame& frame) noexcept {
    Frame* slot = push();
    if (slot == nullptr) return false;
    *slot = frame;
    return true;
  }
  void clear() noexcept { size_ = 0; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::size_t overflows() const noexcept { return overflows_; }
  [[nodiscard]] const Frame& operator[](std::size_t i) const noexcept { return frames_[i]; }
  [[nodiscard]] Frame& operator[](std::size_t i) noexcept { return frames_[i]; }
  [[nodiscard]] const Frame* begin() const noexcept { return frames_.data(); }
  [[nodiscard]] const Frame* end() const noexcept { return frames_.data() + size_; }

 private:
  std::array<Frame, Capacity> frames_{};
  std::size_t size_ = 0;
  std::size_t overflows_ = 0;
};

// Little-endian field access (CANopen is little-endian on the wire).
constexpr void put_u16(std::uint8_t* p, std::uint16_t v) noexcept {
  p[0] = static_cast<std::uint8_t>(v & 0xFF);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
constexpr void put_u32(std::uint8_t* p, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>((v >> (8 * i)) & 0xFF);
}
constexpr std::uint16_t get_u16(const std::uint8_t* p) noexcept {
  return static_cast<std::uint16_t>(p[0] | (p[1] << 8));
}
constexpr std::uint32_t get_u32(const std::uint8_t* p) noexcept {
  return static_cast<std::uint32_t>(p[0]) | (static_cast<std::uint32_t>(p[1]) << 8) |
         (static_cast<std::uint32_t>(p[2]) << 16) | (static_cast<std::uint32_t>(p[3]) << 24);
}
constexpr void put_i16(std::uint8_t* p, std::int16_t v) noexcept {
  put_u16(p, static_cast<std::uint16_t>(v));
}
constexpr void put_i32(std::uint8_t* p, std::int32_t v) noexcept {
  put_u32(p, static_cast<std::uint32_t>(v));
}
constexpr std::int16_t get_i16(const std::uint8_t* p) noexcept {
  return static_cast<std::int16_t>(get_u16(p));
}
constexpr std::int32_t get_i32(const std::uint8_t* p) noexcept {
  return static_cast<std::int32_t>(get_u32(p));
}

}  // namespace ergolift::can
