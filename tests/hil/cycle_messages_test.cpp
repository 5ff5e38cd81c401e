// The cycle messages between the simulator and the robot computer (firmware/rt
// cycle_messages.hpp) for the paper scenario: their compile-time sizes, exact round trips
// through the datagram and through a trace's rows, and malformed datagrams rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "ergolift/gen/paper/controller.hpp"
#include "ergolift/rt/cycle_messages.hpp"
#include "ergolift/rt/trace.hpp"

namespace {

using namespace ergolift;
using S = gen::paper::Scenario;
using Inputs = control::ControllerInputs<S>;

Inputs random_inputs(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  Inputs in;
  rt::visit_sensors<S>(in, [&](const char*, double* p, int n) {
    for (int i = 0; i < n; ++i) p[i] = u(rng) * std::pow(10.0, static_cast<int>(u(rng)));
  });
  return in;
}

TEST(CycleMessages, TheCompileTimeSizesAreTheLayouts) {
  EXPECT_EQ(rt::kSensorValues<S>, rt::sensor_count<S>());
  EXPECT_EQ(rt::kReportValues<S>, rt::report_count<S>());
  Inputs in;
  const auto names = rt::value_names([&](auto f) { rt::visit_sensors<S>(in, f); });
  EXPECT_EQ(static_cast<int>(names.size()), rt::kSensorValues<S>);
  EXPECT_EQ(names.front(), "time");
  EXPECT_EQ(names.back(), "object.nu[5]");
}

TEST(CycleMessages, SensorsGoThroughTheDatagramBitForBit) {
  const Inputs in = random_inputs(7);
  std::vector<double> values(rt::kSensorValues<S>), back(rt::kSensorValues<S>);
  rt::pack([&](auto f) { rt::visit_sensors<S>(in, f); }, values.data());
  values[5] = -0.0;
  values[6] = std::numeric_limits<double>::denorm_min();
  rt::MessageHeader h;
  h.kind = rt::MessageKind::sensors;
  h.phase = rt::Phase::run;
  h.cycle = 0x123456789ull;
  h.now_ns = 0x0102030405060708ll;
  h.can_frames = 27;
  h.n_values = rt::kSensorValues<S>;
  std::vector<std::uint8_t> datagram(rt::kMaxMessageBytes<S>);
  const std::size_t n = rt::encode_message(h, values.data(), datagram.data());
  EXPECT_EQ(n, rt::kMessageHeaderBytes + 8u * rt::kSensorValues<S>);
  rt::MessageHeader g;
  ASSERT_TRUE(rt::decode_message(datagram.data(), n, g, back.data(), rt::kSensorValues<S>));
  EXPECT_EQ(g.kind, h.kind);
  EXPECT_EQ(g.phase, h.phase);
  EXPECT_EQ(g.cycle, h.cycle);
  EXPECT_EQ(g.now_ns, h.now_ns);
  EXPECT_EQ(g.can_frames, h.can_frames);
  EXPECT_EQ(std::memcmp(values.data(), back.data(), 8 * values.size()), 0);
  Inputs out;
  rt::unpack([&](auto f) { rt::visit_sensors<S>(out, f); }, back.data());
  EXPECT_EQ(out.q_human.s, in.q_human.s);
  EXPECT_EQ(out.q_object.R_IB, in.q_object.R_IB);
  EXPECT_EQ(out.shoe_wrenches, in.shoe_wrenches);
}

TEST(CycleMessages, MalformedDatagramsAreRejected) {
  std::vector<double> values(rt::kSensorValues<S>, 1.0);
  rt::MessageHeader h;
  h.n_values = rt::kSensorValues<S>;
  std::vector<std::uint8_t> good(rt::kMaxMessageBytes<S>);
  const std::size_t n = rt::encode_message(h, values.data(), good.data());
  rt::MessageHeader g;
  auto rejects = [&](std::vector<std::uint8_t> d, std::size_t size, std::uint32_t max_values) {
    return !rt::decode_message(d.data(), size, g, values.data(), max_values);
  };
  EXPECT_FALSE(rejects(good, n, rt::kSensorValues<S>));
  EXPECT_TRUE(rejects(good, n - 1, rt::kSensorValues<S>));           // truncated
  EXPECT_TRUE(rejects(good, 16, rt::kSensorValues<S>));              // shorter than the header
  EXPECT_TRUE(rejects(good, n, rt::kSensorValues<S> - 1));           // more values than room
  auto bad = good;
  bad[0] = 'X';
  EXPECT_TRUE(rejects(bad, n, rt::kSensorValues<S>));                // magic
  bad = good;
  bad[4] = 2;
  EXPECT_TRUE(rejects(bad, n, rt::kSensorValues<S>));                // version
  bad = good;
  bad[5] = 9;
  EXPECT_TRUE(rejects(bad, n, rt::kSensorValues<S>));                // kind
  bad = good;
  bad[6] = 3;
  EXPECT_TRUE(rejects(bad, n, rt::kSensorValues<S>));                // phase
}

TEST(CycleMessages, TraceRowsKeepEveryBit) {
  const Inputs in = random_inputs(11);
  rt::CycleRow row{rt::Phase::run, 3, 4'000'000, std::vector<double>(rt::kSensorValues<S>)};
  rt::pack([&](auto f) { rt::visit_sensors<S>(in, f); }, row.values.data());
  const auto names = rt::value_names([&](auto f) { rt::visit_sensors<S>(in, f); });
  const std::string text = rt::format_cycles(names, {row});
  const std::string path = ::testing::TempDir() + "/cycles_round_trip.csv";
  {
    std::FILE* f = std::fopen(path.c_str(), "w");
    ASSERT_NE(f, nullptr);
    std::fputs(text.c_str(), f);
    std::fclose(f);
  }
  std::vector<rt::CycleRow> back;
  std::string error;
  ASSERT_TRUE(rt::read_cycles(path, names, back, error)) << error;
  ASSERT_EQ(back.size(), 1u);
  EXPECT_EQ(back[0].phase, rt::Phase::run);
  EXPECT_EQ(back[0].cycle, 3u);
  EXPECT_EQ(back[0].now_ns, 4'000'000);
  EXPECT_EQ(std::memcmp(back[0].values.data(), row.values.data(), 8 * row.values.size()), 0);
}

TEST(CycleMessages, CommandFramesAreTheMastersFrames) {
  auto frame = [](std::uint32_t id) {
    can::Frame f;
    f.id = id;
    return f;
  };
  EXPECT_TRUE(rt::is_command_frame(frame(0x000)));   // NMT
  EXPECT_TRUE(rt::is_command_frame(frame(0x080)));   // SYNC
  EXPECT_TRUE(rt::is_command_frame(frame(0x200)));   // packed commands
  EXPECT_TRUE(rt::is_command_frame(frame(0x203)));   // RPDO1
  EXPECT_TRUE(rt::is_command_frame(frame(0x605)));   // SDO request
  EXPECT_FALSE(rt::is_command_frame(frame(0x081)));  // EMCY
  EXPECT_FALSE(rt::is_command_frame(frame(0x183)));  // TPDO1
  EXPECT_FALSE(rt::is_command_frame(frame(0x283)));  // TPDO2
  EXPECT_FALSE(rt::is_command_frame(frame(0x703)));  // heartbeat
}

}  // namespace
