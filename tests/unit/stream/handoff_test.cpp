// The seqlock hand-off under a writer thread (every copy the reader gets is consistent),
// and the tick-side monitor: sequence gaps, staleness, publisher restarts, no allocation.
#include <atomic>
#include <cstdint>
#include <thread>

#include <gtest/gtest.h>

#include "ergolift/handoff/seqlock.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using namespace ergolift;
using platform::dds::HumanStateBox;
using platform::dds::HumanStateMonitor;
using platform::dds::HumanStateSample;
using platform::dds::HumanStateStatus;

struct Block {
  std::uint64_t id;
  std::array<std::uint64_t, 150> words;  // all equal to id when consistent
};

TEST(SeqLock, ReaderNeverSeesATornValue) {
  handoff::SeqLock<Block> box;
  Block b{};
  EXPECT_FALSE(box.load(b));
  std::atomic<bool> done{false};
  std::thread writer([&] {
    Block w{};
    for (std::uint64_t i = 1; i <= 200000; ++i) {
      w.id = i;
      w.words.fill(i);
      box.store(w);
    }
    done = true;
  });
  std::uint64_t reads = 0, last = 0;
  bool consistent = true, monotonic = true;
  while (!done.load()) {
    Block r;
    if (!box.load(r)) continue;
    ++reads;
    for (auto w : r.words) consistent &= w == r.id;
    monotonic &= r.id >= last;
    last = r.id;
  }
  writer.join();
  EXPECT_TRUE(consistent);
  EXPECT_TRUE(monotonic);
  EXPECT_GT(reads, 0u);
  Block r;
  ASSERT_TRUE(box.load(r));
  EXPECT_EQ(r.id, 200000u);
  EXPECT_EQ(box.version(), 200000u);
}

HumanStateSample sample(std::uint64_t seq, std::int64_t stamp) {
  HumanStateSample s;
  s.state.sequence_number = seq;
  s.state.publish_stamp_ns = stamp;
  s.receive_stamp_ns = stamp + 1000;
  return s;
}

TEST(HumanStateMonitor, ShowsAgeGapsStalenessAndRestarts) {
  HumanStateBox box;
  HumanStateMonitor monitor(box, 50'000'000);  // stale after 50 ms
  EXPECT_EQ(monitor.poll(0).status, HumanStateStatus::none);

  box.store(sample(1, 1'000'000'000));
  auto v = monitor.poll(1'002'000'000);
  EXPECT_EQ(v.status, HumanStateStatus::fresh);
  EXPECT_TRUE(v.is_new);
  EXPECT_EQ(v.age_ns, 2'000'000);
  EXPECT_EQ(v.transport_ns, 1000);
  EXPECT_EQ(v.gap, 0u);

  v = monitor.poll(1'003'000'000);  // nothing new
  EXPECT_FALSE(v.is_new);
  EXPECT_EQ(v.age_ns, 3'000'000);

  box.store(sample(5, 1'010'000'000));  // 2, 3, 4 lost
  v = monitor.poll(1'011'000'000);
  EXPECT_TRUE(v.is_new);
  EXPECT_EQ(v.gap, 3u);
  EXPECT_EQ(v.missed_total, 3u);

  v = monitor.poll(1'100'000'000);  // 90 ms without news
  EXPECT_EQ(v.status, HumanStateStatus::stale);
  EXPECT_EQ(v.state.sequence_number, 5u);

  box.store(sample(1, 1'101'000'000));  // the publisher restarted
  v = monitor.poll(1'102'000'000);
  EXPECT_EQ(v.status, HumanStateStatus::fresh);
  EXPECT_EQ(v.restarts, 1u);
  EXPECT_EQ(v.missed_total, 3u);
}

TEST(HumanStateMonitor, PollDoesNotAllocateWhileTheWriterRuns) {
  HumanStateBox box;
  HumanStateMonitor monitor(box, 50'000'000);
  std::atomic<bool> done{false};
  std::thread writer([&] {
    HumanStateSample s;  // the writer stores without allocating, too
    for (std::uint64_t i = 1; i <= 100000; ++i) {
      s.state.sequence_number = i;
      s.state.publish_stamp_ns = static_cast<std::int64_t>(i);
      box.store(s);
    }
    done = true;
  });
  test::HeapCounter counter;
  std::uint64_t polls = 0;
  while (!done.load()) {
    monitor.poll(static_cast<std::int64_t>(polls));
    ++polls;
  }
  writer.join();
  monitor.poll(0);
  EXPECT_EQ(counter.allocations(), 0u);
  EXPECT_GT(polls, 0u);
  EXPECT_EQ(monitor.view().state.sequence_number, 100000u);
  EXPECT_EQ(monitor.view().restarts, 0u);
}

}  // namespace
