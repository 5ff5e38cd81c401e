#pragma once
// CANopen (CiA 301) communication objects used by the drives: NMT, SYNC, EMCY, heartbeat,
// and the COB-IDs of the predefined connection set.

#include <cstdint>

#include "ergolift/can/frame.hpp"

namespace ergolift::can::canopen {

inline constexpr std::uint8_t kMaxNodeId = 127;

// Predefined connection set (function code + node id).
inline constexpr std::uint32_t kNmtCobId = 0x000;
inline constexpr std::uint32_t kSyncCobId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;
inline constexpr std::uint32_t kRpdo1Base = 0x200;
inline constexpr std::uint32_t kTpdo2Base = 0x280;
inline constexpr std::uint32_t kRpdo2Base = 0x300;
inline constexpr std::uint32_t kSdoTxBase = 0x580;
inline constexpr std::uint32_t kSdoRxBase = 0x600;
inline constexpr std::uint32_t kHeartbeatBase = 0x700;

// Function code (upper 4 of the 11 bits) and node id (lower 7) of a COB-ID.
constexpr std::uint32_t function_of(std::uint32_t cob_id) noexcept { return cob_id & 0x780; }
constexpr std::uint8_t node_of(std::uint32_t cob_id) noexcept {
  return static_cast<std::uint8_t>(cob_id & 0x7F);
}
constexpr bool is_valid_node(std::uint32_t node) noexcept {
  return node >= 1 && node <= kMaxNodeId;
}

// NMT commands (first byte of the NMT frame).
enum class NmtCommand : std::uint8_t {
  start = 0x01,
  stop = 0x02,
  enter_pre_operational = 0x80,
  reset_node = 0x81,
  reset_communication = 0x82,
};

// NMT states as a heartbeat reports them.
enum class NmtState : std::uint8_t {
  boot_up = 0x00,
  stopped = 0x04,
  operational = 0x05,
  pre_operational = 0x7F,
  unknown = 0xFF,  // not a CiA 301 value: nothing heard yet, or an invalid byte
};

constexpr NmtState nmt_state_of(std::uint8_t byte) noexcept {
  switch (byte & 0x7F) {  // bit 7 is the toggle bit of node guarding
    case 0x00: return NmtState::boot_up;
    case 0x04: return NmtState::stopped;
    case 0x05: return NmtState::operational;
    case 0x7F: return NmtState::pre_operational;
    default: return NmtState::unknown;
  }
}

constexpr const char* to_string(NmtState s) noexcept {
  switch (s) {
    case NmtState::boot_up: return "boot-up";
    case NmtState::stopped: return "stopped";
    case NmtState::operational: return "operational";
    case NmtState::pre_operational: return "pre-operational";
    case NmtState::unknown: return "unknown";
  }
  return "unknown";
}

// node 0 addresses every node.
constexpr Frame nmt_frame(NmtCommand command, std::uint8_t node) noexcept {
  Frame f;
  f.id = kNmtCobId;
  f.length = 2;
  f.data[0] = static_cast<std::uint8_t>(command);
  f.data[1] = node;
  return f;
}

// SYNC without counter (length 0) or with a counter 1..240 (length 1).
constexpr Frame sync_frame(std::uint8_t counter = 0) noexcept {
  Frame f;
  f.id = kSyncCobId;
  if (counter != 0) {
    f.length = 1;
    f.data[0] = counter;
  }
  return f;
}

constexpr Frame heartbeat_frame(std::uint8_t node, NmtState state) noexcept {
  Frame f;
  f.id = kHeartbeatBase + node;
  f.length = 1;
  f.data[0] = static_cast<std::uint8_t>(state);
  return f;
}

// Emergency object: error code (0x0000 = error reset / no error), error register 0x1001,
// five manufacturer-specific bytes.
struct Emergency {
  std::uint16_t error_code = 0;
  std::uint8_t error_register = 0;
  std::uint8_t manufacturer[5] = {0, 0, 0, 0, 0};
};

constexpr Frame emcy_frame(std::uint8_t node, const Emergency& e) noexcept {
  Frame f;
  f.id = kEmcyBase + node;
  f.length = 8;
  put_u16(&f.data[0], e.error_code);
  f.data[2] = e.error_register;
  for (int i = 0; i < 5; ++i) f.data[3 + i] = e.manufacturer[i];
  return f;
}

// False when the frame is too short to be an emergency object.
constexpr bool decode_emcy(const Frame& f, Emergency& out) noexcept {
  if (f.length != 8) return false;
  out.error_code = get_u16(&f.data[0]);
  out.error_register = f.data[2];
  for (int i = 0; i < 5; ++i) out.manufacturer[i] = f.data[3 + i];
  return true;
}

}  // namespace ergolift::can::canopen
