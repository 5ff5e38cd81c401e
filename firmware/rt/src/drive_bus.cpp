#include "ergolift/rt/drive_bus.hpp"

#include "ergolift/safety/realtime_scope.hpp"

namespace ergolift::rt {

bool DriveBus::configure(const platform::DrivesConfig& config, const std::vector<std::string>& joints,
                         std::string& error) {
  platform::DrivesConfig ordered;
  if (!platform::order_drives(config, joints, ordered, error)) return false;
  Master::Config mc;
  if (!platform::make_master_config(ordered, mc, error)) return false;
  const can::ConfigStatus status = master_.configure(mc);
  if (status != can::ConfigStatus::ok) {
    error = config.path + ": drives: " + can::to_string(status);
    return false;
  }
  joint_count_ = ordered.joints.size();
  joint_names_ = joints;
  interfaces_.clear();
  for (const auto& b : ordered.buses) interfaces_.push_back(b.interface);
  last_update_ns_ = -1;
  send_failures_ = 0;
  master_.request_enable();
  return true;
}

std::size_t DriveBus::take(platform::Transport& t) noexcept {
  std::size_t n = 0;
  can::Frame f;
  while (t.receive(f) == can::TransportStatus::ok) {
    master_.receive(f);
    ++n;
  }
  return n;
}

void DriveBus::update(std::int64_t now_ns) noexcept {
  if (now_ns == last_update_ns_) return;
  last_update_ns_ = now_ns;
  master_.update(now_ns);
}

bool DriveBus::ready() const noexcept {
  if (!master_.all_enabled()) return false;
  for (std::size_t j = 0; j < joint_count_; ++j)
    if (!master_.joint(j).fresh) return false;
  return true;
}

std::size_t DriveBus::send(platform::Transport& t, const double* tau, std::int64_t now_ns) noexcept {
  for (std::size_t j = 0; j < joint_count_; ++j) master_.set_torque(j, tau != nullptr ? tau[j] : 0.0);
  std::size_t sent = 0;
  for (std::uint8_t b = 0; b < master_.bus_count(); ++b) {
    master_.emit(b, frames_);
    for (can::Frame f : frames_) {
      f.bus = b;
      f.timestamp_ns = now_ns;
      const safety::BusIoInRealtimeScope io;
      if (t.send(f) == can::TransportStatus::ok) ++sent;
      else ++send_failures_;
    }
  }
  return sent;
}

std::string DriveBus::describe(const can::Event& e) const {
  std::string line = e.bus < interfaces_.size() ? interfaces_[e.bus] : "bus " + std::to_string(e.bus);
  if (e.joint < joint_names_.size()) line += " joint " + joint_names_[e.joint];
  if (e.node != 0) line += " (node " + std::to_string(e.node) + ")";
  line += std::string(": ") + can::to_string(e.kind) + " (value " + std::to_string(e.value) + ")";
  return line;
}

}  // namespace ergolift::rt
