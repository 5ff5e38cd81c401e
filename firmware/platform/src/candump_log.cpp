#include "ergolift/platform/candump_log.hpp"

#include <algorithm>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "ergolift/scenario/atomic_file.hpp"

namespace ergolift::platform {
namespace {

constexpr char kHex[] = "0123456789ABCDEF";
constexpr std::uint32_t kErrFlag = 0x20000000u;  // CAN_ERR_FLAG as candump prints it

int nibble(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  return -1;
}

void put_hex(std::string& s, std::uint32_t value, int digits) {
  for (int i = digits - 1; i >= 0; --i) s.push_back(kHex[(value >> (4 * i)) & 0xF]);
}

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace

std::uint8_t CandumpLog::channel(std::string_view name) {
  for (std::size_t i = 0; i < interfaces.size(); ++i)
    if (interfaces[i] == name) return static_cast<std::uint8_t>(i);
  interfaces.emplace_back(name);
  return static_cast<std::uint8_t>(interfaces.size() - 1);
}

std::string format_candump_line(const can::Frame& f, std::string_view interface,
                                std::size_t width, bool fdf_marker) {
  std::string s;
  s.reserve(48 + 2 * f.length);
  const std::int64_t us = f.timestamp_ns / 1000;
  char stamp[40];
  std::snprintf(stamp, sizeof stamp, "(%010lld.%06lld) ", static_cast<long long>(us / 1'000'000),
                static_cast<long long>(us % 1'000'000));
  s += stamp;
  for (std::size_t i = interface.size(); i < width; ++i) s.push_back(' ');
  s += interface;
  s.push_back(' ');
  if (f.is_error()) {
    put_hex(s, (f.id & 0x1FFFFFFFu) | kErrFlag, 8);
  } else if (f.is_extended()) {
    put_hex(s, f.id & 0x1FFFFFFFu, 8);
  } else {
    put_hex(s, f.id & 0x7FFu, 3);
  }
  s.push_back('#');
  if (!f.is_fd() && f.is_remote()) {
    s.push_back('R');
    if (f.length > 0 && f.length <= 8) s.push_back(kHex[f.length]);
    return s;
  }
  if (f.is_fd()) {
    int flags = 0;
    if ((f.flags & can::frame_flag::bit_rate_switch) != 0) flags |= 1;
    if ((f.flags & can::frame_flag::error_state) != 0) flags |= 2;
    if (fdf_marker) flags |= 4;
    s.push_back('#');
    s.push_back(kHex[flags]);
  }
  for (std::size_t i = 0; i < f.length; ++i) put_hex(s, f.data[i], 2);
  return s;
}

namespace {

// "(seconds.microseconds)": the frame's time in nanoseconds since the epoch.
bool parse_timestamp(std::string_view line, can::Frame& f, std::size_t& close, std::string& error) {
  if (line.empty() || line.front() != '(') {
    error = "expected '(seconds.microseconds)' at the start";
    return false;
  }
  close = line.find(')');
  const std::size_t dot = line.find('.');
  if (close == std::string_view::npos || dot == std::string_view::npos || dot > close) {
    error = "expected '(seconds.microseconds)' at the start";
    return false;
  }
  const std::string_view sec = line.substr(1, dot - 1);
  const std::string_view usec = line.substr(dot + 1, close - dot - 1);
  if (!all_digits(sec) || sec.size() > 12 || !all_digits(usec) || usec.size() != 6) {
    error = "timestamp must be (seconds.microseconds) with 6 digits of microseconds";
    return false;
  }
  // Nanoseconds since the epoch must fit an int64 (up to the year 2262).
  if (sec.size() > 10 || std::stoll(std::string(sec)) > 9'223'372'035LL) {
    error = "timestamp seconds above 9223372035";
    return false;
  }
  const long long s = std::stoll(std::string(sec));
  const long long u = std::stoll(std::string(usec));
  f.timestamp_ns = (s * 1'000'000 + u) * 1000;
  return true;
}

// The identifier before '#': 3 hex digits (11 bits) or 8 (29 bits, or an error frame).
bool parse_identifier(std::string_view frame, std::size_t hash, can::Frame& f, std::string& error) {
  if (hash != 3 && hash != 8) {
    error = "identifier must have 3 (11-bit) or 8 (29-bit) hex digits before '#'";
    return false;
  }
  std::uint32_t id = 0;
  for (std::size_t i = 0; i < hash; ++i) {
    const int n = nibble(frame[i]);
    if (n < 0) {
      error = "identifier is not hexadecimal";
      return false;
    }
    id = (id << 4) | static_cast<std::uint32_t>(n);
  }
  if (hash == 3) {
    if (id > 0x7FF) {
      error = "11-bit identifier above 7FF";
      return false;
    }
    f.id = id;
  } else if ((id & kErrFlag) != 0) {
    f.flags |= can::frame_flag::error;
    f.id = id & 0x1FFFFFFFu;
  } else {
    if (id > 0x1FFFFFFFu) {
      error = "29-bit identifier above 1FFFFFFF";
      return false;
    }
    f.flags |= can::frame_flag::extended;
    f.id = id;
  }
  return true;
}

// "R" or "R<length>" after '#': a remote request.
bool parse_remote(std::string_view rest, can::Frame& f, std::string& error) {
  if (f.is_error()) {
    error = "an error frame cannot be a remote request";
    return false;
  }
  f.flags |= can::frame_flag::remote;
  if (rest.size() == 2 && rest[1] >= '0' && rest[1] <= '8') {
    f.length = static_cast<std::uint8_t>(rest[1] - '0');
  } else if (rest.size() != 1) {
    error = "remote request must be 'R' or 'R' and a length digit 0..8";
    return false;
  }
  return true;
}

// "#<flags>" after '#': CAN FD, its flags digit consumed from `rest`.
bool parse_fd_flags(std::string_view& rest, can::Frame& f, bool& fdf_marker, std::string& error) {
  if (f.is_error()) {
    error = "an error frame cannot be CAN FD";
    return false;
  }
  if (rest.size() < 2 || nibble(rest[1]) < 0 || nibble(rest[1]) > 7) {
    error = "CAN FD frame needs a flags digit 0..7 after '##'";
    return false;
  }
  const int flags = nibble(rest[1]);
  f.flags |= can::frame_flag::fd;
  if ((flags & 1) != 0) f.flags |= can::frame_flag::bit_rate_switch;
  if ((flags & 2) != 0) f.flags |= can::frame_flag::error_state;
  fdf_marker = (flags & 4) != 0;
  rest.remove_prefix(2);
  return true;
}

// The data bytes: pairs of hex digits, '.' between bytes allowed.
bool parse_data(std::string_view rest, can::Frame& f, std::string& error) {
  const std::size_t max = f.is_fd() ? can::kFdMaxLength : can::kClassicMaxLength;
  std::size_t length = 0;
  for (std::size_t i = 0; i < rest.size();) {
    if (rest[i] == '.') {
      ++i;
      continue;
    }
    if (rest[i] == '_') {
      error = "classic CAN data length codes above 8 ('_' suffix) are not supported";
      return false;
    }
    if (i + 1 >= rest.size() || nibble(rest[i]) < 0 || nibble(rest[i + 1]) < 0) {
      error = "data must be pairs of hex digits";
      return false;
    }
    if (length >= max) {
      error = f.is_fd() ? "more than 64 data bytes" : "more than 8 data bytes in a classic frame";
      return false;
    }
    f.data[length++] = static_cast<std::uint8_t>(nibble(rest[i]) * 16 + nibble(rest[i + 1]));
    i += 2;
  }
  if (f.is_fd() && !can::is_valid_fd_length(length)) {
    error = "CAN FD length " + std::to_string(length) +
            " is not one of 0..8, 12, 16, 20, 24, 32, 48, 64";
    return false;
  }
  f.length = static_cast<std::uint8_t>(length);
  return true;
}

}  // namespace

bool parse_candump_line(std::string_view line, can::Frame& f, std::string& interface,
                        bool& fdf_marker, std::string& error) {
  f = can::Frame{};
  fdf_marker = false;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  std::size_t close = 0;
  if (!parse_timestamp(line, f, close, error)) return false;
  std::size_t p = close + 1;
  if (p >= line.size() || line[p] != ' ') {
    error = "expected a space after the timestamp";
    return false;
  }
  while (p < line.size() && line[p] == ' ') ++p;
  const std::size_t name_end = line.find(' ', p);
  if (name_end == std::string_view::npos || name_end == p) {
    error = "expected an interface name and a frame";
    return false;
  }
  interface.assign(line.substr(p, name_end - p));
  std::string_view frame = line.substr(name_end + 1);
  while (!frame.empty() && frame.back() == ' ') frame.remove_suffix(1);
  // can-utils' asc2log and python-can end a line with the frame's direction, " R" (received)
  // or " T" (transmitted); the frame itself never holds a space.
  if (frame.size() > 2 && frame[frame.size() - 2] == ' ' &&
      (frame.back() == 'R' || frame.back() == 'T')) {
    frame.remove_suffix(2);
    while (!frame.empty() && frame.back() == ' ') frame.remove_suffix(1);
  }
  const std::size_t hash = frame.find('#');
  if (!parse_identifier(frame, hash, f, error)) return false;
  std::string_view rest = frame.substr(hash + 1);
  if (!rest.empty() && rest.front() == 'R') return parse_remote(rest, f, error);
  if (!rest.empty() && rest.front() == '#' && !parse_fd_flags(rest, f, fdf_marker, error)) return false;
  return parse_data(rest, f, error);
}

bool parse_candump(std::string_view text, const std::string& path, CandumpLog& log,
                   std::string& error) {
  CandumpLog result;
  std::size_t line_number = 0;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view line = text.substr(start, end - start);
    ++line_number;
    start = end + 1;
    if (line.empty()) continue;
    can::Frame frame;
    std::string interface;
    bool fdf = false;
    std::string what;
    if (!parse_candump_line(line, frame, interface, fdf, what)) {
      std::string shown(line.substr(0, 80));
      error = path + ":" + std::to_string(line_number) + ": " + what + " in '" + shown + "'";
      return false;
    }
    if (result.interfaces.size() == 255 &&
        std::find(result.interfaces.begin(), result.interfaces.end(), interface) ==
            result.interfaces.end()) {
      error = path + ":" + std::to_string(line_number) + ": more than 255 interfaces";
      return false;
    }
    frame.bus = result.channel(interface);
    result.frames.push_back(frame);
    result.fdf_marker.push_back(fdf ? 1 : 0);
  }
  log = std::move(result);
  return true;
}

bool read_candump(const std::string& path, CandumpLog& log, std::string& error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    error = path + ": cannot open the log for reading";
    return false;
  }
  std::ostringstream text;
  text << in.rdbuf();
  return parse_candump(text.str(), path, log, error);
}

std::string format_candump(const CandumpLog& log) {
  std::size_t width = 0;
  for (const auto& name : log.interfaces) width = std::max(width, name.size());
  std::string out;
  out.reserve(log.frames.size() * 48);
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    const can::Frame& f = log.frames[i];
    const std::string_view name =
        f.bus < log.interfaces.size() ? std::string_view(log.interfaces[f.bus]) : "?";
    const bool fdf = i < log.fdf_marker.size() && log.fdf_marker[i] != 0;
    out += format_candump_line(f, name, width, fdf);
    out.push_back('\n');
  }
  return out;
}

bool on_own_clock(const CandumpLog& log) {
  return !log.frames.empty() && log.frames.front().timestamp_ns < 1'000'000'000LL * 1'000'000'000LL;
}

std::int64_t epoch_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000;
}

void shift_timestamps(CandumpLog& log, std::int64_t offset_ns) {
  for (auto& f : log.frames) f.timestamp_ns += offset_ns;
}

bool write_candump(const std::string& path, const CandumpLog& log, std::string& error) {
  return ergolift::write_file_atomically(path, format_candump(log), error);
}

ReplayTransport::ReplayTransport(CandumpLog log, std::size_t sent_capacity)
    : log_(std::move(log)), sent_capacity_(sent_capacity) {
  sent_.interfaces = log_.interfaces;
  sent_.frames.reserve(sent_capacity_);
  sent_.fdf_marker.reserve(sent_capacity_);
  if (!log_.frames.empty()) start_ns_ = log_.frames.front().timestamp_ns;
}

can::TransportStatus ReplayTransport::send(const can::Frame& frame) noexcept {
  if (frame.bus >= log_.interfaces.size()) return can::TransportStatus::bad_channel;
  if (sent_.frames.size() >= sent_capacity_) {
    ++sent_dropped_;
    return can::TransportStatus::would_block;
  }
  can::Frame stamped = frame;
  stamped.timestamp_ns = start_ns_ + elapsed_ns_;
  sent_.frames.push_back(stamped);  // within the reserved capacity: no allocation
  sent_.fdf_marker.push_back(0);
  return can::TransportStatus::ok;
}

can::TransportStatus ReplayTransport::receive(can::Frame& frame) noexcept {
  if (next_ >= log_.frames.size()) return can::TransportStatus::end_of_trace;
  const can::Frame& f = log_.frames[next_];
  if (f.timestamp_ns - start_ns_ > elapsed_ns_) return can::TransportStatus::empty;
  frame = f;
  ++next_;
  return can::TransportStatus::ok;
}

RecordingTransport::RecordingTransport(Transport& inner, std::vector<std::string> interfaces,
                                       std::size_t capacity)
    : inner_(inner), capacity_(capacity) {
  log_.interfaces = std::move(interfaces);
  log_.frames.reserve(capacity_);
  log_.fdf_marker.reserve(capacity_);
}

void RecordingTransport::record(const can::Frame& frame) noexcept {
  if (log_.frames.size() >= capacity_) {
    ++dropped_;
    return;
  }
  log_.frames.push_back(frame);  // within the reserved capacity: no allocation
  log_.fdf_marker.push_back(0);
}

can::TransportStatus RecordingTransport::send(const can::Frame& frame) noexcept {
  const can::TransportStatus s = inner_.send(frame);
  if (s == can::TransportStatus::ok) {
    can::Frame stamped = frame;
    if (stamped.timestamp_ns == 0) {
      timespec ts{};
      clock_gettime(CLOCK_REALTIME, &ts);
      stamped.timestamp_ns = static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
    }
    record(stamped);
  }
  return s;
}

can::TransportStatus RecordingTransport::receive(can::Frame& frame) noexcept {
  const can::TransportStatus s = inner_.receive(frame);
  if (s == can::TransportStatus::ok) record(frame);
  return s;
}

}  // namespace ergolift::platform
