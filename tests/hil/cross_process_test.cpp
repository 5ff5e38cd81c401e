// The whole lift with the robot computer in another process: `ergolift sim --drives udp:…`
// here, `ergolift-rt run --can udp:…` spawned beside it, in lockstep over loopback. Both run
// the robot computer's same code as the in-process CAN stack, so every measure is the same.
#include <gtest/gtest.h>

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <exception>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "ergolift/platform/udp_socket.hpp"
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

TEST(CrossProcess, TheLiftOverTheUdpTunnelGivesTheInProcessCanStacksMeasures) {
  const SimReport memory = ergolift::sim::run_paper_simulation(lift("memory"));
  ASSERT_FALSE(memory.failed) << memory.failure;

  const std::vector<std::uint16_t> p = free_ports(4);
  ASSERT_EQ(p.size(), 4u);
  const fs::path dir = fs::temp_directory_path() / ("ergolift_cross_process_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  SimOptions opt = lift("udp:" + std::to_string(p[0]) + ":" + std::to_string(p[1]));
  opt.sensors = "udp:" + std::to_string(p[2]) + ":" + std::to_string(p[3]);
  opt.references_out = (dir / "references.yaml").string();
  SimReport udp;
  std::string sim_error;
  std::thread sim([&] {
    try {
      udp = ergolift::sim::run_paper_simulation(opt);
    } catch (const std::exception& e) {
      sim_error = e.what();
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
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, ERGOLIFT_RT_BIN, nullptr, nullptr, argv.data(), environ), 0);
  sim.join();
  int status = 0;
  waitpid(pid, &status, 0);
  fs::remove_all(dir);
  ASSERT_TRUE(sim_error.empty()) << sim_error;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << "ergolift-rt exit status " << status;
  ASSERT_FALSE(udp.failed) << udp.failure;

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
  std::printf("%s", ergolift::sim::report_summary(udp).c_str());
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
