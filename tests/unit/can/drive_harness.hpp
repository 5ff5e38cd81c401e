#pragma once
// A DriveMaster and simulated drives on an in-memory bus, stepped one control cycle at a
// time: drives' timers, master receive/update, torques, master emit, drives answer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/memory_bus.hpp"
#include "ergolift/sim/simulated_drive.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace ergolift::test {

using Master = can::DriveMaster<32, 8>;

inline std::vector<can::pdo::BusKind> kinds_of(const platform::DrivesConfig& d) {
  std::vector<can::pdo::BusKind> kinds;
  for (const auto& b : d.buses) kinds.push_back(b.kind);
  return kinds;
}

class DriveHarness {
 public:
  explicit DriveHarness(const platform::DrivesConfig& config)
      : config_(config), bus_(kinds_of(config)), master_end_(bus_.attach(4096)),
        drives_end_(bus_.attach(4096)) {
    std::string error;
    EXPECT_TRUE(platform::make_master_config(config, master_config_, error)) << error;
    EXPECT_EQ(master_.configure(master_config_), can::ConfigStatus::ok);
    std::vector<std::size_t> slot(config.buses.size(), 0);
    for (const auto& j : config.joints) {
      sim::SimulatedDriveSettings s;
      s.node = j.node;
      s.bus = static_cast<std::uint8_t>(j.bus);
      s.kind = config.buses[j.bus].kind;
      s.packed_commands = config.buses[j.bus].pack_commands;
      s.packed_cob_id = config.buses[j.bus].packed_cob_id;
      s.packed_slot = static_cast<std::uint8_t>(slot[j.bus]++);
      s.scaling = j.scaling;
      s.heartbeat_period_ns = static_cast<std::int64_t>(config.heartbeat_period * 1e9);
      drives_.add(s);
    }
    out_.reserve(4096);
    drives_.power_on(now_ns_, out_);
    flush_drive_frames();
  }

  // One control cycle of 1/loop_rate.
  void step() {
    now_ns_ += static_cast<std::int64_t>(1e9 / config_.loop_rate);
    bus_.set_time(now_ns_);
    drives_.tick(now_ns_, out_);
    flush_drive_frames();
    {
      HeapCounter counter;
      can::Frame f;
      while (master_end_.receive(f) == can::TransportStatus::ok) master_.receive(f);
      master_.update(now_ns_);
      for (std::size_t j = 0; j < torques_.size(); ++j) master_.set_torque(j, torques_[j]);
      for (std::size_t b = 0; b < master_.bus_count(); ++b) {
        master_.emit(static_cast<std::uint8_t>(b), frames_);
        for (const can::Frame& g : frames_) {
          can::Frame h = g;
          h.bus = static_cast<std::uint8_t>(b);
          EXPECT_EQ(master_end_.send(h), can::TransportStatus::ok);
        }
      }
      master_allocations_ += counter.allocations();
    }
    can::Frame f;
    while (drives_end_.receive(f) == can::TransportStatus::ok) {
      drives_.on_frame(f, now_ns_, out_);
      ++frames_to_drives_;
    }
    flush_drive_frames();
  }
  void steps(int n) {
    for (int i = 0; i < n; ++i) step();
  }
  // Sends a frame as if a device on the bus had sent it.
  void inject(can::Frame f) { EXPECT_EQ(drives_end_.send(f), can::TransportStatus::ok); }

  std::vector<can::Event> drain_events() {
    std::vector<can::Event> events;
    can::Event e;
    while (master_.events().pop(e)) events.push_back(e);
    return events;
  }

  Master& master() { return master_; }
  sim::SimulatedDrive& drive(std::size_t j) { return drives_.drives()[j]; }
  std::vector<double>& torques() { return torques_; }
  std::int64_t now_ns() const { return now_ns_; }
  std::uint64_t master_allocations() const { return master_allocations_; }
  std::uint64_t overruns() const { return master_end_.overruns() + drives_end_.overruns(); }
  const platform::DrivesConfig& config() const { return config_; }

 private:
  void flush_drive_frames() {
    for (const auto& f : out_) EXPECT_EQ(drives_end_.send(f), can::TransportStatus::ok);
    out_.clear();
  }

  platform::DrivesConfig config_;
  platform::MemoryBus bus_;
  platform::MemoryBus::Endpoint& master_end_;
  platform::MemoryBus::Endpoint& drives_end_;
  Master::Config master_config_{};
  Master master_{};
  Master::BusFrames frames_{};
  sim::SimulatedDriveGroup drives_;
  std::vector<can::Frame> out_;
  std::vector<double> torques_;
  std::int64_t now_ns_ = 1'700'000'000'000'000'000;
  std::uint64_t master_allocations_ = 0;
  std::uint64_t frames_to_drives_ = 0;
};

inline platform::DrivesConfig paper_drives() {
  const auto r = platform::load_drives_config(std::string(ERGOLIFT_SOURCE_DIR) +
                                              "/models/scenarios/paper.yaml");
  EXPECT_TRUE(r.ok) << r.error;
  return r.config;
}

}  // namespace ergolift::test
