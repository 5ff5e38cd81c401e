#include "ergolift/sim/drive_link.hpp"

#include <stdexcept>

namespace ergolift::sim {
namespace {

std::vector<can::pdo::BusKind> bus_kinds(const platform::DrivesConfig& config) {
  std::vector<can::pdo::BusKind> kinds;
  for (const auto& b : config.buses) kinds.push_back(b.kind);
  return kinds;
}

}  // namespace

DriveLink::DriveLink(const platform::DrivesConfig& config, const std::vector<std::string>& joints)
    : bus_(bus_kinds(config)) {
  // The master's joints in the controller's order.
  platform::DrivesConfig ordered = config;
  ordered.joints.clear();
  for (const auto& name : joints) {
    const platform::JointDriveConfig* found = nullptr;
    for (const auto& j : config.joints)
      if (j.name == name) found = &j;
    if (found == nullptr)
      throw std::invalid_argument(config.path + ": drives.joints: no drive for the robot joint '" + name + "'");
    ordered.joints.push_back(*found);
  }
  Master::Config mc;
  std::string error;
  if (!platform::make_master_config(ordered, mc, error)) throw std::invalid_argument(error);
  const can::ConfigStatus status = master_.configure(mc);
  if (status != can::ConfigStatus::ok)
    throw std::invalid_argument(config.path + ": drives: " + can::to_string(status));
  std::vector<std::uint8_t> slot(ordered.buses.size(), 0);
  for (std::size_t j = 0; j < ordered.joints.size(); ++j) {
    const auto& d = ordered.joints[j];
    SimulatedDriveSettings s;
    s.node = d.node;
    s.bus = static_cast<std::uint8_t>(d.bus);
    s.kind = ordered.buses[d.bus].kind;
    s.packed_commands = ordered.buses[d.bus].pack_commands;
    s.packed_cob_id = ordered.buses[d.bus].packed_cob_id;
    s.packed_slot = slot[d.bus]++;
    s.scaling = d.scaling;
    s.heartbeat_period_ns = static_cast<std::int64_t>(ordered.heartbeat_period * 1e9);
    group_.add(s);
    drive_of_joint_.push_back(j);
  }
  last_torque_.assign(joints.size(), 0.0);
  master_end_ = &bus_.attach(4096);
  drives_end_ = &bus_.attach(4096);
}

void DriveLink::enable(const Eigen::Ref<const Eigen::VectorXd>& s0, std::int64_t& now_ns,
                       std::int64_t period_ns, int max_cycles) {
  frames_.clear();
  group_.power_on(now_ns, frames_);
  for (const can::Frame& f : frames_) drives_end_->send(f);
  master_.request_enable();
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(joint_count()));
  for (int cycle = 0; cycle < max_cycles; ++cycle) {
    now_ns += period_ns;
    receive(now_ns);
    // Enabled, and the feedback of one more cycle in (it carries s0).
    if (master_.all_enabled() && master_.joint(0).fresh) return;
    send(zero, now_ns);
    drives(s0, zero, now_ns + period_ns / 10);
  }
  throw std::runtime_error("drives: not all drives reached operation enabled in " +
                           std::to_string(max_cycles) + " cycles");
}

void DriveLink::receive(std::int64_t now_ns) {
  bus_.set_time(now_ns);
  can::Frame f;
  while (master_end_->receive(f) == can::TransportStatus::ok) master_.receive(f);
  master_.update(now_ns);
}

void DriveLink::send(const Eigen::Ref<const Eigen::VectorXd>& tau, std::int64_t now_ns) {
  bus_.set_time(now_ns);
  for (std::size_t j = 0; j < joint_count(); ++j) master_.set_torque(j, tau(static_cast<Eigen::Index>(j)));
  Master::BusFrames out;
  for (std::uint8_t b = 0; b < master_.bus_count(); ++b) {
    master_.emit(b, out);
    for (can::Frame f : out) {
      f.bus = b;
      master_end_->send(f);
    }
  }
}

void DriveLink::drives(const Eigen::Ref<const Eigen::VectorXd>& s, const Eigen::Ref<const Eigen::VectorXd>& s_dot,
                       std::int64_t now_ns) {
  bus_.set_time(now_ns);
  auto& drives = group_.drives();
  for (std::size_t j = 0; j < joint_count(); ++j)
    drives[drive_of_joint_[j]].set_joint_state(s(static_cast<Eigen::Index>(j)),
                                               s_dot(static_cast<Eigen::Index>(j)), last_torque_[j]);
  frames_.clear();
  can::Frame f;
  while (drives_end_->receive(f) == can::TransportStatus::ok) group_.on_frame(f, now_ns, frames_);
  group_.tick(now_ns, frames_);
  for (const can::Frame& out : frames_) drives_end_->send(out);
  for (std::size_t j = 0; j < joint_count(); ++j) last_torque_[j] = applied_torque(j);
}

double DriveLink::applied_torque(std::size_t j) const {
  return group_.drives()[drive_of_joint_[j]].commanded_torque();
}

}  // namespace ergolift::sim
