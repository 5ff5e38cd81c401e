#pragma once
// Process data objects of cyclic synchronous torque mode, for classic CAN and CAN FD.
//
// Classic CAN (at most 8 bytes a frame):
//   RPDO1 0x200+node  5 bytes  controlword 0x6040 u16 | target torque 0x6071 i16 |
//                              modes of operation 0x6060 i8
//   TPDO1 0x180+node  8 bytes  statusword 0x6041 u16 | position 0x6064 i32 | torque 0x6077 i16
//   TPDO2 0x280+node  5 bytes  velocity 0x606C i32 | modes of operation display 0x6061 i8
// CAN FD:
//   RPDO1 0x200+node  5 bytes  as classic; or, with command packing, one frame for the
//                              whole bus whose slot k (bytes 5k..5k+4) is drive k's RPDO1
//                              (the drives skip the other slots with dummy mapping entries)
//   TPDO1 0x180+node 16 bytes  statusword u16 | position i32 | velocity i32 | torque i16 |
//                              mode display i8 | 3 bytes of padding (13 used)
// All fields little-endian. A drive latches its RPDO on the next SYNC and sends its
// TPDOs after each SYNC.

#include <cstddef>
#include <cstdint>

#include "ergolift/can/canopen.hpp"
#include "ergolift/can/frame.hpp"

namespace ergolift::can::pdo {

enum class BusKind : std::uint8_t { can = 0, canfd = 1 };

inline constexpr std::size_t kCommandBytes = 5;
inline constexpr std::size_t kClassicTpdo1Bytes = 8;
inline constexpr std::size_t kClassicTpdo2Bytes = 5;
inline constexpr std::size_t kFdTpdo1UsedBytes = 13;
inline constexpr std::size_t kFdTpdo1Bytes = 16;  // the CAN FD length that holds 13
inline constexpr std::size_t kMaxPackedDrives = kFdMaxLength / kCommandBytes;  // 12
inline constexpr std::uint32_t kDefaultPackedCommandCobId = 0x200;  // RPDO1 of node 0: unused

struct Command {
  std::uint16_t controlword = 0;
  std::int16_t target_torque = 0;  // thousandths of rated torque
  std::int8_t mode = 0;
};

struct Feedback {
  std::uint16_t statusword = 0;
  std::int32_t position = 0;  // counts
  std::int32_t velocity = 0;  // counts/s
  std::int16_t torque = 0;    // thousandths of rated torque
  std::int8_t mode_display = 0;
};

constexpr void put_command(std::uint8_t* p, const Command& c) noexcept {
  put_u16(p, c.controlword);
  put_i16(p + 2, c.target_torque);
  p[4] = static_cast<std::uint8_t>(c.mode);
}
constexpr Command get_command(const std::uint8_t* p) noexcept {
  return {get_u16(p), get_i16(p + 2), static_cast<std::int8_t>(p[4])};
}

// The frame flags a bus kind's frames carry (CAN FD frames switch bitrate).
constexpr std::uint8_t frame_flags(BusKind kind) noexcept {
  return kind == BusKind::canfd
             ? static_cast<std::uint8_t>(frame_flag::fd | frame_flag::bit_rate_switch)
             : std::uint8_t{0};
}

constexpr void encode_rpdo1(BusKind kind, std::uint8_t node, const Command& c,
                            Frame& f) noexcept {
  f.id = canopen::kRpdo1Base + node;
  f.flags = frame_flags(kind);
  f.length = kCommandBytes;
  put_command(&f.data[0], c);
}

// Start of a packed command frame for `drives` drives; fill slots with put_packed.
constexpr void begin_packed(std::uint32_t cob_id, std::size_t drives, Frame& f) noexcept {
  f.id = cob_id;
  f.flags = frame_flags(BusKind::canfd);
  f.length = fd_length_for(drives * kCommandBytes);
  for (std::size_t i = 0; i < f.length; ++i) f.data[i] = 0;
}
constexpr void put_packed(std::size_t slot, const Command& c, Frame& f) noexcept {
  put_command(&f.data[slot * kCommandBytes], c);
}

// Feedback frames: `encode_feedback` writes the TPDO(s) of one drive, returns how many.
constexpr std::size_t encode_feedback(BusKind kind, std::uint8_t node, const Feedback& fb,
                                      Frame* out) noexcept {
  if (kind == BusKind::canfd) {
    Frame& f = out[0];
    f = Frame{};
    f.id = canopen::kTpdo1Base + node;
    f.flags = frame_flags(kind);
    f.length = kFdTpdo1Bytes;
    put_u16(&f.data[0], fb.statusword);
    put_i32(&f.data[2], fb.position);
    put_i32(&f.data[6], fb.velocity);
    put_i16(&f.data[10], fb.torque);
    f.data[12] = static_cast<std::uint8_t>(fb.mode_display);
    return 1;
  }
  Frame& a = out[0];
  a = Frame{};
  a.id = canopen::kTpdo1Base + node;
  a.length = kClassicTpdo1Bytes;
  put_u16(&a.data[0], fb.statusword);
  put_i32(&a.data[2], fb.position);
  put_i16(&a.data[6], fb.torque);
  Frame& b = out[1];
  b = Frame{};
  b.id = canopen::kTpdo2Base + node;
  b.length = kClassicTpdo2Bytes;
  put_i32(&b.data[0], fb.velocity);
  b.data[4] = static_cast<std::uint8_t>(fb.mode_display);
  return 2;
}

// Which part of the feedback a TPDO carried (bits).
namespace part {
inline constexpr std::uint8_t tpdo1 = 0x01;
inline constexpr std::uint8_t tpdo2 = 0x02;
}  // namespace part
constexpr std::uint8_t complete_parts(BusKind kind) noexcept {
  return kind == BusKind::canfd ? part::tpdo1 : static_cast<std::uint8_t>(part::tpdo1 | part::tpdo2);
}

enum class DecodeResult : std::uint8_t { ok = 0, wrong_length = 1, not_feedback = 2 };

// Decodes a TPDO of the given bus kind into `fb`, setting the part it carried.
constexpr DecodeResult decode_feedback(BusKind kind, const Frame& f, Feedback& fb,
                                       std::uint8_t& parts) noexcept {
  const std::uint32_t function = canopen::function_of(f.id);
  if (kind == BusKind::canfd) {
    if (function != canopen::kTpdo1Base) return DecodeResult::not_feedback;
    if (f.length != kFdTpdo1Bytes || !f.is_fd()) return DecodeResult::wrong_length;
    fb.statusword = get_u16(&f.data[0]);
    fb.position = get_i32(&f.data[2]);
    fb.velocity = get_i32(&f.data[6]);
    fb.torque = get_i16(&f.data[10]);
    fb.mode_display = static_cast<std::int8_t>(f.data[12]);
    parts |= part::tpdo1;
    return DecodeResult::ok;
  }
  if (function == canopen::kTpdo1Base) {
    if (f.length != kClassicTpdo1Bytes || f.is_fd()) return DecodeResult::wrong_length;
    fb.statusword = get_u16(&f.data[0]);
    fb.position = get_i32(&f.data[2]);
    fb.torque = get_i16(&f.data[6]);
    parts |= part::tpdo1;
    return DecodeResult::ok;
  }
  if (function == canopen::kTpdo2Base) {
    if (f.length != kClassicTpdo2Bytes || f.is_fd()) return DecodeResult::wrong_length;
    fb.velocity = get_i32(&f.data[0]);
    fb.mode_display = static_cast<std::int8_t>(f.data[4]);
    parts |= part::tpdo2;
    return DecodeResult::ok;
  }
  return DecodeResult::not_feedback;
}

}  // namespace ergolift::can::pdo
