#pragma once
// CANopen master of the CiA 402 drives of all buses, in cyclic synchronous torque mode.
//
// One tick:
//   for every received frame:   master.receive(frame)       (frame.bus names the bus)
//   master.update(now_ns);      timeouts, states, conditions, feedback in SI units
//   controller reads master.joint(j), calls master.set_torque(j, tau)
//   for every bus b:            master.emit(b, frames); send the frames in order
// emit() writes, per bus: NMT start for drives that are not operational (while enabling,
// once every nmt_retry_cycles), the command RPDO(s), then SYNC. Drives latch the RPDO on
// the SYNC and answer with their TPDOs, which the next tick receives.
//
// configure() is setup; everything else is noexcept, allocation-free and O(joints).

#include <array>
#include <cstddef>
#include <cstdint>

#include "ergolift/can/canopen.hpp"
#include "ergolift/can/cia402.hpp"
#include "ergolift/can/frame.hpp"
#include "ergolift/can/pdo.hpp"
#include "ergolift/can/scaling.hpp"
#include "ergolift/can/status.hpp"

namespace ergolift::can {

struct BusSettings {
  pdo::BusKind kind = pdo::BusKind::can;
  bool pack_commands = false;  // CAN FD only: one command frame for every drive of the bus
  std::uint32_t packed_cob_id = pdo::kDefaultPackedCommandCobId;
};

struct DriveSettings {
  std::uint8_t bus = 0;
  std::uint8_t node = 0;  // 1..127
  JointScaling scaling{};
};

template <std::size_t MaxJoints, std::size_t MaxBuses>
struct MasterConfig {
  std::array<BusSettings, MaxBuses> buses{};
  std::size_t bus_count = 0;
  std::array<DriveSettings, MaxJoints> joints{};
  std::size_t joint_count = 0;
  std::uint32_t feedback_timeout_cycles = 3;  // feedback missing after this many cycles
  std::int64_t heartbeat_timeout_ns = 150'000'000;
  std::uint32_t nmt_retry_cycles = 100;
};

enum class ConfigStatus : std::uint8_t {
  ok = 0,
  too_many_joints = 1,
  too_many_buses = 2,
  bad_bus_index = 3,
  bad_node_id = 4,
  duplicate_node_id = 5,
  bad_scaling = 6,
  too_many_packed_drives = 7,  // more than 12 drives in one packed command frame
  packing_needs_canfd = 8,
  bad_timeout = 9,
};

constexpr const char* to_string(ConfigStatus s) noexcept {
  switch (s) {
    case ConfigStatus::ok: return "ok";
    case ConfigStatus::too_many_joints: return "too many joints";
    case ConfigStatus::too_many_buses: return "too many buses";
    case ConfigStatus::bad_bus_index: return "bad bus index";
    case ConfigStatus::bad_node_id: return "node id outside 1..127";
    case ConfigStatus::duplicate_node_id: return "node id used twice on one bus";
    case ConfigStatus::bad_scaling: return "bad scaling";
    case ConfigStatus::too_many_packed_drives: return "more than 12 drives in a packed frame";
    case ConfigStatus::packing_needs_canfd: return "command packing needs CAN FD";
    case ConfigStatus::bad_timeout: return "bad timeout";
  }
  return "unknown";
}

// What the controller reads for one joint after update().
struct JointFeedback {
  double position = 0.0;  // rad
  double velocity = 0.0;  // rad/s
  double torque = 0.0;    // N m, joint side
  std::uint16_t statusword = 0;
  cia402::State state = cia402::State::unknown;
  canopen::NmtState nmt = canopen::NmtState::unknown;
  std::uint16_t conditions = condition::not_operational | condition::not_enabled;
  std::uint16_t emergency_code = 0;  // last non-zero EMCY error code
  std::uint32_t cycles_without_feedback = 0;
  bool fresh = false;  // complete feedback arrived since the previous update
  JointStatus status = JointStatus::disabled;
};

struct BusCounters {
  std::uint64_t frames = 0;
  std::uint64_t unknown_ids = 0;
  std::uint32_t last_unknown_id = 0;
  std::uint64_t wrong_length = 0;
  std::uint64_t out_of_order = 0;
  std::uint64_t error_frames = 0;
  bool bus_off = false;
  bool error_passive = false;
};

template <std::size_t MaxJoints, std::size_t MaxBuses, std::size_t EventCapacity = 128>
class DriveMaster {
  static_assert(MaxJoints < kNoJoint, "joint indices are bytes");
  static_assert(MaxBuses <= 255, "bus indices are bytes");

 public:
  using Config = MasterConfig<MaxJoints, MaxBuses>;
  // NMT starts + one RPDO per drive + SYNC.
  static constexpr std::size_t kMaxFramesPerBus = 2 * MaxJoints + 1;
  using BusFrames = FrameBuffer<kMaxFramesPerBus>;

  [[nodiscard]] ConfigStatus configure(const Config& config) noexcept {
    if (config.joint_count > MaxJoints) return ConfigStatus::too_many_joints;
    if (config.bus_count > MaxBuses) return ConfigStatus::too_many_buses;
    if (config.feedback_timeout_cycles == 0 || config.heartbeat_timeout_ns <= 0)
      return ConfigStatus::bad_timeout;
    for (auto& table : joint_of_node_) table.fill(kNoJoint);
    std::array<std::size_t, MaxBuses> drives_on_bus{};
    for (std::size_t b = 0; b < config.bus_count; ++b)
      if (config.buses[b].pack_commands && config.buses[b].kind != pdo::BusKind::canfd)
        return ConfigStatus::packing_needs_canfd;
    for (std::size_t j = 0; j < config.joint_count; ++j) {
      const DriveSettings& d = config.joints[j];
      if (d.bus >= config.bus_count) return ConfigStatus::bad_bus_index;
      if (!canopen::is_valid_node(d.node)) return ConfigStatus::bad_node_id;
      if (joint_of_node_[d.bus][d.node] != kNoJoint) return ConfigStatus::duplicate_node_id;
      if (!d.scaling.valid()) return ConfigStatus::bad_scaling;
      joint_of_node_[d.bus][d.node] = static_cast<std::uint8_t>(j);
      bus_joints_[d.bus][drives_on_bus[d.bus]] = static_cast<std::uint8_t>(j);
      slot_[j] = static_cast<std::uint8_t>(drives_on_bus[d.bus]++);
    }
    for (std::size_t b = 0; b < config.bus_count; ++b)
      if (config.buses[b].pack_commands && drives_on_bus[b] > pdo::kMaxPackedDrives)
        return ConfigStatus::too_many_packed_drives;
    config_ = config;
    drives_on_bus_ = drives_on_bus;
    reset();
    return ConfigStatus::ok;
  }

  // Back to the state after configure(): nothing heard, not enabling.
  void reset() noexcept {
    for (auto& r : runtime_) r = Runtime{};
    for (auto& f : feedback_) f = JointFeedback{};
    for (auto& c : buses_) c = BusCounters{};
    last_timestamp_.fill(0);
    events_.clear();
    enable_ = false;
    quick_stop_ = false;
    started_ = false;
    cycle_ = 0;
  }

  // Walk every drive to operation enabled; drives in fault get one fault reset per call.
  void request_enable() noexcept {
    enable_ = true;
    quick_stop_ = false;
    for (std::size_t j = 0; j < config_.joint_count; ++j) {
      runtime_[j].fault_reset_pending = true;
      runtime_[j].nmt_retry = 0;
    }
  }
  // Disable voltage on every drive (torque off).
  void request_disable() noexcept {
    enable_ = false;
    quick_stop_ = false;
  }
  // Quick stop (transition 11): drives in operation enabled brake by their quick stop
  // option code and stay in quick stop active; the others get disable voltage. Torque off.
  void request_quick_stop() noexcept {
    enable_ = false;
    quick_stop_ = true;
  }

  // Joint torque [N m] for the next emit(); sent only while the drive is operation enabled.
  void set_torque(std::size_t joint, double tau) noexcept {
    if (joint < config_.joint_count) runtime_[joint].torque = tau;
  }

  void receive(const Frame& f) noexcept {
    if (f.bus >= config_.bus_count) {
      ++frames_on_unknown_bus_;
      return;
    }
    BusCounters& bus = buses_[f.bus];
    ++bus.frames;
    const std::uint32_t id = f.id;
    const std::uint8_t node = canopen::node_of(id);
    const bool standard = !f.is_extended() && !f.is_remote() && !f.is_error();
    const std::uint8_t joint = standard ? joint_of_node_[f.bus][node] : kNoJoint;

    if (f.timestamp_ns != 0) {
      if (f.timestamp_ns < last_timestamp_[f.bus]) {
        ++bus.out_of_order;
        if (joint != kNoJoint) runtime_[joint].pending |= condition::out_of_order;
        emit_event(EventKind::out_of_order, f.bus, joint, node, id);
        return;
      }
      last_timestamp_[f.bus] = f.timestamp_ns;
    }
    if (f.is_error()) {
      on_error_frame(f);
      return;
    }
    if (joint == kNoJoint) {
      unknown(f, bus);
      return;
    }
    Runtime& r = runtime_[joint];
    const pdo::BusKind kind = config_.buses[f.bus].kind;
    const std::uint32_t function = canopen::function_of(id);
    if (function == canopen::kTpdo1Base || function == canopen::kTpdo2Base) {
      const pdo::DecodeResult d = pdo::decode_feedback(kind, f, r.raw, r.parts);
      if (d == pdo::DecodeResult::ok) {
        bus_works(f.bus);
        // PDOs are only sent in NMT operational: a TPDO proves it before the heartbeat does.
        if (r.nmt != canopen::NmtState::operational) {
          r.nmt = canopen::NmtState::operational;
          r.syncs_while_operational = 0;
        }
        return;
      }
      if (d == pdo::DecodeResult::wrong_length) {
        wrong_length(f, joint, node);
        return;
      }
      unknown(f, bus);
      return;
    }
    if (function == canopen::kEmcyBase) {
      canopen::Emergency e;
      if (!canopen::decode_emcy(f, e)) {
        wrong_length(f, joint, node);
        return;
      }
      bus_works(f.bus);
      if (e.error_code != 0) {
        r.emergency = true;
        feedback_[joint].emergency_code = e.error_code;
        emit_event(EventKind::emergency, f.bus, joint, node,
                   (static_cast<std::uint32_t>(e.error_register) << 16) | e.error_code);
      } else if (r.emergency) {
        r.emergency = false;
        emit_event(EventKind::emergency_cleared, f.bus, joint, node, 0);
      }
      return;
    }
    if (function == canopen::kHeartbeatBase) {
      if (f.length != 1) {
        wrong_length(f, joint, node);
        return;
      }
      bus_works(f.bus);
      const canopen::NmtState s = canopen::nmt_state_of(f.data[0]);
      r.heartbeat_seen = true;
      if (s != r.nmt) {
        r.nmt = s;
        r.syncs_while_operational = 0;
        r.nmt_retry = 0;  // a rebooted drive is started again at once
        if (s == canopen::NmtState::boot_up) r.feedback_seen = false;
        emit_event(EventKind::nmt_state, f.bus, joint, node, f.data[0]);
      }
      return;
    }
    unknown(f, bus);
  }

  void update(std::int64_t now_ns) noexcept {
    ++cycle_;
    if (!started_) {
      started_ = true;
      for (std::size_t j = 0; j < config_.joint_count; ++j) runtime_[j].last_heartbeat_ns = now_ns;
    }
    for (std::size_t j = 0; j < config_.joint_count; ++j) {
      Runtime& r = runtime_[j];
      JointFeedback& out = feedback_[j];
      const DriveSettings& d = config_.joints[j];
      const pdo::BusKind kind = config_.buses[d.bus].kind;
      const std::uint16_t before = out.conditions;
      std::uint16_t c = r.pending;
      r.pending = 0;

      if (r.heartbeat_seen) {
        r.heartbeat_seen = false;
        r.last_heartbeat_ns = now_ns;
      }
      if (now_ns - r.last_heartbeat_ns > config_.heartbeat_timeout_ns) {
        c |= condition::heartbeat_lost;
        if ((before & condition::heartbeat_lost) == 0)
          emit_event(EventKind::heartbeat_lost, d.bus, static_cast<std::uint8_t>(j), d.node, 0);
      }

      const bool complete = (r.parts & pdo::complete_parts(kind)) == pdo::complete_parts(kind);
      r.parts = 0;
      out.fresh = complete;
      if (complete) {
        r.feedback_seen = true;
        out.cycles_without_feedback = 0;
        out.statusword = r.raw.statusword;
        out.position = d.scaling.position(r.raw.position);
        out.velocity = d.scaling.velocity(r.raw.velocity);
        out.torque = d.scaling.torque(r.raw.torque);
      } else if (r.nmt == canopen::NmtState::operational && r.syncs_while_operational > 0) {
        ++out.cycles_without_feedback;
      }
      if (out.cycles_without_feedback >= config_.feedback_timeout_cycles) {
        c |= condition::feedback_missing;
        if ((before & condition::feedback_missing) == 0)
          emit_event(EventKind::feedback_missing, d.bus, static_cast<std::uint8_t>(j), d.node,
                     out.cycles_without_feedback);
      }

      out.state = r.feedback_seen ? cia402::state_of_statusword(out.statusword)
                                  : cia402::State::unknown;
      if (out.state == cia402::State::fault || out.state == cia402::State::fault_reaction_active) {
        c |= condition::drive_fault;
        if ((before & condition::drive_fault) == 0)
          emit_event(EventKind::drive_fault, d.bus, static_cast<std::uint8_t>(j), d.node,
                     out.statusword);
      }
      if (r.emergency) c |= condition::emergency;
      out.nmt = r.nmt;
      if (r.nmt != canopen::NmtState::operational) c |= condition::not_operational;
      if (out.state != cia402::State::operation_enabled) c |= condition::not_enabled;
      if (buses_[d.bus].bus_off) c |= condition::bus_off;
      if (buses_[d.bus].error_passive) c |= condition::error_passive;

      const std::uint16_t watched = condition::feedback_missing | condition::heartbeat_lost |
                                    condition::drive_fault | condition::emergency;
      const std::uint16_t cleared = static_cast<std::uint16_t>(before & ~c & watched);
      if (cleared != 0 && cycle_ > 1)
        emit_event(EventKind::recovered, d.bus, static_cast<std::uint8_t>(j), d.node, cleared);
      out.conditions = c;
      if ((c & condition::faults) != 0)
        out.status = JointStatus::fault;
      else if ((c & (condition::not_enabled | condition::not_operational)) == 0)
        out.status = JointStatus::ok;
      else
        out.status = enable_ ? JointStatus::enabling : JointStatus::disabled;
    }
  }

  // The frames of one bus for this tick, in sending order.
  void emit(std::uint8_t bus, BusFrames& out) noexcept {
    out.clear();
    if (bus >= config_.bus_count) return;
    const BusSettings& settings = config_.buses[bus];
    const std::size_t count = drives_on_bus_[bus];
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t j = bus_joints_[bus][k];
      const DriveSettings& d = config_.joints[j];
      Runtime& r = runtime_[j];
      if (enable_ && r.nmt != canopen::NmtState::operational) {
        if (r.nmt_retry == 0) {
          if (Frame* f = out.push()) *f = canopen::nmt_frame(canopen::NmtCommand::start, d.node);
          r.nmt_retry = config_.nmt_retry_cycles;
        } else {
          --r.nmt_retry;
        }
      }
    }
    Frame* packed = nullptr;
    if (settings.pack_commands && drives_on_bus_[bus] > 0) {
      packed = out.push();
      if (packed != nullptr) pdo::begin_packed(settings.packed_cob_id, drives_on_bus_[bus], *packed);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t j = bus_joints_[bus][k];
      const DriveSettings& d = config_.joints[j];
      Runtime& r = runtime_[j];
      const cia402::State state = feedback_[j].state;
      if (state != cia402::State::fault) r.fault_reset_pending = false;
      pdo::Command command;
      command.controlword =
          cia402::master_controlword(state, enable_, r.fault_reset_pending, r.last_controlword);
      if (quick_stop_ && (state == cia402::State::operation_enabled ||
                          state == cia402::State::quick_stop_active))
        command.controlword = cia402::controlword::quick_stop;
      if ((command.controlword & cia402::controlword::fault_reset) != 0)
        r.fault_reset_pending = false;  // one reset attempt per request
      command.mode = cia402::kCyclicSynchronousTorque;
      command.target_torque = (enable_ && state == cia402::State::operation_enabled)
                                  ? d.scaling.torque_command(r.torque)
                                  : std::int16_t{0};
      r.last_controlword = command.controlword;
      if (packed != nullptr) {
        pdo::put_packed(slot_[j], command, *packed);
      } else if (!settings.pack_commands) {
        if (Frame* f = out.push()) pdo::encode_rpdo1(settings.kind, d.node, command, *f);
      }
      if (r.nmt == canopen::NmtState::operational) ++r.syncs_while_operational;
    }
    if (Frame* f = out.push()) *f = canopen::sync_frame();
  }

  [[nodiscard]] const JointFeedback& joint(std::size_t j) const noexcept { return feedback_[j]; }
  [[nodiscard]] const BusCounters& bus(std::size_t b) const noexcept { return buses_[b]; }
  [[nodiscard]] EventQueue<EventCapacity>& events() noexcept { return events_; }
  [[nodiscard]] std::size_t joint_count() const noexcept { return config_.joint_count; }
  [[nodiscard]] std::size_t bus_count() const noexcept { return config_.bus_count; }
  [[nodiscard]] std::uint64_t cycle() const noexcept { return cycle_; }
  [[nodiscard]] std::uint64_t frames_on_unknown_bus() const noexcept {
    return frames_on_unknown_bus_;
  }
  [[nodiscard]] bool enable_requested() const noexcept { return enable_; }
  [[nodiscard]] bool quick_stop_requested() const noexcept { return quick_stop_; }
  [[nodiscard]] bool all_enabled() const noexcept {
    for (std::size_t j = 0; j < config_.joint_count; ++j)
      if (feedback_[j].status != JointStatus::ok) return false;
    return config_.joint_count > 0;
  }
  [[nodiscard]] const Config& config() const noexcept { return config_; }

 private:
  struct Runtime {
    pdo::Feedback raw{};
    std::uint8_t parts = 0;
    bool feedback_seen = false;
    bool heartbeat_seen = false;
    bool emergency = false;
    bool fault_reset_pending = false;
    canopen::NmtState nmt = canopen::NmtState::unknown;
    std::int64_t last_heartbeat_ns = 0;
    std::uint32_t syncs_while_operational = 0;
    std::uint32_t nmt_retry = 0;
    std::uint16_t last_controlword = 0;
    std::uint16_t pending = 0;  // per-cycle conditions seen while receiving
    double torque = 0.0;
  };

  void emit_event(EventKind kind, std::uint8_t bus, std::uint8_t joint, std::uint8_t node,
                  std::uint32_t value) noexcept {
    events_.push(Event{kind, bus, joint, node, value, cycle_});
  }
  void unknown(const Frame& f, BusCounters& bus) noexcept {
    ++bus.unknown_ids;
    bus.last_unknown_id = f.id;
  }
  void wrong_length(const Frame& f, std::uint8_t joint, std::uint8_t node) noexcept {
    ++buses_[f.bus].wrong_length;
    runtime_[joint].pending |= condition::wrong_length;
    emit_event(EventKind::wrong_length, f.bus, joint, node, (f.id << 8) | f.length);
  }
  void bus_works(std::uint8_t bus) noexcept {
    if (buses_[bus].bus_off) {
      buses_[bus].bus_off = false;
      emit_event(EventKind::bus_restarted, bus, kNoJoint, 0, 0);
    }
  }
  void on_error_frame(const Frame& f) noexcept {
    BusCounters& bus = buses_[f.bus];
    ++bus.error_frames;
    if ((f.id & error_class::bus_off) != 0 && !bus.bus_off) {
      bus.bus_off = true;
      emit_event(EventKind::bus_off, f.bus, kNoJoint, 0, f.id);
    }
    if ((f.id & error_class::restarted) != 0 && bus.bus_off) {
      bus.bus_off = false;
      emit_event(EventKind::bus_restarted, f.bus, kNoJoint, 0, f.id);
    }
    if ((f.id & error_class::controller) != 0 && f.length >= 2) {
      const std::uint8_t detail = f.data[1];
      const bool passive =
          (detail & (controller_error::rx_passive | controller_error::tx_passive)) != 0;
      if (passive && !bus.error_passive) {
        bus.error_passive = true;
        emit_event(EventKind::error_passive, f.bus, kNoJoint, 0, detail);
      }
      if ((detail & controller_error::active) != 0) bus.error_passive = false;
    }
  }

  Config config_{};
  std::array<std::array<std::uint8_t, canopen::kMaxNodeId + 1>, MaxBuses> joint_of_node_{};
  std::array<std::uint8_t, MaxJoints> slot_{};  // position of a joint among its bus's drives
  std::array<std::array<std::uint8_t, MaxJoints>, MaxBuses> bus_joints_{};  // drives of a bus
  std::array<std::size_t, MaxBuses> drives_on_bus_{};
  std::array<Runtime, MaxJoints> runtime_{};
  std::array<JointFeedback, MaxJoints> feedback_{};
  std::array<BusCounters, MaxBuses> buses_{};
  std::array<std::int64_t, MaxBuses> last_timestamp_{};
  EventQueue<EventCapacity> events_{};
  bool enable_ = false;
  bool quick_stop_ = false;
  bool started_ = false;
  std::uint64_t cycle_ = 0;
  std::uint64_t frames_on_unknown_bus_ = 0;
};

}  // namespace ergolift::can
