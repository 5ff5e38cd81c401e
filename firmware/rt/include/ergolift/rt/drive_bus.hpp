#pragma once
// The robot computer's side of the drives: the CiA 402 master (firmware/core) for the
// scenario's drives section, its joints in the controller's order, on any transport.
//
// One control cycle:
//   take(t)              every waiting frame (the drives' answers to the last SYNC) in;
//   update(now)          timeouts, CiA 402 states and the joints' SI feedback (once per
//                        cycle time: a second call at the same time changes nothing);
//   position(j) ...      what the controller reads;
//   send(t, tau, now)    target torques into the command PDOs, then SYNC, on every bus.
// After configure(), nothing here allocates, throws, locks or does I/O beyond the transport.
#include <cstdint>
#include <string>
#include <vector>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/transport.hpp"

namespace ergolift::rt {

class DriveBus {
 public:
  static constexpr std::size_t kMaxJoints = 64;
  static constexpr std::size_t kMaxBuses = 16;
  using Master = can::DriveMaster<kMaxJoints, kMaxBuses>;

  // Setup: the master for `config` with `joints` (the controller's driven joints, each
  // with a drive) in that order, asked to enable every drive. False and a one-line error.
  bool configure(const platform::DrivesConfig& config, const std::vector<std::string>& joints,
                 std::string& error);

  // Takes every waiting frame into the master; returns how many.
  std::size_t take(platform::Transport& t) noexcept;
  void update(std::int64_t now_ns) noexcept;
  void receive(platform::Transport& t, std::int64_t now_ns) noexcept {
    take(t);
    update(now_ns);
  }
  // Every drive operation enabled, with complete feedback of this cycle.
  [[nodiscard]] bool ready() const noexcept;

  // Torques [N m] in the controller's joint order (nullptr: zero), stamped `now_ns`.
  // Returns the frames sent; frames the transport refused are counted in send_failures().
  std::size_t send(platform::Transport& t, const double* tau, std::int64_t now_ns) noexcept;

  [[nodiscard]] std::size_t joint_count() const noexcept { return joint_count_; }
  [[nodiscard]] double position(std::size_t j) const noexcept { return master_.joint(j).position; }
  [[nodiscard]] double velocity(std::size_t j) const noexcept { return master_.joint(j).velocity; }
  [[nodiscard]] const Master& master() const noexcept { return master_; }
  [[nodiscard]] Master& master() noexcept { return master_; }
  [[nodiscard]] std::uint64_t send_failures() const noexcept { return send_failures_; }

  // Outside the tick (allocates): one line for a master event, naming the bus's interface
  // and the joint, e.g. "can0 joint torso_pitch (node 1): feedback missing (value 3)".
  [[nodiscard]] std::string describe(const can::Event& e) const;

 private:
  Master master_;
  Master::BusFrames frames_;
  std::size_t joint_count_ = 0;
  std::vector<std::string> joint_names_, interfaces_;
  std::int64_t last_update_ns_ = -1;
  std::uint64_t send_failures_ = 0;
};

}  // namespace ergolift::rt
