// Cost of the drive protocol in one tick of the paper's plan (22 joints on 5 CAN FD buses):
//   BM_PdoCodec        encode + decode the 22 feedback TPDOs and the 5 packed command frames
//   BM_MasterDecode    master.receive() of the 22 TPDOs + master.update()
//   BM_MasterEncode    22 set_torque() + master.emit() of the 5 buses (commands + SYNC)
//   BM_MasterTick      both: everything the tick does with drive frames
// Classic-CAN variants (2 drives a bus, 11 buses: the codec cost of 44 TPDOs) are marked so.
// `--json` is short for --benchmark_format=json.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "ergolift/can/drive_master.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/sim/simulated_drive.hpp"

namespace {

using namespace ergolift;
using Master = can::DriveMaster<32, 16>;

platform::DrivesConfig load(bool classic) {
  auto r = platform::load_drives_config(std::string(ERGOLIFT_SOURCE_DIR) +
                                        "/models/scenarios/paper.yaml");
  if (!r.ok) {
    std::fprintf(stderr, "%s\n", r.error.c_str());
    std::exit(1);
  }
  if (classic) {  // two drives on each of 11 classic buses
    auto& c = r.config;
    c.buses.clear();
    for (std::size_t b = 0; b < 11; ++b) {
      platform::BusConfig bus;
      bus.name = "bus" + std::to_string(b);
      bus.interface = "can" + std::to_string(b);
      bus.kind = can::pdo::BusKind::can;
      bus.pack_commands = false;
      c.buses.push_back(bus);
    }
    for (std::size_t j = 0; j < c.joints.size(); ++j) {
      c.joints[j].bus = j / 2;
      c.joints[j].node = static_cast<std::uint8_t>(1 + j % 2);
    }
  }
  return r.config;
}

// A master with every drive enabled, and the feedback frames of one SYNC.
struct Setup {
  Master master;
  std::vector<can::Frame> feedback;
  std::size_t joints = 0;
  std::size_t buses = 0;

  explicit Setup(bool classic) {
    const auto config = load(classic);
    Master::Config mc;
    std::string error;
    if (!platform::make_master_config(config, mc, error) ||
        master.configure(mc) != can::ConfigStatus::ok) {
      std::fprintf(stderr, "master configuration failed: %s\n", error.c_str());
      std::exit(1);
    }
    joints = config.joints.size();
    buses = config.buses.size();
    sim::SimulatedDriveGroup drives;
    std::vector<std::size_t> slot(buses, 0);
    for (const auto& j : config.joints) {
      sim::SimulatedDriveSettings s;
      s.node = j.node;
      s.bus = static_cast<std::uint8_t>(j.bus);
      s.kind = config.buses[j.bus].kind;
      s.packed_commands = config.buses[j.bus].pack_commands;
      s.packed_slot = static_cast<std::uint8_t>(slot[j.bus]++);
      s.scaling = j.scaling;
      drives.add(s);
    }
    std::int64_t now = 1'000'000'000;
    std::vector<can::Frame> out;
    drives.power_on(now, out);
    master.request_enable();
    Master::BusFrames frames;
    for (int cycle = 0; cycle < 20; ++cycle) {
      now += 1'000'000;
      for (const auto& f : out) master.receive(f);
      out.clear();
      master.update(now);
      for (std::uint8_t b = 0; b < buses; ++b) {
        master.emit(b, frames);
        for (can::Frame f : frames) {
          f.bus = b;
          drives.on_frame(f, now, out);
        }
      }
    }
    if (!master.all_enabled()) {
      std::fprintf(stderr, "drives did not enable\n");
      std::exit(1);
    }
    for (std::size_t j = 0; j < joints; ++j)
      drives.drives()[j].set_joint_state(0.1 * j, -0.2 * j, 0.5 * j);
    // One more SYNC: the feedback frames of a normal tick.
    out.clear();
    for (std::uint8_t b = 0; b < buses; ++b) {
      master.emit(b, frames);
      for (can::Frame f : frames) {
        f.bus = b;
        drives.on_frame(f, now, out);
      }
    }
    for (auto& f : out) f.timestamp_ns = 0;  // the benchmark replays them every iteration
    feedback = out;
  }
};

void BM_PdoCodec(benchmark::State& state, bool classic) {
  Setup s(classic);
  const auto kind = classic ? can::pdo::BusKind::can : can::pdo::BusKind::canfd;
  std::vector<can::pdo::Feedback> values(s.joints);
  can::Frame frames[64];
  can::Frame packed[16];
  std::int32_t sum = 0;
  for (auto _ : state) {
    std::size_t n = 0;
    for (std::size_t j = 0; j < s.joints; ++j)
      n += can::pdo::encode_feedback(kind, static_cast<std::uint8_t>(1 + j % 12), values[j],
                                     &frames[n]);
    for (std::size_t i = 0; i < n; ++i) {
      std::uint8_t parts = 0;
      can::pdo::decode_feedback(kind, frames[i], values[i / (classic ? 2 : 1)], parts);
    }
    if (classic) {
      for (std::size_t j = 0; j < s.joints; ++j)
        can::pdo::encode_rpdo1(kind, static_cast<std::uint8_t>(1 + j % 2), {0x0F, 1, 10},
                               packed[j % 16]);
    } else {
      for (std::size_t b = 0; b < 5; ++b) {
        can::pdo::begin_packed(0x200, 6, packed[b]);
        for (std::size_t k = 0; k < 6; ++k) can::pdo::put_packed(k, {0x0F, 1, 10}, packed[b]);
      }
    }
    benchmark::DoNotOptimize(frames);
    benchmark::DoNotOptimize(packed);
    sum += values[3].position;
    benchmark::ClobberMemory();
  }
  benchmark::DoNotOptimize(sum);
  state.counters["joints"] = static_cast<double>(s.joints);
}

void BM_MasterDecode(benchmark::State& state, bool classic) {
  Setup s(classic);
  std::int64_t now = 2'000'000'000;
  for (auto _ : state) {
    for (const auto& f : s.feedback) s.master.receive(f);
    now += 1'000'000;
    s.master.update(now);
    benchmark::DoNotOptimize(s.master.joint(5).position);
  }
  state.counters["frames"] = static_cast<double>(s.feedback.size());
}

void BM_MasterEncode(benchmark::State& state, bool classic) {
  Setup s(classic);
  Master::BusFrames frames;
  double tau = 0.0;
  std::size_t count = 0;
  for (auto _ : state) {
    tau += 1e-3;
    for (std::size_t j = 0; j < s.joints; ++j) s.master.set_torque(j, tau);
    count = 0;
    for (std::uint8_t b = 0; b < s.buses; ++b) {
      s.master.emit(b, frames);
      count += frames.size();
      benchmark::DoNotOptimize(frames[0]);
    }
  }
  state.counters["frames"] = static_cast<double>(count);
}

void BM_MasterTick(benchmark::State& state, bool classic) {
  Setup s(classic);
  Master::BusFrames frames;
  std::int64_t now = 2'000'000'000;
  double tau = 0.0;
  for (auto _ : state) {
    for (const auto& f : s.feedback) s.master.receive(f);
    now += 1'000'000;
    s.master.update(now);
    tau += 1e-3;
    for (std::size_t j = 0; j < s.joints; ++j) s.master.set_torque(j, tau);
    for (std::uint8_t b = 0; b < s.buses; ++b) {
      s.master.emit(b, frames);
      benchmark::DoNotOptimize(frames[0]);
    }
  }
  state.counters["joints"] = static_cast<double>(s.joints);
}

BENCHMARK_CAPTURE(BM_PdoCodec, paper_canfd, false);
BENCHMARK_CAPTURE(BM_MasterDecode, paper_canfd, false);
BENCHMARK_CAPTURE(BM_MasterEncode, paper_canfd, false);
BENCHMARK_CAPTURE(BM_MasterTick, paper_canfd, false);
BENCHMARK_CAPTURE(BM_PdoCodec, classic_2_per_bus, true);
BENCHMARK_CAPTURE(BM_MasterTick, classic_2_per_bus, true);

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv, argv + argc);
  for (auto& a : args)
    if (a == "--json") a = "--benchmark_format=json";
  std::vector<char*> pointers;
  for (auto& a : args) pointers.push_back(a.data());
  int count = static_cast<int>(pointers.size());
  benchmark::Initialize(&count, pointers.data());
  if (benchmark::ReportUnrecognizedArguments(count, pointers.data())) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
