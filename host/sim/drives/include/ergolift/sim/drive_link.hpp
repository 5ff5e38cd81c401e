#pragma once
// The robot's joints through the robot computer's real CAN stack, in one process: the
// DriveMaster (firmware/core) on one endpoint of an in-memory bus (firmware/platform), the
// simulated CiA 402 drives on another, with the scenario's drives section (buses, nodes,
// scaling, packed CAN FD commands).
//
// One control cycle, in this order (what the robot computer and the drives do):
//   receive(now)            the master takes the TPDOs of the last SYNC and updates;
//   position(j), velocity(j) the joint feedback the controller reads (one cycle old, and
//                           quantised by the drives' scaling, as on the robot);
//   send(tau, now)          target torques into the command PDOs, then SYNC, per bus;
//   drives(s, s_dot, now)   the drives latch the commands on SYNC and answer with their
//                           TPDOs carrying this joint state;
//   applied_torque(j)       what each drive applies until the next SYNC (quantised).
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/sim/simulated_drive.hpp"

namespace ergolift::sim {

class DriveLink {
 public:
  static constexpr std::size_t kMaxJoints = 64;
  static constexpr std::size_t kMaxBuses = 16;
  using Master = can::DriveMaster<kMaxJoints, kMaxBuses>;

  // `joints`: the robot's driven joints in the controller's order; each must have a drive
  // in `config`. Throws std::invalid_argument naming the file and the joint otherwise.
  DriveLink(const platform::DrivesConfig& config, const std::vector<std::string>& joints);

  // Powers the drives and walks them to operation enabled (NMT start and the CiA 402
  // sequence) with zero torque, the joints at rest at `s0`, one cycle per `period_ns` from
  // `now_ns`, which it advances; the feedback then holds s0. Throws std::runtime_error when
  // a drive is not enabled after `max_cycles`.
  void enable(const Eigen::Ref<const Eigen::VectorXd>& s0, std::int64_t& now_ns,
              std::int64_t period_ns, int max_cycles = 1000);

  void receive(std::int64_t now_ns);
  [[nodiscard]] double position(std::size_t j) const { return master_.joint(j).position; }
  [[nodiscard]] double velocity(std::size_t j) const { return master_.joint(j).velocity; }
  [[nodiscard]] bool all_enabled() const { return master_.all_enabled(); }
  void send(const Eigen::Ref<const Eigen::VectorXd>& tau, std::int64_t now_ns);
  void drives(const Eigen::Ref<const Eigen::VectorXd>& s, const Eigen::Ref<const Eigen::VectorXd>& s_dot,
              std::int64_t now_ns);
  [[nodiscard]] double applied_torque(std::size_t j) const;

  [[nodiscard]] std::size_t joint_count() const { return drive_of_joint_.size(); }
  [[nodiscard]] std::uint64_t frames_sent() const { return bus_.frames_sent(); }
  [[nodiscard]] const Master& master() const { return master_; }

 private:
  platform::MemoryBus bus_;
  platform::MemoryBus::Endpoint* master_end_ = nullptr;
  platform::MemoryBus::Endpoint* drives_end_ = nullptr;
  Master master_;
  SimulatedDriveGroup group_;
  std::vector<std::size_t> drive_of_joint_;  // controller joint -> index in group_ and master
  std::vector<double> last_torque_;          // measured torque the drives report
  SimulatedDrive::Frames frames_;
};

}  // namespace ergolift::sim
