// ergolift-rt replays the recorded traces of traces/ frame by frame (ergolift-rt run --can
// replay:DIR), and a changed trace or a malformed one fails clearly.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "ergolift/platform/candump_log.hpp"
#include "ergolift/rt/trace.hpp"

namespace {

using namespace ergolift;
namespace fs = std::filesystem;

const std::string kLiftStart = std::string(ERGOLIFT_HIL_TRACES) + "/lift_start";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ergolift_hil_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

void write_text(const fs::path& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out << text;
}

struct RtRun {
  int status = -1;
  std::string out, err;
};

// ergolift-rt run with `args`, its exit status and its output.
RtRun run_rt(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string command = std::string(ERGOLIFT_RT_BIN) + " run " + args + " > '" + out.string() + "' 2> '" +
                              err.string() + "'";
  const int s = std::system(command.c_str());
  RtRun r;
  r.status = WIFEXITED(s) ? WEXITSTATUS(s) : -1;
  r.out = read_text(out);
  r.err = read_text(err);
  return r;
}

fs::path copy_trace(const std::string& name) {
  const fs::path d = temp_dir(name);
  fs::copy(kLiftStart, d / "trace", fs::copy_options::recursive);
  return d;
}

// Adds `delta` to column `column` of d/trace/cycles.csv in the run phase's rows from cycle
// `from` on.
void edit_run_rows(const fs::path& d, const std::string& column, double delta, int from = 0) {
  std::istringstream in(read_text(d / "trace" / "cycles.csv"));
  std::string line, out;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::istringstream h(line);
    std::string cell;
    while (std::getline(h, cell, ',')) header.push_back(cell);
  }
  std::size_t index = 0;
  while (index < header.size() && header[index] != column) ++index;
  ASSERT_LT(index, header.size()) << column;
  out = line + "\n";
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream l(line);
    std::string cell;
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (cells[0] == "run" && std::stoi(cells[1]) >= from) {
      char buffer[32];
      std::snprintf(buffer, sizeof buffer, "%.17g", std::stod(cells[index]) + delta);
      cells[index] = buffer;
    }
    std::string joined;
    for (std::size_t i = 0; i < cells.size(); ++i) joined += (i ? "," : "") + cells[i];
    out += joined + "\n";
  }
  write_text(d / "trace" / "cycles.csv", out);
}

TEST(HilReplay, TheRecordedLiftStartGivesTheRecordedCommandsFrameByFrame) {
  const fs::path d = temp_dir("replay");
  const RtRun r = run_rt("--can replay:" + kLiftStart + " --record " + (d / "commands.log").string(), d);
  std::printf("%s%s", r.out.c_str(), r.err.c_str());
  ASSERT_EQ(r.status, 0) << r.err;
  // Independently of ergolift-rt's own verdict: its recorded commands against the trace's.
  platform::CandumpLog trace, feedback, expected, actual;
  std::string error;
  ASSERT_TRUE(platform::read_candump(kLiftStart + "/can.log", trace, error)) << error;
  ASSERT_TRUE(platform::read_candump((d / "commands.log").string(), actual, error)) << error;
  rt::split_trace(trace, feedback, expected);
  // The enable sequence, then 100 controller ticks: a SYNC and a command frame per bus.
  EXPECT_GT(expected.frames.size(), 1000u);
  EXPECT_GT(feedback.frames.size(), 2000u);
  const rt::CommandComparison c = rt::compare_commands(expected, actual, 2);
  EXPECT_TRUE(c.match) << c.first_mismatch;
  EXPECT_EQ(c.compared, expected.frames.size());
  EXPECT_NE(r.out.find(std::to_string(c.compared) + " of " + std::to_string(c.compared) + " command frames match"),
            std::string::npos) << r.out;
  fs::remove_all(d);
}

// The replay can fail: with a base estimate drifting forward at 0.1 m/s, the controller's
// torques differ, and ergolift-rt names the first frame that does not match.
TEST(HilReplay, ADriftingBaseEstimateGivesOtherCommandsAndFails) {
  const fs::path d = copy_trace("drifting_base");
  edit_run_rows(d, "robot.nu_base[0]", 0.1);
  const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("target torque differs by"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("command frame "), std::string::npos) << r.err;
  fs::remove_all(d);
}

// The box dropping 2 cm in the middle of the trace changes the robot's commands: its PD
// correction reaches the robot's grasps (an offset present from the first cycle would not:
// the controller takes the box's offset to the person's hands at activation).
TEST(HilReplay, ABoxThatDropsGivesOtherCommandsAndFails) {
  const fs::path d = copy_trace("dropping_box");
  edit_run_rows(d, "object.p_IB[2]", -0.02, 50);
  const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
  EXPECT_EQ(r.status, 1) << r.out << r.err;
  EXPECT_NE(r.err.find("target torque differs by"), std::string::npos) << r.err;
  fs::remove_all(d);
}

// A drive that stops answering: the master reports the missing feedback with the bus and
// the joint (what the robot then does is the supervisor's; the commands go on).
TEST(HilReplay, ADriveThatStopsAnsweringIsReportedWithItsBusAndJoint) {
  const fs::path d = copy_trace("silent_drive");
  std::istringstream in(read_text(d / "trace" / "can.log"));
  std::string line, out;
  int dropped = 0, n = 0;
  while (std::getline(in, line)) {
    // Node 1 of can0 stops sending its TPDO1 after the first 2000 frames.
    if (++n > 2000 && line.find(" can0 181#") != std::string::npos) {
      ++dropped;
      continue;
    }
    out += line + "\n";
  }
  ASSERT_GT(dropped, 10);
  write_text(d / "trace" / "can.log", out);
  const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
  EXPECT_NE(r.err.find("can0 joint torso_roll (node 1): feedback missing"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find(" 0 with a drive in fault"), std::string::npos) << r.out;
  // The recorded trace itself has no such event.
  const RtRun clean = run_rt("--can replay:" + kLiftStart, d);
  EXPECT_EQ(clean.err.find("feedback missing"), std::string::npos) << clean.err;
  EXPECT_NE(clean.out.find(" 0 with a drive in fault"), std::string::npos) << clean.out;
  fs::remove_all(d);
}

TEST(HilReplay, MalformedTraceFilesGiveOneLineErrorsWithTheFileAndTheLine) {
  {
    const fs::path d = copy_trace("bad_number");
    std::string csv = read_text(d / "trace" / "cycles.csv");
    // Line 3's value of time (the fourth column) becomes text.
    std::size_t at = 0;
    for (int l = 0; l < 2; ++l) at = csv.find('\n', at) + 1;
    for (int c = 0; c < 3; ++c) at = csv.find(',', at) + 1;
    csv.replace(at, csv.find(',', at) - at, "abc");
    write_text(d / "trace" / "cycles.csv", csv);
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cycles.csv:3: time: 'abc' is not a number"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("bad_frame");
    std::string log = read_text(d / "trace" / "can.log");
    std::size_t at = 0;
    for (int l = 0; l < 6; ++l) at = log.find('\n', at) + 1;
    log.insert(at, "(0000000000.000000) can0 7G1#00\n");
    write_text(d / "trace" / "can.log", log);
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("can.log:7:"), std::string::npos) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("other_layout");
    std::string csv = read_text(d / "trace" / "cycles.csv");
    csv.replace(csv.find("human.s[0]"), 10, "human.q[0]");
    write_text(d / "trace" / "cycles.csv", csv);
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cycles.csv:1: column"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("'human.q[0]', expected 'human.s[0]'"), std::string::npos) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("cycles_backwards");
    std::string csv = read_text(d / "trace" / "cycles.csv");
    // Swap lines 3 and 4 (cycles 1 and 2).
    std::vector<std::string> lines;
    std::istringstream in(csv);
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::swap(lines[2], lines[3]);
    std::string out;
    for (const auto& l : lines) out += l + "\n";
    write_text(d / "trace" / "cycles.csv", out);
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("cycles.csv:4: cycle"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("does not follow"), std::string::npos) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("no_references");
    fs::remove(d / "trace" / "references.yaml");
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1);
    EXPECT_NE(r.err.find("references.yaml"), std::string::npos) << r.err;
    fs::remove_all(d);
  }
}

// Replaces every " FROM " of can.log's interface column by " TO " (and TO by FROM: a swap).
void swap_interfaces(const fs::path& d, const std::string& a, const std::string& b) {
  std::istringstream in(read_text(d / "trace" / "can.log"));
  std::string line, out;
  while (std::getline(in, line)) {
    const std::size_t at = line.find(')') + 2;
    const std::size_t end = line.find(' ', at);
    const std::string name = line.substr(at, end - at);
    out += line.substr(0, at) + (name == a ? b : name == b ? a : name) + line.substr(end) + "\n";
  }
  write_text(d / "trace" / "can.log", out);
}

// A gate that passes an empty or mismatched trace is a broken gate.
TEST(HilReplay, AnEmptyOrMismatchedTraceFails) {
  {
    const fs::path d = copy_trace("empty_log");
    write_text(d / "trace" / "can.log", "");
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.err.find("can.log: no frames"), std::string::npos) << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("renamed_bus");
    swap_interfaces(d, "can3", "vcan7");
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1) << r.out;
    EXPECT_NE(r.err.find("interface 'vcan7' is not a bus of the scenario (can0, can1, can2, can3, can4)"),
              std::string::npos) << r.err;
    fs::remove_all(d);
  }
  {
    const fs::path d = copy_trace("swapped_buses");
    swap_interfaces(d, "can0", "can1");
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1) << r.out << r.err;
    fs::remove_all(d);
  }
  for (const char* bad : {"nan", "inf", "-inf", "0x10", "1e999"}) {
    const fs::path d = copy_trace(std::string("value_") + bad);
    std::string csv = read_text(d / "trace" / "cycles.csv");
    std::size_t at = 0;
    for (int l = 0; l < 2; ++l) at = csv.find('\n', at) + 1;
    for (int c = 0; c < 3; ++c) at = csv.find(',', at) + 1;
    csv.replace(at, csv.find(',', at) - at, bad);
    write_text(d / "trace" / "cycles.csv", csv);
    const RtRun r = run_rt("--can replay:" + (d / "trace").string(), d);
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_NE(r.err.find(std::string("cycles.csv:3: time: '") + bad + "' is not a number"), std::string::npos)
        << r.err;
    fs::remove_all(d);
  }
}

TEST(HilReplay, BadOptionsAreUsageErrors) {
  const fs::path d = temp_dir("options");
  EXPECT_EQ(run_rt("--can tcp:1:2", d).status, 2);
  // `run` is the default command.
  const std::string no_run = std::string(ERGOLIFT_RT_BIN) + " --can replay:" + kLiftStart + " > /dev/null 2>&1";
  EXPECT_EQ(std::system(no_run.c_str()), 0);
  EXPECT_EQ(run_rt("--can udp:47001", d).status, 2);
  const RtRun r = run_rt("--can udp:47001:47002 --sensors udp:47003:47004", d);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--references"), std::string::npos) << r.err;
  fs::remove_all(d);
}

// can-utils' log2asc reads the trace: it is a candump log as can-utils writes them.
TEST(HilReplay, CanUtilsLog2ascReadsTheTrace) {
  if (std::system("command -v log2asc > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "log2asc not found (install the Debian package can-utils)";
  const fs::path d = temp_dir("log2asc");
  platform::CandumpLog trace;
  std::string error;
  ASSERT_TRUE(platform::read_candump(kLiftStart + "/can.log", trace, error)) << error;
  std::string interfaces;
  for (const auto& name : trace.interfaces) interfaces += " " + name;
  const std::string command = "log2asc -I '" + kLiftStart + "/can.log' -O '" + (d / "trace.asc").string() + "'" +
                              interfaces + " > '" + (d / "log2asc.out").string() + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(d / "log2asc.out");
  // One header, and the frames' times rising from 0 over the trace's 0.1 s: the trace is on
  // the epoch clock (a first stamp of 0 s makes log2asc print its header before every frame
  // and stamp every frame 0).
  std::size_t frames = 0, headers = 0;
  double first = -1.0, last = -1.0;
  bool rising = true;
  std::istringstream in(read_text(d / "trace.asc"));
  for (std::string l; std::getline(in, l);) {
    if (l.rfind("date ", 0) == 0) ++headers;
    if (l.find(" Rx ") == std::string::npos) continue;
    ++frames;
    const double t = std::stod(l);
    if (first < 0.0) first = t;
    rising = rising && t >= last;
    last = t;
  }
  EXPECT_EQ(frames, trace.frames.size());
  EXPECT_EQ(headers, 1u);
  EXPECT_TRUE(rising);
  EXPECT_GT(last - first, 0.09);
  EXPECT_GE(trace.frames.front().timestamp_ns, 1'000'000'000LL * 1'000'000'000LL);
  fs::remove_all(d);
}

}  // namespace
