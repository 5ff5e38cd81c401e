// SuitFrameAssembler without DDS: samples arriving topic by topic become frames in stamp
// order; a frame with samples missing leaves once waiting cannot complete it (the channel
// moved on, went silent, or a much newer stamp arrived), marked and counted; late and
// duplicate samples are dropped; memory stays bounded; stamps going back start a new run.
#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "ergolift/stream/suit_frame_assembler.hpp"

namespace {

using namespace ergolift;
using stream::AssembledFrame;
using stream::AssemblerSettings;
using stream::SuitFrameAssembler;

constexpr std::int64_t kPeriod = 10'000'000;  // 100 Hz
constexpr std::size_t kSensors = 3, kShoes = 2;

perception::ImuSample imu(double tag) {
  perception::ImuSample s;
  s.valid = true;
  s.omega_S = {tag, 0.0, 0.0};
  return s;
}

perception::Vector6d wrench(double tag) {
  perception::Vector6d w = perception::Vector6d::Zero();
  w[2] = tag;
  return w;
}

// Every channel of frame i, except those listed.
void add_frame(SuitFrameAssembler& a, int i, std::vector<int> skip = {}) {
  const std::int64_t t = i * kPeriod;
  auto skipped = [&](int c) { return std::find(skip.begin(), skip.end(), c) != skip.end(); };
  for (std::size_t k = 0; k < kSensors; ++k)
    if (!skipped(static_cast<int>(k))) a.add_imu(k, t, imu(i + 0.1 * k), t + 1);
  for (std::size_t c = 0; c < kShoes; ++c) {
    const int front = static_cast<int>(kSensors + 2 * c), rear = front + 1;
    if (!skipped(front)) a.add_wrench(c, true, t, wrench(i), t + 2);
    if (!skipped(rear)) a.add_wrench(c, false, t, wrench(-i), t + 3);
  }
}

std::vector<AssembledFrame> take(SuitFrameAssembler& a) {
  std::vector<AssembledFrame> out;
  AssembledFrame f;
  while (a.pop(f)) out.push_back(f);
  return out;
}

TEST(SuitFrameAssembler, CompleteFramesLeaveAtOnceInStampOrder) {
  SuitFrameAssembler a(kSensors, kShoes);
  // Two frames' samples interleaved and shuffled, as topics arrive.
  std::vector<std::pair<int, int>> samples;  // (frame, channel)
  for (int i = 1; i <= 2; ++i)
    for (int c = 0; c < 7; ++c) samples.push_back({i, c});
  std::shuffle(samples.begin(), samples.end(), std::mt19937(3));
  std::stable_sort(samples.begin(), samples.end(), [](auto x, auto y) { return x.first < y.first; });
  for (std::size_t k = 0; k < samples.size(); ++k) {
    const auto [i, c] = samples[k];
    const std::int64_t t = i * kPeriod;
    if (c < 3) a.add_imu(c, t, imu(i + 0.1 * c), t);
    else a.add_wrench((c - 3) / 2, (c - 3) % 2 == 0, t, wrench((c - 3) % 2 == 0 ? i : -i), t);
    // A frame leaves with its last sample, not before.
    EXPECT_EQ(a.statistics().complete, (k + 1) / 7) << "after sample " << k;
  }
  const auto frames = take(a);
  ASSERT_EQ(frames.size(), 2u);
  for (int i = 0; i < 2; ++i) {
    const AssembledFrame& f = frames[i];
    EXPECT_EQ(f.stamp_ns, (i + 1) * kPeriod);
    EXPECT_DOUBLE_EQ(f.frame.t, (i + 1) * 0.01);
    EXPECT_EQ(f.missing, 0);
    EXPECT_EQ(f.frame.source_line, i);
    for (std::size_t k = 0; k < kSensors; ++k) {
      EXPECT_TRUE(f.frame.imus[k].valid);
      EXPECT_EQ(f.frame.imus[k].omega_S.x(), (i + 1) + 0.1 * k);
    }
    for (std::size_t c = 0; c < kShoes; ++c) {
      EXPECT_TRUE(f.frame.shoes[c].valid);
      EXPECT_EQ(f.frame.shoes[c].wrench_front[2], i + 1);
      EXPECT_EQ(f.frame.shoes[c].wrench_rear[2], -(i + 1));
    }
  }
  EXPECT_EQ(a.statistics().complete, 2u);
  EXPECT_EQ(a.statistics().incomplete, 0u);
  EXPECT_EQ(a.pending(), 0u);
}

TEST(SuitFrameAssembler, AFrameWhoseSampleWasLostLeavesWhenThatTopicMovesOn) {
  SuitFrameAssembler a(kSensors, kShoes);
  add_frame(a, 1);
  add_frame(a, 2, {1, 6});  // sensor 1 and the right shoe's rear sensor lost
  EXPECT_EQ(take(a).size(), 1u);  // frame 2 still waits: they may be late
  add_frame(a, 3);
  const auto frames = take(a);
  ASSERT_EQ(frames.size(), 2u);  // frame 2, then 3, as soon as 3 is complete
  const AssembledFrame& f = frames[0];
  EXPECT_EQ(f.stamp_ns, 2 * kPeriod);
  EXPECT_EQ(f.missing, 2);
  EXPECT_TRUE(f.frame.imus[0].valid);
  EXPECT_FALSE(f.frame.imus[1].valid);
  EXPECT_TRUE(f.frame.imus[2].valid);
  EXPECT_TRUE(f.frame.shoes[0].valid);
  EXPECT_FALSE(f.frame.shoes[1].valid);  // a shoe needs both its sensors
  EXPECT_EQ(frames[1].missing, 0);
  EXPECT_EQ(a.statistics().incomplete, 1u);
  EXPECT_EQ(a.statistics().complete, 2u);
}

TEST(SuitFrameAssembler, ASilentSensorHoldsFramesBackOnlyForTheLagWindow) {
  AssemblerSettings s;
  s.lag_periods = 3;
  SuitFrameAssembler a(kSensors, kShoes, s);
  // Sensor 2 never sends anything.
  std::vector<std::size_t> left_after;
  for (int i = 0; i < 10; ++i) {
    add_frame(a, i, {2});
    left_after.push_back(take(a).size());
  }
  // Frames 0..: 0 waits until a stamp more than 3 periods newer arrives (frame 4) or the
  // sensor counts as silent (last heard of "one period before the first stamp", i.e. -1,
  // silent once the newest stamp is beyond -1 + 3 = 2, at frame 3); from then on every
  // frame leaves as soon as the others have arrived.
  EXPECT_EQ(left_after[0], 0u);
  EXPECT_EQ(left_after[1], 0u);
  EXPECT_EQ(left_after[2], 0u);
  EXPECT_EQ(left_after[3], 4u);
  for (int i = 4; i < 10; ++i) EXPECT_EQ(left_after[i], 1u) << i;
  EXPECT_EQ(a.statistics().incomplete, 10u);
}

TEST(SuitFrameAssembler, AChannelThatStopsHoldsFramesBackForTheLagWindowAtMost) {
  SuitFrameAssembler a(kSensors, kShoes);  // lag 3 periods
  add_frame(a, 1);
  add_frame(a, 2, {0});
  EXPECT_EQ(take(a).size(), 1u);
  // Sensor 0, last heard of at frame 1, neither moves on nor sends again; sensor 1 goes on.
  a.add_imu(1, 3 * kPeriod, imu(3), 0);
  a.add_imu(1, 4 * kPeriod, imu(4), 0);
  EXPECT_EQ(take(a).size(), 0u);  // 4 - 1 = 3 periods since sensor 0's last sample: not more
  a.add_imu(1, 4 * kPeriod + 1, imu(4), 0);
  const auto frames = take(a);
  ASSERT_EQ(frames.size(), 1u);  // frame 2; frames 3 and 4 still wait for the live channels
  EXPECT_EQ(frames[0].stamp_ns, 2 * kPeriod);
  EXPECT_FALSE(frames[0].frame.imus[0].valid);
  EXPECT_EQ(frames[0].missing, 1);
}

TEST(SuitFrameAssembler, LateAndDuplicateSamplesAreDroppedAndCounted) {
  SuitFrameAssembler a(kSensors, kShoes);
  add_frame(a, 1);
  add_frame(a, 2, {0});
  add_frame(a, 3);
  ASSERT_EQ(take(a).size(), 3u);
  a.add_imu(0, 2 * kPeriod, imu(2), 0);  // frame 2 has left
  a.add_imu(0, 4 * kPeriod, imu(4), 0);
  a.add_imu(0, 4 * kPeriod, imu(4), 0);
  EXPECT_EQ(a.statistics().late, 1u);
  EXPECT_EQ(a.statistics().duplicates, 1u);
  EXPECT_EQ(a.pending(), 1u);
  EXPECT_EQ(take(a).size(), 0u);
}

TEST(SuitFrameAssembler, MemoryStaysBounded) {
  AssemblerSettings s;
  s.period_ns = 1'000'000'000'000;  // no lag window in this test
  s.max_pending = 16;
  SuitFrameAssembler a(kSensors, kShoes, s);
  // Only the first sensor sends, one stamp per ns: nothing completes, no window expires.
  for (int i = 0; i < 1000; ++i) {
    a.add_imu(0, i, imu(i), 0);
    EXPECT_LE(a.pending(), 17u);
  }
  // Nobody took the frames that left: the oldest went.
  const auto frames = take(a);
  EXPECT_EQ(frames.size(), 16u);
  EXPECT_EQ(frames.back().stamp_ns, 1000 - 17 - 1 + 1);
  EXPECT_GT(a.statistics().dropped, 900u);
}

TEST(SuitFrameAssembler, StampsGoingBackStartANewRun) {
  SuitFrameAssembler a(kSensors, kShoes);
  for (int i = 200; i < 203; ++i) add_frame(a, i);
  ASSERT_EQ(take(a).size(), 3u);
  add_frame(a, 0);  // 2 s earlier: the publisher restarted
  add_frame(a, 1);
  const auto frames = take(a);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_TRUE(frames[0].new_run);
  EXPECT_FALSE(frames[1].new_run);
  EXPECT_EQ(frames[0].missing, 0);
  EXPECT_EQ(a.statistics().new_runs, 1u);
  EXPECT_EQ(a.statistics().late, 0u);
}

TEST(SuitFrameAssembler, FlushReleasesEverythingWaiting) {
  SuitFrameAssembler a(kSensors, kShoes);
  add_frame(a, 1, {0});
  add_frame(a, 2, {0, 3});
  EXPECT_EQ(take(a).size(), 0u);
  a.flush();
  const auto frames = take(a);
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].missing, 1);
  EXPECT_EQ(frames[1].missing, 2);
  EXPECT_EQ(a.pending(), 0u);
}

}  // namespace
