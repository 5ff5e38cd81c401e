#include "ergolift/platform/bus_plan.hpp"

#include <cmath>
#include <cstdio>

namespace ergolift::platform {
namespace {

double worst_stuff_bits(double stuffed_bits) { return std::floor((stuffed_bits - 1.0) / 4.0); }

}  // namespace

FrameBits classic_frame_bits(std::size_t bytes, BitStuffing stuffing) {
  const double n = static_cast<double>(bytes);
  FrameBits bits;
  bits.nominal = 47.0 + 8.0 * n;
  if (stuffing == BitStuffing::worst_case) bits.nominal += worst_stuff_bits(34.0 + 8.0 * n);
  return bits;
}

FrameBits fd_frame_bits(std::size_t bytes, bool bit_rate_switch, BitStuffing stuffing) {
  const double n = static_cast<double>(bytes);
  constexpr double kArbitration = 17.0;  // SOF, 11-bit id, RRS, IDE, FDF, res, BRS
  constexpr double kTail = 13.0;         // CRC delimiter, ACK, ACK delimiter, EOF, IFS
  const bool crc21 = bytes > 16;
  const double crc = crc21 ? 21.0 : 17.0;
  const double fixed_stuff = crc21 ? 7.0 : 6.0;
  double arbitration = kArbitration + kTail;
  double data = 5.0 + 8.0 * n + 4.0 + crc + fixed_stuff;
  if (stuffing == BitStuffing::worst_case) {
    const double dynamic = worst_stuff_bits(kArbitration + 5.0 + 8.0 * n);
    const double in_arbitration = worst_stuff_bits(kArbitration);
    arbitration += in_arbitration;
    data += dynamic - in_arbitration;
  }
  FrameBits bits;
  if (bit_rate_switch) {
    bits.nominal = arbitration;
    bits.data = data;
  } else {
    bits.nominal = arbitration + data;
  }
  return bits;
}

double frame_seconds(const FrameBits& bits, double bitrate, double data_bitrate) {
  return bits.nominal / bitrate + (bits.data > 0.0 ? bits.data / data_bitrate : 0.0);
}

BusPlan compute_bus_plan(const DrivesConfig& c) {
  BusPlan plan;
  plan.cycle_seconds = 1.0 / c.loop_rate;
  plan.limit = c.load_limit;
  for (std::size_t b = 0; b < c.buses.size(); ++b) {
    const BusConfig& bus = c.buses[b];
    BusLoad load;
    load.name = bus.name;
    for (const auto& j : c.joints) load.drives += j.bus == b ? 1 : 0;
    const double n = static_cast<double>(load.drives);
    const bool fd = bus.kind == can::pdo::BusKind::canfd;
    auto add = [&](const char* what, double per_cycle, std::size_t bytes, bool is_fd) {
      if (per_cycle <= 0.0) return;
      const FrameBits bits = is_fd ? fd_frame_bits(bytes, true, c.bit_stuffing)
                                   : classic_frame_bits(bytes, c.bit_stuffing);
      FrameLoad f{what, per_cycle, bytes, is_fd, frame_seconds(bits, bus.bitrate, bus.data_bitrate)};
      load.busy_seconds += f.per_cycle * f.seconds_each;
      load.frames.push_back(f);
    };
    add("SYNC", 1.0, 0, false);
    if (fd && bus.pack_commands) {
      if (load.drives > 0)
        add("packed commands", 1.0, can::fd_length_for(load.drives * can::pdo::kCommandBytes), true);
    } else {
      add("RPDO1 (command)", n, can::pdo::kCommandBytes, fd);
    }
    if (fd) {
      add("TPDO1 (feedback)", n, can::pdo::kFdTpdo1Bytes, true);
    } else {
      add("TPDO1 (statusword, position, torque)", n, can::pdo::kClassicTpdo1Bytes, false);
      add("TPDO2 (velocity, mode)", n, can::pdo::kClassicTpdo2Bytes, false);
    }
    add("heartbeat", n * plan.cycle_seconds / c.heartbeat_period, 1, false);
    load.load = load.busy_seconds / plan.cycle_seconds;
    plan.buses.push_back(load);
  }
  return plan;
}

bool check_bus_plan(const DrivesConfig& c, const BusPlan& plan, std::string& error) {
  for (std::size_t b = 0; b < plan.buses.size(); ++b) {
    const BusLoad& l = plan.buses[b];
    if (l.load <= plan.limit) continue;
    const BusConfig& bus = c.buses[b];
    char text[512];
    if (bus.kind == can::pdo::BusKind::canfd)
      std::snprintf(text, sizeof text,
                    "%s:%d: drives.buses[%s]: load %.1f %% of the %.3g ms cycle exceeds "
                    "load_limit %.1f %% (%zu drives, canfd %.0f/%.0f bit/s, pack_commands %s); "
                    "move drives to another bus, pack commands or raise data_bitrate",
                    c.path.c_str(), bus.line, bus.name.c_str(), 100.0 * l.load,
                    1000.0 * plan.cycle_seconds, 100.0 * plan.limit, l.drives, bus.bitrate,
                    bus.data_bitrate, bus.pack_commands ? "true" : "false");
    else
      std::snprintf(text, sizeof text,
                    "%s:%d: drives.buses[%s]: load %.1f %% of the %.3g ms cycle exceeds "
                    "load_limit %.1f %% (%zu drives, classic CAN %.0f bit/s); move drives to "
                    "another bus or use CAN FD",
                    c.path.c_str(), bus.line, bus.name.c_str(), 100.0 * l.load,
                    1000.0 * plan.cycle_seconds, 100.0 * plan.limit, l.drives, bus.bitrate);
    error = text;
    return false;
  }
  return true;
}

std::string format_bus_plan(const DrivesConfig& c, const BusPlan& plan) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "bus plan: %.0f Hz loop (%.3g ms cycle), limit %.1f %%, %s bit stuffing\n",
                c.loop_rate, 1000.0 * plan.cycle_seconds, 100.0 * plan.limit,
                c.bit_stuffing == BitStuffing::worst_case ? "worst-case" : "no");
  out += line;
  for (std::size_t b = 0; b < plan.buses.size(); ++b) {
    const BusLoad& l = plan.buses[b];
    const BusConfig& bus = c.buses[b];
    std::snprintf(line, sizeof line, "%-10s %-6s %-5s %7.0f/%-7.0f %2zu drives  %6.1f us  %5.1f %%%s\n",
                  bus.name.c_str(), bus.interface.c_str(),
                  bus.kind == can::pdo::BusKind::canfd ? "canfd" : "can", bus.bitrate,
                  bus.data_bitrate, l.drives, 1e6 * l.busy_seconds, 100.0 * l.load,
                  l.load > plan.limit ? "  OVER LIMIT" : "");
    out += line;
    for (const auto& f : l.frames) {
      std::snprintf(line, sizeof line, "    %-38s %6.3f x %2zu B %-5s %6.2f us\n", f.what.c_str(),
                    f.per_cycle, f.bytes, f.fd ? "FD" : "CAN", 1e6 * f.seconds_each);
      out += line;
    }
  }
  return out;
}

}  // namespace ergolift::platform
