// ergolift-rt run --clock realtime: the robot computer on its own clock. Against the
// scenario's simulated CiA 402 drives at the other end of the UDP tunnel (this process,
// answering as the drives would, on its own thread), every drive is enabled and held at
// zero torque, and the run reports its cycles, overruns and wake-up latency. On SocketCAN,
// a kernel without it is one line naming the missing support, exit != 0. With --human dds,
// the person's state published by `ergolift stream` reaches every cycle, three processes on
// loopback.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <pthread.h>
#include <sched.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ergolift/gen/paper/scenario.hpp"
#include "ergolift/msg/dds_config.hpp"
#include "ergolift/platform/drives_config.hpp"
#include "ergolift/platform/periodic_clock.hpp"
#include "ergolift/platform/socketcan.hpp"
#include "ergolift/platform/udp_socket.hpp"
#include "ergolift/platform/udp_tunnel.hpp"
#include "ergolift/sim/simulated_drives.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace ergolift;
using S = gen::paper::Scenario;

const std::string kScenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
const std::string kReferences = std::string(ERGOLIFT_HIL_TRACES) + "/lift_start/references.yaml";

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

struct RtRun {
  int status = -1;
  std::string out, err;
};

// ergolift-rt with `args`, spawned, while `beside` runs in this process until it exits.
template <class Beside>
RtRun run_rt(std::vector<std::string> args, const std::string& name, Beside beside) {
  const fs::path dir = fs::temp_directory_path() / ("ergolift_rt_" + name + "_" + std::to_string(getpid()));
  fs::create_directories(dir);
  const fs::path out = dir / "out.txt", err = dir / "err.txt";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  args.insert(args.begin(), {ERGOLIFT_RT_BIN, "run"});
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  RtRun r;
  if (posix_spawn(&pid, ERGOLIFT_RT_BIN, &files, nullptr, argv.data(), environ) != 0) return r;
  std::atomic<bool> exited{false};
  std::thread side([&] { beside(exited); });
  int status = 0;
  waitpid(pid, &status, 0);
  exited.store(true);
  side.join();
  posix_spawn_file_actions_destroy(&files);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  fs::remove_all(dir);
  return r;
}

std::uint16_t free_port() {
  std::string error;
  auto s = platform::UdpSocket::open("127.0.0.1", 0, 0, error);
  return s ? s->local_port() : 0;
}

// The scenario's drives, simulated, at the far end of the UDP tunnel: they boot, then
// answer each SYNC with their feedback, as a robot's would.
struct DrivesAcrossTheTunnel {
  platform::DrivesConfigResult drives = platform::load_drives_config(kScenario);
  std::unique_ptr<platform::UdpTunnel> tunnel;
  std::unique_ptr<sim::SimulatedDrives> sim_drives;
  std::uint16_t rt_port = free_port();
  double torque_max = 0.0;

  DrivesAcrossTheTunnel() {
    EXPECT_TRUE(drives.ok) << drives.error;
    platform::UdpTunnelSettings ts;
    for (const auto& b : drives.config.buses) ts.channels.push_back(b.kind);
    std::string error;
    tunnel = platform::UdpTunnel::open(ts, error);
    EXPECT_TRUE(tunnel) << error;
    tunnel->set_peer_port(rt_port);
    sim_drives = std::make_unique<sim::SimulatedDrives>(
        drives.config, std::vector<std::string>{S::Robot::joint_names.begin(), S::Robot::joint_names.end()});
  }
  std::string can() const { return "udp:" + std::to_string(rt_port) + ":" + std::to_string(tunnel->local_port()); }
  void run(const std::atomic<bool>& exited) {
    // The drives answer within the cycle, as a robot's do: this thread on SCHED_FIFO where
    // the machine permits it (below the loop's 80), so that a busy machine does not starve it.
    sched_param p{};
    p.sched_priority = 70;
    (void)pthread_setschedparam(pthread_self(), SCHED_FIFO, &p);
    sim_drives->power_on(*tunnel, platform::PeriodicClock::now_ns());
    while (!exited.load()) {
      const std::int64_t now = platform::PeriodicClock::now_ns();
      if (sim_drives->take(*tunnel, now) > 0) (void)sim_drives->answer(*tunnel, now);
      for (std::size_t j = 0; j < sim_drives->joint_count(); ++j)
        torque_max = std::max(torque_max, std::abs(sim_drives->applied_torque(j)));
      std::this_thread::sleep_for(std::chrono::microseconds(100));
    }
  }
};

double figure(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
  return std::stod(m[1].str());
}

TEST(RealtimeClock, HoldsTheScenariosSimulatedDrivesEnabledAtZeroTorque) {
  DrivesAcrossTheTunnel d;
  ASSERT_TRUE(d.tunnel);
  const RtRun r = run_rt({"--clock", "realtime", "--can", d.can(), "--references", kReferences, "--cycles", "2000"},
                         "hold", [&](const std::atomic<bool>& exited) { d.run(exited); });
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2000 cycles of 1 ms"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("drives enabled at cycle"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("0 cycles with a drive in fault"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("wake-up latency p50"), std::string::npos) << r.out;
  EXPECT_EQ(d.torque_max, 0.0);  // held at zero torque
}

// ergolift stream publishes 150 samples of its synthetic person at 100 Hz, then stops; the
// robot computer runs 3 s. Every sample reaches the cycles with the paper person's joint
// count, none is rejected, the age at the cycle is well inside the limit while the stream
// runs, and once it has stopped the cycles on an old state are counted.
TEST(RealtimeClock, ThePersonsStateFromDdsReachesEveryCycle) {
  (void)msg::use_default_dds_config();  // this process's children on loopback
  DrivesAcrossTheTunnel d;
  ASSERT_TRUE(d.tunnel);
  std::vector<std::string> stream_args{ERGOLIFT_STREAM_BIN, "--input", "synthetic", "--rate", "100", "--count", "150",
                                       "--wait-readers", "1", "--wait-timeout", "20", "--loop-only", "--quiet"};
  std::vector<char*> argv;
  for (auto& a : stream_args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t stream = 0;
  ASSERT_EQ(posix_spawn(&stream, ERGOLIFT_STREAM_BIN, nullptr, nullptr, argv.data(), environ), 0);
  const RtRun r = run_rt({"--clock", "realtime", "--can", d.can(), "--references", kReferences, "--cycles", "3000",
                          "--human", "dds"},
                         "dds", [&](const std::atomic<bool>& exited) { d.run(exited); });
  int stream_status = 0;
  waitpid(stream, &stream_status, 0);
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  EXPECT_TRUE(WIFEXITED(stream_status) && WEXITSTATUS(stream_status) == 0) << "ergolift stream " << stream_status;
  ASSERT_EQ(r.status, 0) << r.err;
  const double samples = figure(r.out, R"(([0-9]+) samples in the cycles)");
  EXPECT_GE(samples, 135.0) << r.out;  // 150 published; the first may precede discovery
  EXPECT_LE(samples, 150.0) << r.out;
  EXPECT_EQ(figure(r.out, R"(([0-9]+) rejected by the reader)"), 0.0) << r.out;
  EXPECT_EQ(figure(r.out, R"(([0-9]+) with a joint count other than 29)"), 0.0) << r.out;
  EXPECT_EQ(figure(r.out, R"(([0-9]+) without shoe data)"), 0.0) << r.out;  // each became the person's inputs
  // Publisher to cycle: the transport and at most one period of the loop.
  EXPECT_LT(figure(r.out, R"(age on reaching a cycle p50 ([0-9.e+-]+) ms)"), 5.0) << r.out;
  EXPECT_GE(figure(r.out, R"(([0-9]+) cycles on a state older than 50 ms)"), 500.0) << r.out;
  EXPECT_EQ(figure(r.out, R"(([0-9]+) sequence numbers skipped)"), 0.0) << r.out;
}

TEST(RealtimeClock, SocketCanOnAKernelWithoutItIsOneLineAndAFailure) {
  const RtRun r = run_rt({"--clock", "realtime", "--can", "socketcan:can0", "--references", kReferences,
                        "--cycles", "10"},
                       "socketcan", [](const std::atomic<bool>&) {});
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("error: --can socketcan:can0"), std::string::npos) << r.err;
  std::string reason;
  if (!platform::SocketCanTransport::available(reason)) {
    EXPECT_NE(r.err.find("this kernel has no SocketCAN"), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  }
}

TEST(RealtimeClock, RequireRtRefusedIsAnErrorAndAReplayStaysInLockstep) {
  // A CPU the machine does not have cannot be granted: with --require-rt, the run fails.
  const RtRun r = run_rt({"--clock", "realtime", "--can", "udp:" + std::to_string(free_port()) + ":" + std::to_string(free_port()),
                        "--references", kReferences, "--cycles", "10", "--cpu", "4095", "--require-rt"},
                       "require", [](const std::atomic<bool>&) {});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("error: --require-rt: not pinned to CPU 4095"), std::string::npos) << r.err;
  const RtRun replay = run_rt({"--clock", "realtime", "--can", "replay:" + std::string(ERGOLIFT_HIL_TRACES) + "/lift_start"},
                            "replay", [](const std::atomic<bool>&) {});
  EXPECT_EQ(replay.status, 2);
  EXPECT_NE(replay.err.find("--clock lockstep"), std::string::npos) << replay.err;
}

}  // namespace
