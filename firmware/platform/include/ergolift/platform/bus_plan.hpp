#pragma once
// Bus load of a drives configuration: the time each bus is busy in one control cycle.
//
// Per cycle and bus: one SYNC (classic frame, no data), the command frame(s) (one RPDO1 of
// 5 bytes per drive, or one packed CAN FD frame), the feedback TPDOs of every drive
// (classic: 8 + 5 bytes; CAN FD: 16 bytes), and the drives' heartbeats spread over the
// cycles of a heartbeat period. NMT (start-up only) and EMCY (events) are not cyclic and
// are left out. 11-bit identifiers throughout.
//
// Frame lengths in bits, including the 3-bit intermission:
//   classic:  47 + 8n, plus dynamic stuff bits over SOF..CRC (34 + 8n bits)
//   CAN FD:   arbitration phase at the nominal bitrate: 17 bits (SOF..BRS) + 13 (CRC
//             delimiter, ACK, ACK delimiter, EOF, intermission); data phase at the data
//             bitrate (nominal without BRS): ESI + DLC (5) + 8n + stuff count (4) + CRC
//             (17 up to 16 bytes, 21 above) + fixed stuff bits (6 or 7); dynamic stuff
//             bits over SOF..data, the first 4 of them counted in the arbitration phase.
//   Dynamic stuff bits: worst case floor((L - 1) / 4) for L stuffed bits, or none.
// With worst-case stuffing one 8-byte classic frame takes 135 bit times (7.4 frames per
// millisecond at 1 Mbit/s); without stuff bits 111 (9.0 per millisecond).

#include <cstddef>
#include <string>
#include <vector>

#include "ergolift/platform/drives_config.hpp"

namespace ergolift::platform {

// Bits of one frame with `bytes` of data: those at the nominal and at the data bitrate.
struct FrameBits {
  double nominal = 0.0;
  double data = 0.0;
};
FrameBits classic_frame_bits(std::size_t bytes, BitStuffing stuffing);
FrameBits fd_frame_bits(std::size_t bytes, bool bit_rate_switch, BitStuffing stuffing);
double frame_seconds(const FrameBits& bits, double bitrate, double data_bitrate);

struct FrameLoad {
  std::string what;          // "SYNC", "RPDO1", "packed commands", "TPDO1", ...
  double per_cycle = 0.0;    // frames per cycle (fractional for heartbeats)
  std::size_t bytes = 0;
  bool fd = false;
  double seconds_each = 0.0;
};

struct BusLoad {
  std::string name;
  std::size_t drives = 0;
  double busy_seconds = 0.0;  // per cycle
  double load = 0.0;          // busy_seconds / cycle time
  std::vector<FrameLoad> frames;
};

struct BusPlan {
  double cycle_seconds = 0.0;
  double limit = 0.0;
  std::vector<BusLoad> buses;  // in the configuration's order
};

BusPlan compute_bus_plan(const DrivesConfig& config);

// False and one line naming the file, the bus (its line) and the load when a bus is above
// the limit, e.g. "paper.yaml:14: drives.buses[left_leg]: load 79.4 % ...".
bool check_bus_plan(const DrivesConfig& config, const BusPlan& plan, std::string& error);

// A human-readable table of the plan (several lines).
std::string format_bus_plan(const DrivesConfig& config, const BusPlan& plan);

}  // namespace ergolift::platform
