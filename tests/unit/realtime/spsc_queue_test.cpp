// SpscQueue: every item the producer pushed and the queue kept reaches the consumer once,
// in order, across threads; a full queue drops and counts rather than blocking; pushing
// allocates nothing.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <thread>

#include "ergolift/handoff/spsc_queue.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using ergolift::handoff::SpscQueue;

struct Item {
  std::uint64_t sequence;
  std::uint64_t check;  // ~sequence: a torn copy would not match
};

TEST(SpscQueue, AFullQueueDropsAndCounts) {
  SpscQueue<Item, 4> q;
  for (std::uint64_t k = 0; k < 4; ++k) EXPECT_TRUE(q.push({k, ~k}));
  EXPECT_FALSE(q.push({4, ~4ull}));
  EXPECT_EQ(q.dropped(), 1u);
  Item it{};
  for (std::uint64_t k = 0; k < 4; ++k) {
    ASSERT_TRUE(q.pop(it));
    EXPECT_EQ(it.sequence, k);
  }
  EXPECT_FALSE(q.pop(it));
  EXPECT_TRUE(q.push({5, ~5ull}));  // room again
}

TEST(SpscQueue, AcrossThreadsEveryKeptItemArrivesOnceInOrder) {
  constexpr std::uint64_t kItems = 1'000'000;
  SpscQueue<Item, 256> q;
  std::atomic<bool> done{false};
  std::uint64_t received = 0, last = 0, torn = 0, disorder = 0;
  std::thread consumer([&] {
    Item it{};
    for (;;) {
      const bool finished = done.load(std::memory_order_acquire);
      while (q.pop(it)) {
        torn += it.check != ~it.sequence;
        disorder += received > 0 && it.sequence <= last;
        last = it.sequence;
        ++received;
      }
      if (finished) break;
    }
  });
  ergolift::test::HeapCounter counter;
  for (std::uint64_t k = 1; k <= kItems; ++k) (void)q.push({k, ~k});
  const auto allocations = counter.allocations();
  done.store(true, std::memory_order_release);
  consumer.join();
  EXPECT_EQ(allocations, 0u);
  EXPECT_EQ(torn, 0u);
  EXPECT_EQ(disorder, 0u);
  EXPECT_EQ(received + q.dropped(), kItems);
  EXPECT_GT(received, 0u);
}

}  // namespace
