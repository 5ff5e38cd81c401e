#include "ergolift/rt/trace.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ergolift/can/canopen.hpp"
#include "ergolift/parse_number.hpp"
#include "ergolift/can/pdo.hpp"

namespace ergolift::rt {
namespace {

std::vector<std::string> split_commas(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

template <class Int>
bool parse_integer(const std::string& text, Int& v) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  const long long x = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE || x < 0) return false;
  v = static_cast<Int>(x);
  return true;
}

}  // namespace

bool read_cycles(const std::string& path, const std::vector<std::string>& names,
                 std::vector<CycleRow>& rows, std::string& error) {
  std::ifstream in(path);
  if (!in) {
    error = path + ": cannot open";
    return false;
  }
  rows.clear();
  std::string line;
  int line_number = 0;
  auto fail = [&](const std::string& what) {
    error = path + ":" + std::to_string(line_number) + ": " + what;
    rows.clear();
    return false;
  };
  if (!std::getline(in, line)) return fail("empty file, expected the header");
  ++line_number;
  const std::vector<std::string> header = split_commas(line);
  if (header.size() != names.size() + 3 || header[0] != "phase" || header[1] != "cycle" || header[2] != "now_ns")
    return fail("the header has " + std::to_string(header.size()) + " columns, this loop expects phase,cycle,now_ns and " +
                std::to_string(names.size()) + " sensor values (a trace of another scenario?)");
  for (std::size_t i = 0; i < names.size(); ++i)
    if (header[i + 3] != names[i])
      return fail("column " + std::to_string(i + 4) + " is '" + header[i + 3] + "', expected '" + names[i] + "'");
  std::uint64_t previous_cycle = 0;
  std::int64_t previous_now = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> cells = split_commas(line);
    if (cells.size() != header.size())
      return fail(std::to_string(cells.size()) + " columns, expected " + std::to_string(header.size()));
    CycleRow row;
    if (cells[0] == "hold") row.phase = Phase::hold;
    else if (cells[0] == "run") row.phase = Phase::run;
    else return fail("phase: '" + cells[0] + "' is neither hold nor run");
    if (!parse_integer(cells[1], row.cycle)) return fail("cycle: '" + cells[1] + "' is not a cycle number");
    if (!parse_integer(cells[2], row.now_ns)) return fail("now_ns: '" + cells[2] + "' is not a time in ns");
    if (!rows.empty() && (row.cycle <= previous_cycle || row.now_ns < previous_now))
      return fail("cycle " + cells[1] + " at " + cells[2] + " ns does not follow cycle " +
                  std::to_string(previous_cycle) + " at " + std::to_string(previous_now) + " ns");
    row.values.resize(names.size());
    for (std::size_t i = 0; i < names.size(); ++i)
      if (!parse_finite_number(cells[i + 3], row.values[i]))
        return fail(names[i] + ": '" + cells[i + 3] + "' is not a number");
    previous_cycle = row.cycle;
    previous_now = row.now_ns;
    rows.push_back(std::move(row));
  }
  if (rows.empty()) return fail("no cycles");
  return true;
}

std::string format_cycles(const std::vector<std::string>& names, const std::vector<CycleRow>& rows) {
  std::string out = "phase,cycle,now_ns";
  for (const auto& n : names) out += "," + n;
  out += "\n";
  for (const auto& r : rows) {
    out += r.phase == Phase::run ? "run," : "hold,";
    out += std::to_string(r.cycle) + "," + std::to_string(r.now_ns);
    for (double v : r.values) out += "," + number(v);
    out += "\n";
  }
  return out;
}

bool is_command_frame(const can::Frame& f) noexcept {
  if (f.is_extended() || f.is_error()) return false;
  if (f.id == can::canopen::kNmtCobId || f.id == can::canopen::kSyncCobId) return true;
  const std::uint32_t function = can::canopen::function_of(f.id);
  return function == can::canopen::kRpdo1Base || function == can::canopen::kRpdo2Base ||
         function == 0x400 || function == 0x500 || function == can::canopen::kSdoRxBase;
}

void split_trace(const platform::CandumpLog& bus, platform::CandumpLog& feedback,
                 platform::CandumpLog& commands) {
  feedback = platform::CandumpLog{};
  commands = platform::CandumpLog{};
  feedback.interfaces = commands.interfaces = bus.interfaces;
  for (std::size_t i = 0; i < bus.frames.size(); ++i) {
    platform::CandumpLog& to = is_command_frame(bus.frames[i]) ? commands : feedback;
    to.frames.push_back(bus.frames[i]);
    to.fdf_marker.push_back(i < bus.fdf_marker.size() ? bus.fdf_marker[i] : 0);
  }
}

CommandComparison compare_commands(const platform::CandumpLog& expected,
                                   const platform::CandumpLog& actual, int torque_tolerance) {
  CommandComparison c;
  c.expected = expected.frames.size();
  c.actual = actual.frames.size();
  auto describe = [](const platform::CandumpLog& log, std::size_t i) {
    const can::Frame& f = log.frames[i];
    return platform::format_candump_line(f, f.bus < log.interfaces.size() ? log.interfaces[f.bus] : "?");
  };
  auto mismatch = [&](std::size_t i, const std::string& what) {
    c.first_mismatch = "command frame " + std::to_string(i + 1) + ": " + what + ": expected '" +
                       describe(expected, i) + "', got '" + describe(actual, i) + "'";
  };
  const std::size_t n = std::min(c.expected, c.actual);
  for (std::size_t i = 0; i < n; ++i) {
    const can::Frame& e = expected.frames[i];
    const can::Frame& a = actual.frames[i];
    const std::string& e_if = e.bus < expected.interfaces.size() ? expected.interfaces[e.bus] : "";
    const std::string& a_if = a.bus < actual.interfaces.size() ? actual.interfaces[a.bus] : "";
    if (e_if != a_if || e.id != a.id || e.flags != a.flags || e.length != a.length) {
      mismatch(i, "interface, identifier, flags or length differ");
      return c;
    }
    if (e.timestamp_ns / 1000 != a.timestamp_ns / 1000) {  // candump keeps microseconds
      mismatch(i, "timestamps differ");
      return c;
    }
    const bool pdo = can::canopen::function_of(e.id) == can::canopen::kRpdo1Base;
    for (std::size_t b = 0; b < e.length; ++b) {
      const std::size_t in_slot = b % can::pdo::kCommandBytes;
      const bool torque = pdo && b + can::pdo::kCommandBytes - in_slot <= e.length && (in_slot == 2 || in_slot == 3);
      if (torque) {
        if (in_slot == 3) continue;
        const int d = std::abs(can::get_i16(&e.data[b]) - can::get_i16(&a.data[b]));
        c.torque_difference_max = std::max(c.torque_difference_max, d);
        if (d > torque_tolerance) {
          mismatch(i, "target torque differs by " + std::to_string(d) + " counts (tolerance " +
                          std::to_string(torque_tolerance) + ")");
          return c;
        }
      } else if (e.data[b] != a.data[b]) {
        mismatch(i, "byte " + std::to_string(b) + " differs");
        return c;
      }
    }
    ++c.compared;
  }
  if (c.expected != c.actual) {
    c.first_mismatch = "expected " + std::to_string(c.expected) + " command frames, got " + std::to_string(c.actual);
    return c;
  }
  c.match = true;
  return c;
}

}  // namespace ergolift::rt
