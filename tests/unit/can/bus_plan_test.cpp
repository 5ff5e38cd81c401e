// Bus load from the configuration: frame lengths by the bit, the 7-9 frames per
// millisecond of classic CAN, the paper's default plan under the limit, and plans over the
// limit refused with a clear message (library and the ergolift-can-plan tool).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "ergolift/platform/bus_plan.hpp"

namespace {

using namespace ergolift;
using platform::BitStuffing;

const std::string kPaperDrives =
    std::string(ERGOLIFT_SOURCE_DIR) + "/models/scenarios/paper.yaml";

TEST(BusPlan, FrameBitCounts) {
  // Classic 8-byte frame: 111 bits without stuff bits, 24 more in the worst case.
  EXPECT_EQ(platform::classic_frame_bits(8, BitStuffing::none).nominal, 111.0);
  EXPECT_EQ(platform::classic_frame_bits(8, BitStuffing::worst_case).nominal, 135.0);
  EXPECT_EQ(platform::classic_frame_bits(0, BitStuffing::worst_case).nominal, 55.0);
  // CAN FD, 16 bytes with BRS: 30 + 4 arbitration-phase bits; 5 + 128 + 4 + 17 + 6 fixed
  // + 33 dynamic stuff bits in the data phase.
  const auto fd16 = platform::fd_frame_bits(16, true, BitStuffing::worst_case);
  EXPECT_EQ(fd16.nominal, 34.0);
  EXPECT_EQ(fd16.data, 193.0);
  const auto fd32 = platform::fd_frame_bits(32, true, BitStuffing::none);  // CRC-21
  EXPECT_EQ(fd32.data, 5.0 + 256 + 4 + 21 + 7);
  const auto no_brs = platform::fd_frame_bits(16, false, BitStuffing::worst_case);
  EXPECT_EQ(no_brs.nominal, 34.0 + 193.0);
  EXPECT_EQ(no_brs.data, 0.0);
}

TEST(BusPlan, ClassicCanAtOneMegabitCarriesSevenToNineEightByteFramesPerMillisecond) {
  const double worst =
      1e-3 / platform::frame_seconds(platform::classic_frame_bits(8, BitStuffing::worst_case), 1e6, 1e6);
  const double nominal =
      1e-3 / platform::frame_seconds(platform::classic_frame_bits(8, BitStuffing::none), 1e6, 1e6);
  EXPECT_NEAR(worst, 7.41, 0.01);
  EXPECT_NEAR(nominal, 9.01, 0.01);
}

platform::DrivesConfig classic_bus_with(int drives, BitStuffing stuffing) {
  std::string text = "drives:\n  buses:\n    - {name: arm, interface: can0, kind: can}\n  joints:\n";
  for (int i = 1; i <= drives; ++i)
    text += "    j" + std::to_string(i) + ": {bus: arm, node: " + std::to_string(i) +
            ", counts_per_revolution: 4096, gear_ratio: 100, rated_torque: 0.2}\n";
  auto r = platform::parse_drives_config(text, "classic.yaml");
  EXPECT_TRUE(r.ok) << r.error;
  r.config.bit_stuffing = stuffing;
  return r.config;
}

TEST(BusPlan, OneClassicBusCarriesAboutTwoDrivesAtOneKilohertz) {
  // Without stuff bits two drives fit under 70 % and three do not; with worst-case stuff
  // bits two drives need 74.8 %.
  std::string error;
  auto two = classic_bus_with(2, BitStuffing::none);
  auto plan = platform::compute_bus_plan(two);
  EXPECT_NEAR(plan.buses[0].load, 0.6192, 0.0005);
  EXPECT_TRUE(platform::check_bus_plan(two, plan, error)) << error;
  auto three = classic_bus_with(3, BitStuffing::none);
  plan = platform::compute_bus_plan(three);
  EXPECT_NEAR(plan.buses[0].load, 0.9053, 0.0005);
  EXPECT_FALSE(platform::check_bus_plan(three, plan, error));
  auto two_worst = classic_bus_with(2, BitStuffing::worst_case);
  plan = platform::compute_bus_plan(two_worst);
  EXPECT_NEAR(plan.buses[0].load, 0.7476, 0.0005);
  EXPECT_FALSE(platform::check_bus_plan(two_worst, plan, error));
  EXPECT_EQ(error.rfind("classic.yaml:3: drives.buses[arm]: load 74.8 % of the 1 ms cycle "
                        "exceeds load_limit 70.0 %", 0), 0u) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos);
  auto one_worst = classic_bus_with(1, BitStuffing::worst_case);
  EXPECT_TRUE(platform::check_bus_plan(one_worst, platform::compute_bus_plan(one_worst), error));
}

TEST(BusPlan, ThePaperDefaultPlanFits) {
  const auto r = platform::load_drives_config(kPaperDrives);
  ASSERT_TRUE(r.ok) << r.error;
  const auto plan = platform::compute_bus_plan(r.config);
  std::string error;
  EXPECT_TRUE(platform::check_bus_plan(r.config, plan, error)) << error;
  ASSERT_EQ(plan.buses.size(), 5u);
  const double expected[] = {0.2674, 0.4322, 0.4322, 0.6040, 0.6040};
  for (std::size_t b = 0; b < 5; ++b) {
    EXPECT_NEAR(plan.buses[b].load, expected[b], 0.0005) << plan.buses[b].name;
    EXPECT_LE(plan.buses[b].load, 0.70);
  }
  std::printf("%s", platform::format_bus_plan(r.config, plan).c_str());
}

TEST(BusPlan, UnpackedLegBusIsRefused) {
  auto r = platform::load_drives_config(kPaperDrives);
  ASSERT_TRUE(r.ok) << r.error;
  for (auto& b : r.config.buses) b.pack_commands = false;
  const auto plan = platform::compute_bus_plan(r.config);
  EXPECT_NEAR(plan.buses[3].load, 0.8020, 0.0005);  // 6 drives, one RPDO each
  std::string error;
  EXPECT_FALSE(platform::check_bus_plan(r.config, plan, error));
  EXPECT_NE(error.find("drives.buses[left_leg]: load 80.2 %"), std::string::npos) << error;
  EXPECT_NE(error.find("pack_commands false"), std::string::npos) << error;
  EXPECT_NE(error.find(kPaperDrives + ":"), std::string::npos) << error;
}

std::string run(const std::string& command, int& status) {
  const std::string out_path = ::testing::TempDir() + "can_plan_out.txt";
  status = std::system((command + " > " + out_path + " 2>&1").c_str());
  std::ifstream in(out_path);
  std::ostringstream s;
  s << in.rdbuf();
  std::remove(out_path.c_str());
  return s.str();
}

TEST(BusPlanTool, PrintsThePlanOrOneErrorLine) {
  int status = 0;
  const std::string ok = run(std::string(ERGOLIFT_CAN_PLAN_BIN) + " " + kPaperDrives, status);
  EXPECT_EQ(status, 0) << ok;
  EXPECT_NE(ok.find("left_leg"), std::string::npos);
  EXPECT_NE(ok.find("60.4 %"), std::string::npos) << ok;

  const std::string path = ::testing::TempDir() + "over_limit.yaml";
  {
    std::ofstream out(path);
    out << "drives:\n  buses:\n    - {name: arm, interface: can0, kind: can}\n  joints:\n";
    for (int i = 1; i <= 3; ++i)
      out << "    j" << i << ": {bus: arm, node: " << i
          << ", counts_per_revolution: 4096, gear_ratio: 100, rated_torque: 0.2}\n";
  }
  const std::string bad = run(std::string(ERGOLIFT_CAN_PLAN_BIN) + " " + path, status);
  EXPECT_NE(status, 0);
  EXPECT_EQ(bad.rfind(path + ":3: drives.buses[arm]: load ", 0), 0u) << bad;
  EXPECT_EQ(bad.find('\n'), bad.size() - 1) << bad;  // one line
  std::remove(path.c_str());
}

}  // namespace
