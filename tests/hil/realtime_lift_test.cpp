// The paper's whole pipeline across processes on loopback, every one on its own clock:
//   ergolift sim --realtime --human suit   the world at wall-clock time, its CiA 402 drives on
//                                          the UDP tunnel, the base IMU and the feet's forces
//                                          on the sensors socket, the suit and shoes as ROS 2
//                                          Imu and WrenchStamped over DDS;
//   ergolift stream --input dds            the person's state estimated from the suit, over DDS;
//   ergolift-rt run --clock realtime       the robot computer: the drives' master, its own
//                                          estimates of the base and the box, the controller;
// and this test, which starts them and reads their reports. The lift completes: no fall, no
// QP failure streak, no lost process (the simulator fails the run on a fall or a streak and
// exits 1; each process must exit 0), the grasp compression at least 20 N, the box within
// 2 cm of its desired position on every axis, and the person's torque reduction reported.
// The DDS sample ages, the overruns and the worst wake-up latency are printed.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/platform/udp_socket.hpp"

extern char** environ;

namespace {

namespace fs = std::filesystem;
using namespace ergolift;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::uint16_t free_port() {
  std::string error;
  auto s = platform::UdpSocket::open("127.0.0.1", 0, 0, error);
  return s ? s->local_port() : 0;
}

struct Process {
  pid_t pid = 0;
  fs::path out, err;
  int status = -1;
};

Process spawn(std::vector<std::string> args, const fs::path& dir, const std::string& name) {
  Process p;
  p.out = dir / (name + ".out");
  p.err = dir / (name + ".err");
  posix_spawn_file_actions_t files;
  posix_spawn_file_actions_init(&files);
  posix_spawn_file_actions_addopen(&files, 1, p.out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_addopen(&files, 2, p.err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  if (posix_spawn(&p.pid, args[0].c_str(), &files, nullptr, argv.data(), environ) != 0) p.pid = 0;
  posix_spawn_file_actions_destroy(&files);
  return p;
}

// Waits for the process up to `deadline`, then kills it (status -1: lost or hung).
void finish(Process& p, std::chrono::steady_clock::time_point deadline) {
  if (p.pid == 0) return;
  int status = 0;
  for (;;) {
    const pid_t r = waitpid(p.pid, &status, WNOHANG);
    if (r == p.pid) {
      p.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
      return;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(p.pid, SIGKILL);
      waitpid(p.pid, &status, 0);
      p.status = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

double figure(const std::string& text, const std::string& pattern) {
  std::smatch m;
  if (!std::regex_search(text, m, std::regex(pattern))) return -1.0;
  return std::stod(m[1].str());
}

struct PipelineRun {
  Process sim, rt, stream;
  std::string sim_out, rt_out, stream_out, report;
};

// The four processes through the lift; with stall_s > 0, ergolift stream stopped (SIGSTOP)
// at stall_at_s after the robot computer started, for stall_s: the person's data stop.
PipelineRun run_pipeline(double stall_at_s = 0.0, double stall_s = 0.0) {
  PipelineRun run;
  // A discovery tag of this run's own: other DDS programs on the machine do not cross in.
  const std::string uri = "file://" + std::string(msg::kLoopbackConfigPath) + ",<Discovery><Tag>ergolift-lift-" +
                          std::to_string(getpid()) + "</Tag></Discovery>";
  setenv("CYCLONEDDS_URI", uri.c_str(), 1);
  const fs::path dir = fs::temp_directory_path() / ("ergolift_realtime_lift_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string rt_can = std::to_string(free_port()), sim_can = std::to_string(free_port());
  const std::string rt_sensors = std::to_string(free_port()), sim_sensors = std::to_string(free_port());
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(150);

  run.stream = spawn({ERGOLIFT_STREAM_BIN, "--input", "dds", "--wait-timeout", "90", "--idle-timeout", "3",
                      "--loop-only"},
                     dir, "stream");
  run.sim = spawn({ERGOLIFT_SIM_BIN, "--motion", "lift", "--realtime", "--human", "suit", "--drives",
                   "udp:" + sim_can + ":" + rt_can, "--sensors", "udp:" + sim_sensors + ":" + rt_sensors,
                   "--out", (dir / "sim").string(), "--no-plots"},
                  dir, "sim");
  if (run.stream.pid == 0 || run.sim.pid == 0) return run;
  // The simulator writes the robot's references before it waits for the robot computer.
  const fs::path references = dir / "sim" / "references.yaml";
  while (!fs::exists(references) && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  if (!fs::exists(references)) return run;
  // This machine is not real-time: a process descheduled for a few milliseconds overruns
  // three cycles in a row, or leaves the drives without the world's feedback for five (seen:
  // the simulator stalled 3.3 ms and all 22 drives missed 9 cycles), which on a robot
  // computer engages safe hold (the defaults, supervisor_overrun_ticks 3 and
  // supervisor_feedback_lost_ticks 5) and here would only measure the machine. The test asks
  // for 25 consecutive cycles of either, so that the pipeline is what it measures.
  const fs::path parameters = dir / "parameters.yaml";
  std::ofstream(parameters) << "supervisor_overrun_ticks: 25\nsupervisor_feedback_lost_ticks: 25\n";
  run.rt = spawn({ERGOLIFT_RT_BIN, "run", "--clock", "realtime", "--can", "udp:" + rt_can + ":" + sim_can,
                  "--sensors", "udp:" + rt_sensors + ":" + sim_sensors, "--human", "dds", "--references",
                  references.string(), "--parameters", parameters.string()},
                 dir, "rt");
  if (stall_s > 0.0 && run.rt.pid != 0) {
    std::this_thread::sleep_for(std::chrono::duration<double>(stall_at_s));
    kill(run.stream.pid, SIGSTOP);
    std::this_thread::sleep_for(std::chrono::duration<double>(stall_s));
    kill(run.stream.pid, SIGCONT);
  }
  finish(run.sim, deadline);
  finish(run.rt, deadline);
  finish(run.stream, deadline);
  run.sim_out = read_text(run.sim.out) + read_text(run.sim.err);
  run.rt_out = read_text(run.rt.out);
  run.stream_out = read_text(run.stream.err);
  run.report = read_text(dir / "sim" / "report.json");
  std::printf("--- ergolift sim\n%s--- ergolift-rt\n%s%s--- ergolift stream\n%s", run.sim_out.c_str(),
              run.rt_out.c_str(), read_text(run.rt.err).substr(0, 2000).c_str(), run.stream_out.c_str());
  fs::remove_all(dir);
  return run;
}

TEST(RealtimeLift, TheWholePipelineLiftsTheBoxAcrossFourProcesses) {
  const PipelineRun run = run_pipeline();
  const std::string &sim_out = run.sim_out, &rt_out = run.rt_out, &stream_out = run.stream_out, &report = run.report;
  EXPECT_EQ(run.sim.status, 0) << "ergolift sim failed or was lost";
  EXPECT_EQ(run.rt.status, 0) << "ergolift-rt failed or was lost";
  EXPECT_EQ(run.stream.status, 0) << "ergolift stream failed or was lost";
  ASSERT_NE(sim_out.find(": completed"), std::string::npos) << sim_out;
  // The simulator's measures, from its report.
  EXPECT_GE(figure(report, R"("grasp_compression_min": ([0-9.e+-]+))"), 20.0) << report;
  for (const char* axis : {"x", "y", "z"}) {
    const double e = figure(report, std::string("\"") + axis + R"(": \{"max": ([0-9.e+-]+))");
    EXPECT_GE(e, 0.0) << axis << "\n" << report;
    EXPECT_LT(e, 0.02) << axis;
  }
  const double reduction = figure(report, R"("reduction_percent": ([0-9.e+-]+))");
  EXPECT_GT(reduction, 0.0) << report;
  // The robot computer ran the controller every cycle of the lift, the person from DDS.
  EXPECT_GE(figure(rt_out, R"(, ([0-9]+) ticks, )"), 5900.0) << rt_out;
  EXPECT_LT(figure(rt_out, R"(longest streak ([0-9]+)\))"), 10.0) << rt_out;
  EXPECT_GE(figure(rt_out, R"(([0-9]+) samples in the cycles)"), 500.0) << rt_out;
  EXPECT_EQ(figure(rt_out, R"(([0-9]+) rejected by the reader)"), 0.0) << rt_out;
  EXPECT_GE(figure(stream_out, R"(published ([0-9]+) samples)"), 500.0) << stream_out;

  std::printf("four-process lift: DDS age on reaching a cycle p50 %.2f ms, p99 %.2f ms; robot computer overruns %.0f, "
              "worst wake-up %.0f us; world overruns %.0f, worst wake-up %.0f us; person's torque %.1f %% less\n",
              figure(rt_out, R"(age on reaching a cycle p50 ([0-9.e+-]+) ms)"),
              figure(rt_out, R"(age on reaching a cycle p50 [0-9.e+-]+ ms, p99 ([0-9.e+-]+) ms)"),
              figure(rt_out, R"(overruns ([0-9]+))"), figure(rt_out, R"(wake-up latency p50 [0-9.]+ us, p99 [0-9.]+ us, max ([0-9.]+) us)"),
              figure(sim_out, R"(periods, ([0-9]+) overruns)"), figure(sim_out, R"(wake-up p99 [0-9]+ us, max ([0-9]+) us)"),
              reduction);
  EXPECT_NE(rt_out.find("hold -> collaborate"), std::string::npos) << rt_out;
  EXPECT_EQ(rt_out.find("safe_hold"), std::string::npos) << rt_out;
}

// The person's data stop for a second in the middle of the lift (the stream frozen): the
// supervisor goes to safe hold on the stale data (the robot keeps its posture with the box),
// returns to hold and collaboration once the data are back, and the lift goes on: the robot
// stays up, the box is held, no torque beyond its limit.
TEST(RealtimeLift, ThePersonsDataStoppingForASecondEngagesSafeHoldAndTheLiftGoesOn) {
  const PipelineRun run = run_pipeline(3.5, 1.0);
  EXPECT_EQ(run.sim.status, 0) << "ergolift sim failed or was lost";
  EXPECT_EQ(run.rt.status, 0) << "ergolift-rt failed or was lost";
  EXPECT_EQ(run.stream.status, 0) << "ergolift stream failed or was lost";
  ASSERT_NE(run.sim_out.find(": completed"), std::string::npos) << run.sim_out;
  EXPECT_NE(run.rt_out.find("collaborate -> safe_hold at cycle"), std::string::npos) << run.rt_out;
  EXPECT_NE(run.rt_out.find("(person's data stale or invalid)"), std::string::npos) << run.rt_out;
  EXPECT_NE(run.rt_out.find("safe_hold -> hold"), std::string::npos) << run.rt_out;
  EXPECT_NE(run.rt_out.find("final state collaborate"), std::string::npos) << run.rt_out;
  EXPECT_GE(figure(run.report, R"("grasp_compression_min": ([0-9.e+-]+))"), 20.0) << run.report;
  EXPECT_GT(figure(run.report, R"("robot_cop_margin_min": ([0-9.e+-]+))"), 0.0) << run.report;  // stayed up
  EXPECT_LE(figure(run.report, R"("robot_torque_ratio_max": ([0-9.e+-]+))"), 1.0) << run.report;
  for (const char* axis : {"x", "y", "z"})
    EXPECT_LT(figure(run.report, std::string("\"") + axis + R"(": \{"max": ([0-9.e+-]+))"), 0.05) << axis;
}

}  // namespace
