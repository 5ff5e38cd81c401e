// candump -l log format: exact lines, a byte-identical round trip of a recorded session,
// malformed lines with their line numbers, can-utils' log2asc reading our logs, replay.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "drive_harness.hpp"
#include "ergolift/platform/candump_log.hpp"
#include "ergolift/platform/memory_bus.hpp"

namespace {

using namespace ergolift;
namespace fs = std::filesystem;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("ergolift_can_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(CandumpLog, FormatsLinesAsCandumpDoes) {
  can::Frame f;
  f.timestamp_ns = 1'436'509'052'249'713'000;
  f.id = 0x44;
  f.length = 5;
  const std::uint8_t d[] = {0x2A, 0x36, 0x6C, 0x2B, 0xBA};
  std::copy(d, d + 5, f.data.begin());
  EXPECT_EQ(platform::format_candump_line(f, "vcan0"), "(1436509052.249713) vcan0 044#2A366C2BBA");
  f.flags = can::frame_flag::extended;
  f.id = 0x1ABCDEF;
  EXPECT_EQ(platform::format_candump_line(f, "can1", 5),
            "(1436509052.249713)  can1 01ABCDEF#2A366C2BBA");
  f.flags = can::frame_flag::fd | can::frame_flag::bit_rate_switch;
  f.id = 0x181;
  f.length = 12;
  EXPECT_EQ(platform::format_candump_line(f, "can0"),
            "(1436509052.249713) can0 181##12A366C2BBA00000000000000");
  f.flags = can::frame_flag::remote;
  f.length = 0;
  EXPECT_EQ(platform::format_candump_line(f, "can0"), "(1436509052.249713) can0 181#R");
  f.flags = can::frame_flag::error;
  f.id = can::error_class::bus_off;
  f.length = 8;
  f.data.fill(0);
  EXPECT_EQ(platform::format_candump_line(f, "can0"),
            "(1436509052.249713) can0 20000040#0000000000000000");
  f = can::Frame{};
  f.timestamp_ns = 12'000'001'000;
  EXPECT_EQ(platform::format_candump_line(f, "can0"), "(0000000012.000001) can0 000#");
}

TEST(CandumpLog, ParsesEveryKindOfLineAndRewritesItIdentically) {
  const std::string text =
      "(1700000000.000100) can0 181#3700E8030000F401\n"
      "(1700000000.000101) can0 281#A086010000\n"
      "(1700000000.000200) can1 181##13700070000000000000000000A000000\n"
      "(1700000000.000300) can1 1FFFFFFF#\n"
      "(1700000000.000400) can0 123#R\n"
      "(1700000000.000401) can0 123#R8\n"
      "(1700000000.000500) can0 20000044#0010000000000000\n"
      "(1700000000.000600) can1 200##5000102030405060708090A0B\n"
      "(1700000000.000700) can0 080#\n";
  platform::CandumpLog log;
  std::string error;
  ASSERT_TRUE(platform::parse_candump(text, "inline.log", log, error)) << error;
  ASSERT_EQ(log.frames.size(), 9u);
  ASSERT_EQ(log.interfaces, (std::vector<std::string>{"can0", "can1"}));
  EXPECT_EQ(log.frames[0].length, 8);
  EXPECT_EQ(log.frames[2].length, 16);
  EXPECT_TRUE(log.frames[2].is_fd());
  EXPECT_TRUE(log.frames[2].flags & can::frame_flag::bit_rate_switch);
  EXPECT_EQ(log.frames[2].bus, 1);
  EXPECT_TRUE(log.frames[3].is_extended());
  EXPECT_TRUE(log.frames[4].is_remote());
  EXPECT_EQ(log.frames[5].length, 8);
  EXPECT_TRUE(log.frames[6].is_error());
  EXPECT_EQ(log.frames[6].id, can::error_class::bus_off | can::error_class::controller);
  EXPECT_EQ(log.frames[6].data[1], can::controller_error::rx_passive);
  EXPECT_EQ(log.frames[7].length, 12);
  EXPECT_EQ(log.fdf_marker[7], 1);  // flags nibble 5 = BRS | FDF
  EXPECT_EQ(log.frames[8].timestamp_ns, 1'700'000'000'000'700'000);
  EXPECT_EQ(platform::format_candump(log), text);
}

// Frames of a real session: the master enabling and commanding the paper's 22 drives.
platform::CandumpLog record_session() {
  test::DriveHarness h(test::paper_drives());
  platform::CandumpLog log;
  for (const auto& b : h.config().buses) log.channel(b.interface);
  // Record what a sniffer on every bus sees by replaying the master and the drives.
  can::DriveMaster<32, 8> master;
  can::MasterConfig<32, 8> mc;
  std::string error;
  EXPECT_TRUE(platform::make_master_config(h.config(), mc, error));
  EXPECT_EQ(master.configure(mc), can::ConfigStatus::ok);
  sim::SimulatedDriveGroup drives;
  std::vector<std::size_t> slot(h.config().buses.size(), 0);
  for (const auto& j : h.config().joints) {
    sim::SimulatedDriveSettings s;
    s.node = j.node;
    s.bus = static_cast<std::uint8_t>(j.bus);
    s.kind = h.config().buses[j.bus].kind;
    s.packed_commands = true;
    s.packed_slot = static_cast<std::uint8_t>(slot[j.bus]++);
    s.scaling = j.scaling;
    drives.add(s);
  }
  std::int64_t now = 1'700'000'000'000'000'000;
  std::vector<can::Frame> from_drives;
  drives.power_on(now, from_drives);
  master.request_enable();
  can::DriveMaster<32, 8>::BusFrames out;
  for (int cycle = 0; cycle < 60; ++cycle) {
    now += 1'000'000;
    drives.tick(now, from_drives);
    for (auto f : from_drives) {
      master.receive(f);
      log.frames.push_back(f);
    }
    from_drives.clear();
    master.update(now);
    for (std::size_t j = 0; j < 22; ++j) master.set_torque(j, 0.5 * std::sin(0.1 * cycle + j));
    for (std::uint8_t b = 0; b < master.bus_count(); ++b) {
      master.emit(b, out);
      for (can::Frame f : out) {
        f.bus = b;
        f.timestamp_ns = now + 10'000;
        log.frames.push_back(f);
        drives.on_frame(f, now + 10'000 + 5'000, from_drives);
      }
    }
  }
  log.fdf_marker.assign(log.frames.size(), 0);
  return log;
}

TEST(CandumpLog, RoundTripOfARecordedSessionIsByteIdentical) {
  const platform::CandumpLog log = record_session();
  ASSERT_GT(log.frames.size(), 1500u);
  const fs::path dir = temp_dir();
  const fs::path first = dir / "session.log";
  const fs::path second = dir / "session_again.log";
  std::string error;
  ASSERT_TRUE(platform::write_candump(first.string(), log, error)) << error;
  platform::CandumpLog back;
  ASSERT_TRUE(platform::read_candump(first.string(), back, error)) << error;
  ASSERT_EQ(back.frames.size(), log.frames.size());
  for (std::size_t i = 0; i < log.frames.size(); ++i) {
    ASSERT_TRUE(can::same_content(back.frames[i], log.frames[i])) << "frame " << i;
    ASSERT_EQ(back.frames[i].bus, log.frames[i].bus);
    ASSERT_EQ(back.frames[i].timestamp_ns, log.frames[i].timestamp_ns);
  }
  ASSERT_TRUE(platform::write_candump(second.string(), back, error)) << error;
  EXPECT_EQ(read_text(first), read_text(second));
  EXPECT_FALSE(fs::exists(first.string() + ".partial"));
  fs::remove_all(dir);
}

TEST(CandumpLog, MalformedLinesNameTheFileAndLine) {
  struct Case {
    const char* line;
    const char* message;
  };
  const Case cases[] = {
      {"1700000000.000100 can0 181#00", "expected '(seconds.microseconds)'"},
      {"(1700000000.0001) can0 181#00", "6 digits of microseconds"},
      {"(1700000000.000100) can0", "expected an interface name and a frame"},
      {"(1700000000.000100) can0 18#00", "3 (11-bit) or 8 (29-bit) hex digits"},
      {"(1700000000.000100) can0 1G1#00", "identifier is not hexadecimal"},
      {"(1700000000.000100) can0 181#0", "pairs of hex digits"},
      {"(1700000000.000100) can0 181#000102030405060708", "more than 8 data bytes"},
      {"(1700000000.000100) can0 181##1000102030405060708", "CAN FD length 9"},
      {"(1700000000.000100) can0 181##9", "flags digit 0..7"},
      {"(1700000000.000100) can0 181#R9", "length digit 0..8"},
      {"(1700000000.000100) can0 881#00", "above 7FF"},
      {"(17000000000.000100) can0 181#00", "timestamp seconds above"},
  };
  for (const Case& c : cases) {
    const std::string text = std::string("(1700000000.000000) can0 080#\n\n") + c.line + "\n";
    platform::CandumpLog log;
    std::string error;
    EXPECT_FALSE(platform::parse_candump(text, "trace.log", log, error)) << c.line;
    EXPECT_EQ(error.rfind("trace.log:3: ", 0), 0u) << error;
    EXPECT_NE(error.find(c.message), std::string::npos) << error;
    EXPECT_NE(error.find(c.line), std::string::npos) << error;
    EXPECT_EQ(error.find('\n'), std::string::npos);
  }
  platform::CandumpLog log;
  std::string error;
  EXPECT_FALSE(platform::read_candump("/nonexistent/x.log", log, error));
  EXPECT_NE(error.find("/nonexistent/x.log"), std::string::npos);
}

// can-utils' log2asc (Debian package can-utils) must read our logs: every frame comes out.
TEST(CandumpLog, CanUtilsLog2ascAcceptsOurLogs) {
  if (std::system("command -v log2asc > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "log2asc not found (install the Debian package can-utils)";
  const fs::path dir = temp_dir();
  const fs::path log_path = dir / "for_log2asc.log";
  const fs::path asc_path = dir / "for_log2asc.asc";
  platform::CandumpLog log;
  std::string error;
  ASSERT_TRUE(platform::parse_candump(
      "(1700000000.000100) can0 181#3700E8030000F401\n"
      "(1700000000.000200) can1 181##13700070000000000000000000A000000\n"
      "(1700000000.000300) can0 20000040#0000000000000000\n"
      "(1700000000.000400) can1 200##1000102030405060708090A0B\n"
      "(1700000000.000500) can0 080#\n",
      "inline.log", log, error)) << error;
  // Plus a whole recorded session.
  const platform::CandumpLog session = record_session();
  ASSERT_TRUE(platform::write_candump(log_path.string(), log, error)) << error;
  const std::string command = "log2asc -I " + log_path.string() + " -O " + asc_path.string() +
                              " can0 can1 > " + (dir / "log2asc.out").string() + " 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir / "log2asc.out");
  const std::string asc = read_text(asc_path);
  EXPECT_NE(asc.find("1  181             Rx   d 8 37 00 E8 03 00 00 F4 01"), std::string::npos)
      << asc;
  EXPECT_NE(asc.find("CANFD   2 Rx        181"), std::string::npos) << asc;
  EXPECT_NE(asc.find("1  ErrorFrame"), std::string::npos) << asc;
  EXPECT_NE(asc.find("CANFD   2 Rx        200"), std::string::npos) << asc;
  EXPECT_NE(asc.find("1  80              Rx   d 0"), std::string::npos) << asc;

  ASSERT_TRUE(platform::write_candump(log_path.string(), session, error)) << error;
  std::string ifaces;
  for (const auto& name : session.interfaces) ifaces += " " + name;
  const std::string command2 = "log2asc -I " + log_path.string() + " -O " + asc_path.string() +
                               ifaces + " > " + (dir / "log2asc.out").string() + " 2>&1";
  ASSERT_EQ(std::system(command2.c_str()), 0) << read_text(dir / "log2asc.out");
  const std::string asc2 = read_text(asc_path);
  std::size_t rx_lines = 0;
  for (std::size_t p = asc2.find(" Rx "); p != std::string::npos; p = asc2.find(" Rx ", p + 1))
    ++rx_lines;
  EXPECT_EQ(rx_lines, session.frames.size());
  fs::remove_all(dir);
}

// asc2log and python-can end each line with the direction: " R" received, " T" sent.
TEST(CandumpLog, ReadsTheDirectionSuffixOfAsc2logAndPythonCan) {
  platform::CandumpLog plain, suffixed;
  std::string error;
  ASSERT_TRUE(platform::parse_candump("(1700000000.000100) can0 181#3700E8030000F401\n"
                                      "(1700000000.000200) can0 123#R\n"
                                      "(1700000000.000300) can1 080#\n",
                                      "plain.log", plain, error)) << error;
  ASSERT_TRUE(platform::parse_candump("(1700000000.000100) can0 181#3700E8030000F401 R\n"
                                      "(1700000000.000200) can0 123#R T\n"
                                      "(1700000000.000300) can1 080# R\n",
                                      "suffixed.log", suffixed, error)) << error;
  EXPECT_EQ(platform::format_candump(suffixed), platform::format_candump(plain));
  EXPECT_FALSE(platform::parse_candump("(1700000000.000100) can0 181#37 X\n", "x.log", suffixed, error));
  EXPECT_NE(error.find("x.log:1: "), std::string::npos) << error;

  // Both ways through can-utils: our log → log2asc → asc2log → our reader, frame for frame.
  if (std::system("command -v log2asc > /dev/null 2>&1 && command -v asc2log > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "log2asc or asc2log not found (install the Debian package can-utils)";
  const fs::path dir = temp_dir();
  const platform::CandumpLog session = record_session();
  ASSERT_TRUE(platform::write_candump((dir / "ours.log").string(), session, error)) << error;
  std::string ifaces;
  for (const auto& name : session.interfaces) ifaces += " " + name;
  const std::string command = "cd " + dir.string() + " && log2asc -I ours.log -O x.asc" + ifaces +
                              " > out.txt 2>&1 && asc2log -I x.asc -O back.log >> out.txt 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << read_text(dir / "out.txt");
  platform::CandumpLog back;
  ASSERT_TRUE(platform::read_candump((dir / "back.log").string(), back, error)) << error;
  ASSERT_EQ(back.frames.size(), session.frames.size());
  for (std::size_t i = 0; i < back.frames.size(); ++i) {
    EXPECT_EQ(back.frames[i].id, session.frames[i].id) << i;
    EXPECT_EQ(back.frames[i].length, session.frames[i].length) << i;
    EXPECT_EQ(back.interfaces[back.frames[i].bus], session.interfaces[session.frames[i].bus]) << i;
  }
  fs::remove_all(dir);
}

TEST(CandumpLog, RandomLinesNeverCrashTheParser) {
  std::mt19937 random(8);
  const std::string alphabet = "()0123456789.ABCDEFabcdef#R_ can\t-xyz";
  const std::string seed = "(1700000000.000100) can0 181##13700E8030000F401";
  std::size_t accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::string line = seed;
    const int edits = 1 + static_cast<int>(random() % 6);
    for (int e = 0; e < edits; ++e) {
      const std::size_t at = random() % (line.size() + 1);
      switch (random() % 3) {
        case 0: line.insert(at, 1, alphabet[random() % alphabet.size()]); break;
        case 1: if (at < line.size()) line.erase(at, 1); break;
        default: if (at < line.size()) line[at] = alphabet[random() % alphabet.size()]; break;
      }
    }
    can::Frame f;
    std::string interface, error;
    bool fdf = false;
    if (platform::parse_candump_line(line, f, interface, fdf, error)) {
      ++accepted;
      // What is accepted is a frame that can be written back and read again identically.
      can::Frame again;
      std::string interface2;
      bool fdf2 = false;
      ASSERT_TRUE(platform::parse_candump_line(platform::format_candump_line(f, interface, 0, fdf),
                                               again, interface2, fdf2, error))
          << line;
      ASSERT_TRUE(can::same_content(f, again)) << line;
      ASSERT_LE(f.length, f.is_fd() ? 64 : 8);
    } else {
      ASSERT_FALSE(error.empty());
    }
  }
  EXPECT_GT(accepted, 0u);
}

TEST(ReplayTransport, FramesOutOfOrderInATraceAreReportedByTheMaster) {
  platform::CandumpLog log;
  std::string error;
  ASSERT_TRUE(platform::parse_candump("(0000000010.000000) can0 703#05\n"
                                      "(0000000010.000900) can0 183#2700000000000000\n"
                                      "(0000000010.000500) can0 283#0000000000\n"  // older
                                      "(0000000010.001000) can0 7A0#05\n",         // unknown
                                      "ooo.log", log, error)) << error;
  platform::ReplayTransport replay(log);
  can::DriveMaster<4, 1> master;
  can::MasterConfig<4, 1> config;
  config.bus_count = 1;
  config.joint_count = 1;
  config.joints[0].node = 3;
  ASSERT_EQ(master.configure(config), can::ConfigStatus::ok);
  replay.advance_to(2'000'000);
  can::Frame f;
  while (replay.receive(f) == can::TransportStatus::ok) master.receive(f);
  master.update(10'002'000'000);
  EXPECT_EQ(master.bus(0).out_of_order, 1u);
  EXPECT_EQ(master.bus(0).unknown_ids, 1u);
  EXPECT_NE(master.joint(0).conditions & can::condition::out_of_order, 0);
  can::Event e;
  ASSERT_TRUE(master.events().pop(e));
  while (e.kind != can::EventKind::out_of_order && master.events().pop(e)) {
  }
  EXPECT_EQ(e.kind, can::EventKind::out_of_order);
  EXPECT_EQ(e.joint, 0);
  EXPECT_EQ(e.value, 0x283u);
}

TEST(ReplayTransport, ServesTheTraceInTimeAndKeepsWhatWasSent) {
  platform::CandumpLog log;
  std::string error;
  ASSERT_TRUE(platform::parse_candump("(0000000010.000000) can0 080#\n"
                                      "(0000000010.001000) can1 181#00\n"
                                      "(0000000010.002000) can0 182#01\n",
                                      "t.log", log, error));
  platform::ReplayTransport replay(log, 16);
  EXPECT_EQ(replay.channel_count(), 2u);
  can::Frame f;
  ASSERT_EQ(replay.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(f.id, 0x080u);
  EXPECT_EQ(replay.receive(f), can::TransportStatus::empty);
  replay.advance_to(1'500'000);
  ASSERT_EQ(replay.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(f.bus, 1);
  can::Frame cmd;
  cmd.id = 0x201;
  cmd.length = 5;
  cmd.bus = 0;
  EXPECT_EQ(replay.send(cmd), can::TransportStatus::ok);
  replay.advance_to(5'000'000);
  ASSERT_EQ(replay.receive(f), can::TransportStatus::ok);
  EXPECT_EQ(replay.receive(f), can::TransportStatus::end_of_trace);
  EXPECT_TRUE(replay.finished());
  ASSERT_EQ(replay.sent().frames.size(), 1u);
  EXPECT_EQ(platform::format_candump(replay.sent()), "(0000000010.001500) can0 201#0000000000\n");
}

TEST(RecordingTransport, RecordsBothDirectionsWithoutAllocatingAndWritesALog) {
  platform::MemoryBus bus({can::pdo::BusKind::can, can::pdo::BusKind::canfd});
  auto& master_side = bus.attach(64);
  auto& drive_side = bus.attach(64);
  platform::RecordingTransport recorder(master_side, {"can0", "can1"}, 8);
  can::Frame sync = can::canopen::sync_frame();
  sync.bus = 0;
  sync.timestamp_ns = 5'000'001'000;
  can::Frame reply;
  reply.id = 0x181;
  reply.length = 16;
  reply.flags = can::frame_flag::fd | can::frame_flag::bit_rate_switch;
  reply.bus = 1;
  reply.timestamp_ns = 5'000'002'000;
  {
    test::HeapCounter counter;
    ASSERT_EQ(recorder.send(sync), can::TransportStatus::ok);
    ASSERT_EQ(drive_side.send(reply), can::TransportStatus::ok);
    can::Frame f;
    ASSERT_EQ(recorder.receive(f), can::TransportStatus::ok);
    EXPECT_EQ(recorder.receive(f), can::TransportStatus::empty);
    for (int i = 0; i < 10; ++i) recorder.send(sync);  // beyond the room of 8: counted
    EXPECT_EQ(counter.allocations(), 0u);
  }
  EXPECT_EQ(recorder.log().frames.size(), 8u);
  EXPECT_EQ(recorder.dropped(), 4u);
  const std::string text = platform::format_candump(recorder.log());
  EXPECT_EQ(text.substr(0, text.find('\n', text.find('\n') + 1) + 1),
            "(0000000005.000001) can0 080#\n"
            "(0000000005.000002) can1 181##100000000000000000000000000000000\n");
}

}  // namespace
