#pragma once
// can-utils' `candump -l` log format, for recording and replaying traces:
//
//   (1700000000.123456) can0 181#2700E8030000F401        classic, 11-bit id (3 hex digits)
//   (1700000000.123457) can0 12345678#00                 29-bit id (8 hex digits)
//   (1700000000.123458) can1 181##127000000000000000...  CAN FD: "##", flags nibble, data
//   (1700000000.123459) can0 123#R                       remote request (optional length digit)
//   (1700000000.123460) can0 20000040#0000000000000000   error frame (CAN_ERR_FLAG in the id)
//   (1700000000.123461) can0 181#2700E8030000F401 R      direction suffix (asc2log, python-can:
//                                                        R received, T transmitted), read and dropped
//
// Upper-case hex, seconds with 10 digits (zero-padded), microseconds with 6, interface
// names right-aligned to the longest one, as candump writes them. The CAN FD flags nibble
// is CANFD_BRS (1) | CANFD_ESI (2) | CANFD_FDF (4, written by newer kernels; kept as
// frame_flag-independent `fdf_marker` so a rewrite is byte-identical).
//
// Reading and writing are setup / offline work (they allocate); ReplayTransport then
// serves a loaded trace without allocating.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "ergolift/platform/transport.hpp"

namespace ergolift::platform {

struct CandumpLog {
  std::vector<std::string> interfaces;  // channel index -> interface name
  std::vector<can::Frame> frames;       // frame.bus indexes `interfaces`
  std::vector<std::uint8_t> fdf_marker; // per frame: 1 when the flags nibble had CANFD_FDF

  // Channel index of an interface name, added when new.
  std::uint8_t channel(std::string_view name);
};

// One line (no newline) for a frame; `width` right-aligns the interface name.
std::string format_candump_line(const can::Frame& frame, std::string_view interface,
                                std::size_t width = 0, bool fdf_marker = false);

// Parses one line. On failure returns false and sets `error` to what is wrong (without the
// file and line, which the caller adds).
bool parse_candump_line(std::string_view line, can::Frame& frame, std::string& interface,
                        bool& fdf_marker, std::string& error);

// Reads a whole log. On failure returns false and sets `error` to one line
// "<path>:<line>: <what> in '<text>'".
bool read_candump(const std::string& path, CandumpLog& log, std::string& error);
// Parses log text already in memory (`path` only names it in errors).
bool parse_candump(std::string_view text, const std::string& path, CandumpLog& log,
                   std::string& error);
// The whole log as text, one line per frame, in order.
std::string format_candump(const CandumpLog& log);
// A log on a clock of its own (a simulation's or a replay's, starting at 0) is moved to the
// epoch when a program writes it as a trace: can-utils' log2asc reads a first stamp of 0 s
// as "no start yet", prints its header before every frame and stamps every frame 0.
// True when the first frame is stamped before 2001-09-09 (10^9 s), which no bus saw.
bool on_own_clock(const CandumpLog& log);
// The whole seconds of CLOCK_REALTIME now, in nanoseconds.
std::int64_t epoch_now_ns();
// Adds offset_ns to every frame's stamp.
void shift_timestamps(CandumpLog& log, std::int64_t offset_ns);

// Writes through a temporary file and a rename (no partial output on failure).
bool write_candump(const std::string& path, const CandumpLog& log, std::string& error);

// Serves a recorded trace as a transport. Frames come out in file order once the replay
// clock has reached their time (relative to the first frame); frames sent to it are kept
// (with the replay time as timestamp) for checking. Frames out of time order in the trace
// are served in file order; the master detects and reports them.
class ReplayTransport final : public Transport {
 public:
  explicit ReplayTransport(CandumpLog log, std::size_t sent_capacity = 1 << 16);
  [[nodiscard]] std::size_t channel_count() const noexcept override {
    return log_.interfaces.size();
  }
  can::TransportStatus send(const can::Frame& frame) noexcept override;
  can::TransportStatus receive(can::Frame& frame) noexcept override;

  // Sets the replay clock: nanoseconds since the first frame of the trace.
  void advance_to(std::int64_t elapsed_ns) noexcept { elapsed_ns_ = elapsed_ns; }
  [[nodiscard]] bool finished() const noexcept { return next_ >= log_.frames.size(); }
  [[nodiscard]] const CandumpLog& trace() const noexcept { return log_; }
  // What was sent, as a log with the trace's interfaces.
  [[nodiscard]] const CandumpLog& sent() const noexcept { return sent_; }
  [[nodiscard]] std::uint64_t sent_dropped() const noexcept { return sent_dropped_; }

 private:
  CandumpLog log_;
  CandumpLog sent_;
  std::size_t sent_capacity_;
  std::size_t next_ = 0;
  std::int64_t start_ns_ = 0;
  std::int64_t elapsed_ns_ = 0;
  std::uint64_t sent_dropped_ = 0;
};

// Records every frame sent and received through another transport, for write_candump()
// afterwards. The log's room is reserved up front (`capacity` frames): recording never
// allocates; frames beyond it are counted, not kept. Sent frames without a timestamp are
// stamped with CLOCK_REALTIME, as candump would see them on the bus.
class RecordingTransport final : public Transport {
 public:
  RecordingTransport(Transport& inner, std::vector<std::string> interfaces,
                     std::size_t capacity = 1 << 20);
  [[nodiscard]] std::size_t channel_count() const noexcept override {
    return inner_.channel_count();
  }
  can::TransportStatus send(const can::Frame& frame) noexcept override;
  can::TransportStatus receive(can::Frame& frame) noexcept override;
  [[nodiscard]] const CandumpLog& log() const noexcept { return log_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }

 private:
  void record(const can::Frame& frame) noexcept;
  Transport& inner_;
  CandumpLog log_;
  std::size_t capacity_;
  std::uint64_t dropped_ = 0;
};

}  // namespace ergolift::platform
