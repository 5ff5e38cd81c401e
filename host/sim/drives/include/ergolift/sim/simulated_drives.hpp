#pragma once
// The robot's simulated CiA 402 drives (simulated_drive.hpp) for the scenario's drives
// section, on any transport: the in-memory bus of `ergolift sim --drives memory` or the UDP
// tunnel of `--drives udp:…`, with the robot computer's master (firmware/rt) at the other end.
//
// One control cycle, after the master sent its commands and SYNC:
//   set_joints(s, s_dot)   the joint state the mechanics simulation gives the drives;
//   take(t, now)           the commands and SYNC in: each drive latches its command, and
//                          answers SYNC with its TPDOs carrying that joint state;
//   answer(t, now)         those answers and the heartbeats out;
//   applied_torque(j)      what each drive applies until the next SYNC (quantised).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/transport.hpp"
#include "ergolift/sim/simulated_drive.hpp"

namespace ergolift::sim {

class SimulatedDrives {
 public:
  // `joints`: the robot's driven joints in the controller's order, each with a drive in
  // `config`. Throws std::invalid_argument naming the file and the joint otherwise.
  // `sync_timeout_ns`: each drive's watchdog on the master's SYNC (SimulatedDriveSettings;
  // 0: none).
  SimulatedDrives(const platform::DrivesConfig& config, const std::vector<std::string>& joints,
                  std::int64_t sync_timeout_ns = SimulatedDriveSettings{}.sync_timeout_ns);

  // Power: boot-up messages out. Returns the frames sent.
  std::size_t power_on(platform::Transport& t, std::int64_t now_ns);
  void set_joints(const Eigen::Ref<const Eigen::VectorXd>& s, const Eigen::Ref<const Eigen::VectorXd>& s_dot);
  // Returns the frames taken.
  std::size_t take(platform::Transport& t, std::int64_t now_ns);
  // Returns the frames sent.
  std::size_t answer(platform::Transport& t, std::int64_t now_ns);

  [[nodiscard]] double applied_torque(std::size_t j) const { return group_.drives()[j].commanded_torque(); }
  // Faults: joint j's drive in fault with an EMCY (sent with the next answer); joint j's
  // encoder reading `offset` rad off in the TPDOs of the next SYNC (set after set_joints).
  void inject_fault(std::size_t j, std::uint16_t error_code, std::int64_t now_ns);
  void offset_position(std::size_t j, double offset);
  [[nodiscard]] std::size_t joint_count() const { return group_.drives().size(); }
  [[nodiscard]] SimulatedDriveGroup& group() { return group_; }

 private:
  std::size_t send_all(platform::Transport& t);
  SimulatedDriveGroup group_;  // drive j is the controller's joint j
  std::vector<double> measured_torque_;  // what the drives report: the torque they applied
  std::vector<double> position_, velocity_;  // the joint state set last
  SimulatedDrive::Frames frames_;
};

}  // namespace ergolift::sim
