#pragma once
// Status values of the CAN side. The numbers are part of the interface (telemetry, logs):
// never renumber.

#include <array>
#include <cstddef>
#include <cstdint>

namespace ergolift::can {

// Result of one transport operation.
enum class TransportStatus : std::uint8_t {
  ok = 0,
  empty = 1,          // receive: nothing waiting
  would_block = 2,    // send: the queue is full, the frame was not sent
  frame_too_long = 3, // send: the frame does not fit the channel (CAN FD on a classic bus)
  bad_channel = 4,    // no channel with that index
  not_open = 5,
  io_error = 6,       // the OS refused (errno is kept by the backend)
  end_of_trace = 7,   // replay: every recorded frame has been delivered
};

constexpr const char* to_string(TransportStatus s) noexcept {
  switch (s) {
    case TransportStatus::ok: return "ok";
    case TransportStatus::empty: return "empty";
    case TransportStatus::would_block: return "would block";
    case TransportStatus::frame_too_long: return "frame too long for the channel";
    case TransportStatus::bad_channel: return "bad channel";
    case TransportStatus::not_open: return "not open";
    case TransportStatus::io_error: return "I/O error";
    case TransportStatus::end_of_trace: return "end of trace";
  }
  return "unknown";
}

// Conditions of one joint's drive, as bits of DriveMaster::joint(j).conditions. Several
// can hold at once; the controller's supervisor decides what to do with them.
namespace condition {
inline constexpr std::uint16_t feedback_missing = 0x0001;  // no complete TPDO set for N cycles
inline constexpr std::uint16_t heartbeat_lost = 0x0002;    // no heartbeat within the timeout
inline constexpr std::uint16_t emergency = 0x0004;         // EMCY with a non-zero error code
inline constexpr std::uint16_t bus_off = 0x0008;           // the joint's bus is off
inline constexpr std::uint16_t error_passive = 0x0010;     // the joint's bus is error passive
inline constexpr std::uint16_t drive_fault = 0x0020;       // CiA 402 fault or fault reaction
inline constexpr std::uint16_t not_operational = 0x0040;   // NMT state is not operational
inline constexpr std::uint16_t not_enabled = 0x0080;       // CiA 402 state is not operation enabled
inline constexpr std::uint16_t wrong_length = 0x0100;      // this cycle: a frame with a wrong DLC
inline constexpr std::uint16_t out_of_order = 0x0200;      // this cycle: a frame older than the last
// Conditions that make the joint's status a fault (its feedback or command is unusable).
inline constexpr std::uint16_t faults =
    feedback_missing | heartbeat_lost | emergency | bus_off | drive_fault;
}  // namespace condition

// One summary per joint for the controller.
enum class JointStatus : std::uint8_t {
  ok = 0,        // operation enabled, no fault condition (see JointFeedback::fresh)
  enabling = 1,  // on its way to operation enabled, nothing wrong
  disabled = 2,  // not enabled and not asked to be
  fault = 3,     // a condition::faults bit holds
};

constexpr const char* to_string(JointStatus s) noexcept {
  switch (s) {
    case JointStatus::ok: return "ok";
    case JointStatus::enabling: return "enabling";
    case JointStatus::disabled: return "disabled";
    case JointStatus::fault: return "fault";
  }
  return "unknown";
}

// What the master saw, in the order it saw it.
enum class EventKind : std::uint8_t {
  unknown_id = 1,         // value: the identifier (counted, frame ignored)
  wrong_length = 2,       // value: identifier << 8 | length
  out_of_order = 3,       // value: identifier
  feedback_missing = 4,   // value: cycles without feedback
  heartbeat_lost = 5,     // value: 0
  emergency = 6,          // value: error register << 16 | error code
  emergency_cleared = 7,  // value: 0
  bus_off = 8,            // value: error class bits
  bus_restarted = 9,      // value: error class bits
  error_passive = 10,     // value: controller error byte
  drive_fault = 11,       // value: statusword
  nmt_state = 12,         // value: the new NMT state byte
  recovered = 13,         // value: the condition bits that cleared
};

constexpr const char* to_string(EventKind k) noexcept {
  switch (k) {
    case EventKind::unknown_id: return "unknown id";
    case EventKind::wrong_length: return "wrong length";
    case EventKind::out_of_order: return "out of order";
    case EventKind::feedback_missing: return "feedback missing";
    case EventKind::heartbeat_lost: return "heartbeat lost";
    case EventKind::emergency: return "emergency";
    case EventKind::emergency_cleared: return "emergency cleared";
    case EventKind::bus_off: return "bus off";
    case EventKind::bus_restarted: return "bus restarted";
    case EventKind::error_passive: return "error passive";
    case EventKind::drive_fault: return "drive fault";
    case EventKind::nmt_state: return "NMT state";
    case EventKind::recovered: return "recovered";
  }
  return "unknown";
}

inline constexpr std::uint8_t kNoJoint = 0xFF;

struct Event {
  EventKind kind = EventKind::unknown_id;
  std::uint8_t bus = 0;
  std::uint8_t joint = kNoJoint;  // index in the master's joint list, kNoJoint if none
  std::uint8_t node = 0;
  std::uint32_t value = 0;
  std::uint64_t cycle = 0;
};

// Fixed-capacity FIFO of events; the oldest are kept when full and the rest counted.
template <std::size_t Capacity>
class EventQueue {
 public:
  void push(const Event& e) noexcept {
    if (size_ == Capacity) {
      ++dropped_;
      return;
    }
    events_[(head_ + size_) % Capacity] = e;
    ++size_;
  }
  bool pop(Event& out) noexcept {
    if (size_ == 0) return false;
    out = events_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  void clear() noexcept { head_ = size_ = 0; }

 private:
  std::array<Event, Capacity> events_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t dropped_ = 0;
};

}  // namespace ergolift::can
