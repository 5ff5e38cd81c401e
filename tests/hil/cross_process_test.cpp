// The whole lift with the robot computer in another process: `ergolift sim --drives udp:…`
// here, `ergolift-rt run --can udp:…` spawned beside it, in lockstep over loopback. Both run
// the robot computer's same code as the in-process CAN stack, so every measure is the same.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <random>
#include <regex>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "ergolift/platform/udp_socket.hpp"
#include "ergolift/rt/cycle_messages.hpp"
#include "ergolift/sim/simulation.hpp"

extern char** environ;

namespace {

using ergolift::sim::SimOptions;
using ergolift::sim::SimReport;
namespace fs = std::filesystem;

// Ports the OS has just handed out (free now; the test binds them again at once).
std::vector<std::uint16_t> free_ports(int n) {
  std::vector<std::unique_ptr<ergolift::platform::UdpSocket>> sockets;
  std::vector<std::uint16_t> ports;
  std::string error;
  for (int i = 0; i < n; ++i) {
    sockets.push_back(ergolift::platform::UdpSocket::open("127.0.0.1", 0, 0, error));
    if (!sockets.back()) ADD_FAILURE() << error;
    else ports.push_back(sockets.back()->local_port());
  }
  return ports;
}

SimOptions lift(const std::string& drives) {
  SimOptions opt;
  opt.scenario = std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";
  opt.motion = "lift";
  opt.drives = drives;
  return opt;
}

struct LockstepRun {
  SimReport report;
  std::string sim_error, rt_out;
  int rt_status = -1;
  std::uint64_t sent = 0;  // foreign datagrams
};

// The lift over the tunnel. With `foreign`, a process-local sender that is not the
// simulator throws datagrams at the robot computer's two ports all through the lift: random
// bytes, well-formed stop messages and sensor messages of another layout.
LockstepRun lockstep_lift(bool foreign, const std::string& inject = "") {
  LockstepRun run;
  const std::vector<std::uint16_t> p = free_ports(4);
  if (p.size() != 4u) return run;
  const fs::path dir = fs::temp_directory_path() / ("ergolift_cross_process_" + std::to_string(getpid()) +
                                                    (foreign ? "_foreign" : "") + (inject.empty() ? "" : "_inject"));
  fs::remove_all(dir);
  fs::create_directories(dir);
  SimOptions opt = lift("udp:" + std::to_string(p[0]) + ":" + std::to_string(p[1]));
  opt.sensors = "udp:" + std::to_string(p[2]) + ":" + std::to_string(p[3]);
  opt.references_out = (dir / "references.yaml").string();
  opt.inject = inject;
  std::thread sim([&] {
    try {
      run.report = ergolift::sim::run_paper_simulation(opt);
    } catch (const std::exception& e) {
      run.sim_error = e.what();
    }
  });
  // The robot computer starts once the simulator has written the reference postures.
  for (int i = 0; i < 600 && !fs::exists(opt.references_out); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  std::vector<std::string> args{ERGOLIFT_RT_BIN, "run",
                                "--can", "udp:" + std::to_string(p[1]) + ":" + std::to_string(p[0]),
                                "--sensors", "udp:" + std::to_string(p[3]) + ":" + std::to_string(p[2]),
                                "--references", opt.references_out};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const fs::path out = dir / "rt.out";
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = 0;
  const bool spawned = posix_spawn(&pid, ERGOLIFT_RT_BIN, &files, nullptr, argv.data(), environ) == 0;
  posix_spawn_file_actions_destroy(&files);
  std::atomic<bool> done{false};
  std::thread noise([&] {
    if (!foreign) return;
    std::string error;
    auto to_sensors = ergolift::platform::UdpSocket::open("127.0.0.1", 0, p[3], error);
    auto to_can = ergolift::platform::UdpSocket::open("127.0.0.1", 0, p[1], error);
    if (!to_sensors || !to_can) return;
    std::mt19937 rng(7);
    std::vector<std::uint8_t> bytes(64);
    std::vector<double> values(3, 1.0);
    // Early in the lift, all of them while the robot computer runs.
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    for (int k = 0; k < 10000 && !done.load(); ++k) {
      ergolift::rt::MessageHeader h;
      std::size_t n = 0;
      if (k % 3 == 0) {  // a stop message
        h.phase = ergolift::rt::Phase::stop;
        n = ergolift::rt::encode_message(h, values.data(), bytes.data());
      } else if (k % 3 == 1) {  // a sensor message of another layout
        h.phase = ergolift::rt::Phase::run;
        h.n_values = 3;
        n = ergolift::rt::encode_message(h, values.data(), bytes.data());
      } else {
        n = 1 + rng() % 63;
        for (std::size_t i = 0; i < n; ++i) bytes[i] = static_cast<std::uint8_t>(rng());
      }
      (void)(k % 2 == 0 ? to_sensors : to_can)->send(bytes.data(), n);
      ++run.sent;
      std::this_thread::sleep_for(std::chrono::microseconds(20));
    }
  });
  sim.join();
  done.store(true);
  noise.join();
  int status = 0;
  if (spawned) waitpid(pid, &status, 0);
  run.rt_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(out);
  std::getline(in, run.rt_out, '\0');
  fs::remove_all(dir);
  return run;
}

void expect_same_measures(const SimReport& udp, const SimReport& memory) {
  EXPECT_EQ(udp.ticks, memory.ticks);
  EXPECT_EQ(udp.qp_failed_ticks, 0);
  for (int a = 0; a < 3; ++a) {
    EXPECT_DOUBLE_EQ(udp.position_error[a].max, memory.position_error[a].max) << "axis " << a;
    EXPECT_DOUBLE_EQ(udp.position_error[a].rms, memory.position_error[a].rms) << "axis " << a;
  }
  EXPECT_DOUBLE_EQ(udp.orientation_error.max, memory.orientation_error.max);
  EXPECT_DOUBLE_EQ(udp.compression_min, memory.compression_min);
  EXPECT_DOUBLE_EQ(udp.planned_compression_min, memory.planned_compression_min);
  EXPECT_DOUBLE_EQ(udp.cop_margin_min, memory.cop_margin_min);
  EXPECT_DOUBLE_EQ(udp.torque_ratio_max, memory.torque_ratio_max);
  EXPECT_DOUBLE_EQ(udp.psi_max, memory.psi_max);
  EXPECT_DOUBLE_EQ(udp.follow_error_max, memory.follow_error_max);
  EXPECT_DOUBLE_EQ(udp.human_torque_rms, memory.human_torque_rms);
  EXPECT_DOUBLE_EQ(udp.human_torque_reduction, memory.human_torque_reduction);
}

TEST(CrossProcess, TheLiftOverTheUdpTunnelGivesTheInProcessCanStacksMeasures) {
  const SimReport memory = ergolift::sim::run_paper_simulation(lift("memory"));
  ASSERT_FALSE(memory.failed) << memory.failure;
  const LockstepRun run = lockstep_lift(false);
  ASSERT_TRUE(run.sim_error.empty()) << run.sim_error;
  EXPECT_EQ(run.rt_status, 0) << run.rt_out;
  ASSERT_FALSE(run.report.failed) << run.report.failure;
  expect_same_measures(run.report, memory);
  std::printf("%s", ergolift::sim::report_summary(run.report).c_str());
}

// 10^4 datagrams from another sender during the lift — random bytes, stop messages, sensor
// messages of another layout — change nothing: the robot computer drops and counts them.
TEST(CrossProcess, ForeignDatagramsDuringTheLiftChangeNothing) {
  const SimReport memory = ergolift::sim::run_paper_simulation(lift("memory"));
  ASSERT_FALSE(memory.failed) << memory.failure;
  const LockstepRun run = lockstep_lift(true);
  ASSERT_TRUE(run.sim_error.empty()) << run.sim_error;
  EXPECT_EQ(run.rt_status, 0) << run.rt_out;
  ASSERT_FALSE(run.report.failed) << run.report.failure;
  expect_same_measures(run.report, memory);
  std::printf("%llu foreign datagrams sent; ergolift-rt: %s", static_cast<unsigned long long>(run.sent),
              run.rt_out.c_str());
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.rt_out, m, std::regex(R"(([0-9]+) datagrams from other senders dropped)")))
      << run.rt_out;
  EXPECT_EQ(run.sent, 10000u);
  EXPECT_EQ(std::stoull(m[1].str()), run.sent);
}

// Malformed datagrams from the robot computer's own peer (the simulator's socket), two
// before each run cycle's message from 0.5 s — random bytes, truncated sensor messages,
// reports, sensor messages of another layout — change nothing: each is dropped and counted.
TEST(CrossProcess, MalformedDatagramsFromThePeerDuringTheLiftChangeNothing) {
  const SimReport memory = ergolift::sim::run_paper_simulation(lift("memory"));
  ASSERT_FALSE(memory.failed) << memory.failure;
  const LockstepRun run = lockstep_lift(false, "peer_garbage:2@0.5");
  ASSERT_TRUE(run.sim_error.empty()) << run.sim_error;
  EXPECT_EQ(run.rt_status, 0) << run.rt_out;
  ASSERT_FALSE(run.report.failed) << run.report.failure;
  expect_same_measures(run.report, memory);
  std::printf("%llu malformed datagrams sent by the peer; ergolift-rt: %s",
              static_cast<unsigned long long>(run.report.peer_malformed_sent), run.rt_out.c_str());
  EXPECT_GE(run.report.peer_malformed_sent, 10000u);
  std::smatch m;
  ASSERT_TRUE(std::regex_search(run.rt_out, m, std::regex(R"(sensors: ([0-9]+) malformed and ([0-9]+) of another layout dropped)")))
      << run.rt_out;
  EXPECT_EQ(std::stoull(m[1].str()) + std::stoull(m[2].str()), run.report.peer_malformed_sent);
  EXPECT_EQ(std::stoull(m[2].str()), run.report.peer_malformed_sent / 4);
}

// Without a robot computer the simulator gives up with a clear error, not a hang.
TEST(CrossProcess, NoRobotComputerIsAClearError) {
  const std::vector<std::uint16_t> p = free_ports(4);
  ASSERT_EQ(p.size(), 4u);
  SimOptions opt = lift("udp:" + std::to_string(p[0]) + ":" + std::to_string(p[1]));
  opt.sensors = "udp:" + std::to_string(p[2]) + ":" + std::to_string(p[3]);
  opt.duration = 0.01;
  opt.robot_computer_timeout_ms = 300;
  opt.robot_computer_startup_ms = 300;
  try {
    ergolift::sim::run_paper_simulation(opt);
    FAIL() << "expected an error";
  } catch (const std::exception& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("no robot computer (ergolift-rt run) answered"), std::string::npos) << what;
  }
}

}  // namespace
