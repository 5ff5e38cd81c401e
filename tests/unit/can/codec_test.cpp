// Encoding and decoding of the CANopen / CiA 402 frames, byte by byte, and the joint scaling.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "ergolift/can/canopen.hpp"
#include "ergolift/can/frame.hpp"
#include "ergolift/can/pdo.hpp"
#include "ergolift/can/scaling.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift::can;

std::vector<int> bytes(const Frame& f) {
  return std::vector<int>(f.data.begin(), f.data.begin() + f.length);
}

TEST(CanFrame, FdLengthsAndDataLengthCodes) {
  const int valid[] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 12, 16, 20, 24, 32, 48, 64};
  for (int dlc = 0; dlc < 16; ++dlc) {
    EXPECT_EQ(length_of_dlc(static_cast<std::uint8_t>(dlc)), valid[dlc]);
    EXPECT_EQ(dlc_of_length(valid[dlc]), dlc);
    EXPECT_TRUE(is_valid_fd_length(valid[dlc]));
  }
  for (int n : {9, 13, 17, 25, 33, 49, 63, 65}) EXPECT_FALSE(is_valid_fd_length(n)) << n;
  EXPECT_EQ(fd_length_for(13), 16);
  EXPECT_EQ(fd_length_for(30), 32);
  EXPECT_EQ(fd_length_for(60), 64);
}

TEST(CanOpen, NmtSyncHeartbeatEmergency) {
  const Frame nmt = canopen::nmt_frame(canopen::NmtCommand::start, 5);
  EXPECT_EQ(nmt.id, 0x000u);
  EXPECT_EQ(bytes(nmt), (std::vector<int>{0x01, 0x05}));
  EXPECT_EQ(bytes(canopen::nmt_frame(canopen::NmtCommand::reset_communication, 0)),
            (std::vector<int>{0x82, 0x00}));
  const Frame sync = canopen::sync_frame();
  EXPECT_EQ(sync.id, 0x080u);
  EXPECT_EQ(sync.length, 0);
  EXPECT_EQ(bytes(canopen::sync_frame(7)), (std::vector<int>{7}));
  const Frame hb = canopen::heartbeat_frame(3, canopen::NmtState::pre_operational);
  EXPECT_EQ(hb.id, 0x703u);
  EXPECT_EQ(bytes(hb), (std::vector<int>{0x7F}));
  EXPECT_EQ(canopen::nmt_state_of(0x05), canopen::NmtState::operational);
  EXPECT_EQ(canopen::nmt_state_of(0x85), canopen::NmtState::operational);  // toggle bit
  EXPECT_EQ(canopen::nmt_state_of(0x00), canopen::NmtState::boot_up);
  EXPECT_EQ(canopen::nmt_state_of(0x04), canopen::NmtState::stopped);
  EXPECT_EQ(canopen::nmt_state_of(0x33), canopen::NmtState::unknown);

  canopen::Emergency e;
  e.error_code = 0x2310;  // continuous over-current
  e.error_register = 0x03;
  e.manufacturer[0] = 0xAA;
  const Frame emcy = canopen::emcy_frame(9, e);
  EXPECT_EQ(emcy.id, 0x089u);
  EXPECT_EQ(bytes(emcy), (std::vector<int>{0x10, 0x23, 0x03, 0xAA, 0, 0, 0, 0}));
  canopen::Emergency back;
  ASSERT_TRUE(canopen::decode_emcy(emcy, back));
  EXPECT_EQ(back.error_code, 0x2310);
  EXPECT_EQ(back.error_register, 0x03);
  Frame short_emcy = emcy;
  short_emcy.length = 7;
  EXPECT_FALSE(canopen::decode_emcy(short_emcy, back));
  EXPECT_EQ(canopen::function_of(0x1A5), 0x180u);
  EXPECT_EQ(canopen::node_of(0x1A5), 0x25);
}

TEST(Pdo, ClassicCommandBytes) {
  Frame f;
  pdo::encode_rpdo1(pdo::BusKind::can, 0x12, {0x000F, -1000, 10}, f);
  EXPECT_EQ(f.id, 0x212u);
  EXPECT_FALSE(f.is_fd());
  EXPECT_EQ(bytes(f), (std::vector<int>{0x0F, 0x00, 0x18, 0xFC, 0x0A}));
}

TEST(Pdo, ClassicFeedbackBytesAndBack) {
  pdo::Feedback fb{0x1237, -123456, 98765, -321, 10};
  Frame frames[2];
  ASSERT_EQ(pdo::encode_feedback(pdo::BusKind::can, 4, fb, frames), 2u);
  EXPECT_EQ(frames[0].id, 0x184u);
  EXPECT_EQ(bytes(frames[0]),
            (std::vector<int>{0x37, 0x12, 0xC0, 0x1D, 0xFE, 0xFF, 0xBF, 0xFE}));
  EXPECT_EQ(frames[1].id, 0x284u);
  EXPECT_EQ(bytes(frames[1]), (std::vector<int>{0xCD, 0x81, 0x01, 0x00, 0x0A}));
  pdo::Feedback back;
  std::uint8_t parts = 0;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::can, frames[0], back, parts), pdo::DecodeResult::ok);
  EXPECT_EQ(parts, pdo::part::tpdo1);
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::can, frames[1], back, parts), pdo::DecodeResult::ok);
  EXPECT_EQ(parts, pdo::complete_parts(pdo::BusKind::can));
  EXPECT_EQ(back.statusword, fb.statusword);
  EXPECT_EQ(back.position, fb.position);
  EXPECT_EQ(back.velocity, fb.velocity);
  EXPECT_EQ(back.torque, fb.torque);
  EXPECT_EQ(back.mode_display, fb.mode_display);
}

TEST(Pdo, FdFeedbackAndPackedCommands) {
  pdo::Feedback fb{0x0237, 7, -8, 9, 10};
  Frame f[2];
  ASSERT_EQ(pdo::encode_feedback(pdo::BusKind::canfd, 1, fb, f), 1u);
  EXPECT_EQ(f[0].id, 0x181u);
  EXPECT_TRUE(f[0].is_fd());
  EXPECT_EQ(f[0].length, 16);
  EXPECT_EQ(bytes(f[0]), (std::vector<int>{0x37, 0x02, 7, 0, 0, 0, 0xF8, 0xFF, 0xFF, 0xFF, 9, 0,
                                           10, 0, 0, 0}));
  pdo::Feedback back;
  std::uint8_t parts = 0;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::canfd, f[0], back, parts), pdo::DecodeResult::ok);
  EXPECT_EQ(back.velocity, -8);
  EXPECT_EQ(parts, pdo::complete_parts(pdo::BusKind::canfd));

  Frame packed;
  pdo::begin_packed(0x200, 6, packed);
  for (std::size_t k = 0; k < 6; ++k)
    pdo::put_packed(k, {static_cast<std::uint16_t>(k), static_cast<std::int16_t>(100 * k), 10},
                    packed);
  EXPECT_EQ(packed.length, 32);  // 30 bytes in the next CAN FD length
  EXPECT_TRUE(packed.is_fd());
  for (std::size_t k = 0; k < 6; ++k) {
    const pdo::Command c = pdo::get_command(&packed.data[5 * k]);
    EXPECT_EQ(c.controlword, k);
    EXPECT_EQ(c.target_torque, 100 * static_cast<int>(k));
    EXPECT_EQ(c.mode, 10);
  }
  EXPECT_EQ(packed.data[30], 0);
  EXPECT_EQ(packed.data[31], 0);
}

TEST(Pdo, WrongLengthsAndForeignFramesAreRejected) {
  pdo::Feedback fb;
  std::uint8_t parts = 0;
  Frame f[2];
  pdo::encode_feedback(pdo::BusKind::can, 2, fb, f);
  f[0].length = 7;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::can, f[0], fb, parts),
            pdo::DecodeResult::wrong_length);
  f[1].length = 8;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::can, f[1], fb, parts),
            pdo::DecodeResult::wrong_length);
  EXPECT_EQ(parts, 0);
  pdo::encode_feedback(pdo::BusKind::canfd, 2, fb, f);
  f[0].length = 12;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::canfd, f[0], fb, parts),
            pdo::DecodeResult::wrong_length);
  // A classic TPDO on a CAN FD bus is the wrong length too.
  pdo::encode_feedback(pdo::BusKind::can, 2, fb, f);
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::canfd, f[0], fb, parts),
            pdo::DecodeResult::wrong_length);
  Frame sdo;
  sdo.id = 0x582;
  sdo.length = 8;
  EXPECT_EQ(pdo::decode_feedback(pdo::BusKind::can, sdo, fb, parts),
            pdo::DecodeResult::not_feedback);
}

TEST(Scaling, ConvertsBothWaysWithSignOffsetGearAndRatedTorque) {
  JointScaling s{16384.0, 100.0, 0.5, -1.0, 0.25};
  ASSERT_TRUE(s.valid());
  const double rad_per_count = 2.0 * M_PI / (16384.0 * 100.0);
  EXPECT_DOUBLE_EQ(s.position(0), 0.25);
  EXPECT_NEAR(s.position(16384 * 100), 0.25 - 2.0 * M_PI, 1e-12);  // one joint turn
  EXPECT_NEAR(s.velocity(1000), -1000 * rad_per_count, 1e-15);
  // 1000 per mille = rated motor torque = 0.5 N m; the joint gets 100 x that.
  EXPECT_NEAR(s.torque(1000), -50.0, 1e-12);
  EXPECT_EQ(s.torque_command(-50.0), 1000);
  EXPECT_EQ(s.torque_command(10.0), -200);
  EXPECT_EQ(s.position_counts(s.position(123456)), 123456);
  EXPECT_EQ(s.velocity_counts(s.velocity(-777)), -777);
  // Saturation and NaN.
  EXPECT_EQ(s.torque_command(-1e9), 32767);
  EXPECT_EQ(s.torque_command(1e9), -32768);
  EXPECT_EQ(s.torque_command(std::nan("")), 0);
  EXPECT_FALSE((JointScaling{16384.0, 100.0, 0.5, 0.5, 0.0}).valid());
  EXPECT_FALSE((JointScaling{0.0, 100.0, 0.5, 1.0, 0.0}).valid());
}

TEST(CodecAllocation, EncodeAndDecodeAllocateNothing) {
  ergolift::test::HeapCounter counter;
  std::uint32_t sum = 0;
  for (int i = 0; i < 1000; ++i) {
    Frame f[2];
    pdo::Feedback fb{0x37, i, -i, static_cast<std::int16_t>(i), 10};
    pdo::encode_feedback(pdo::BusKind::can, 3, fb, f);
    std::uint8_t parts = 0;
    pdo::decode_feedback(pdo::BusKind::can, f[0], fb, parts);
    pdo::decode_feedback(pdo::BusKind::can, f[1], fb, parts);
    Frame packed;
    pdo::begin_packed(0x200, 6, packed);
    pdo::put_packed(5, {0x0F, 5, 10}, packed);
    sum += fb.statusword + packed.length;
  }
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(sum, 0u);
}

}  // namespace
