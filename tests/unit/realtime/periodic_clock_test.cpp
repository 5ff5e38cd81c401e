// PeriodicClock: absolute deadlines one period apart whatever the work takes, an overrun
// counted (and its missed deadlines skipped) when the work outlasts the period, and no heap
// allocation once started. The assertions hold on a loaded machine: deadlines are exact
// multiples of the period by construction, and a deliberate 3.5-period stall always overruns.
#include <gtest/gtest.h>

#include <cstdint>

#include "ergolift/platform/periodic_clock.hpp"
#include "ergolift/test/heap_counter.hpp"

namespace {

using ergolift::platform::PeriodicClock;

void busy_until(std::int64_t t_ns) {
  while (PeriodicClock::now_ns() < t_ns) {
  }
}

TEST(PeriodicClock, DeadlinesAreWholePeriodsApartAndNeverEarly) {
  constexpr std::int64_t kPeriod = 1'000'000;  // 1 ms, the paper's control period
  PeriodicClock clock(kPeriod);
  clock.start();
  std::int64_t previous = 0;
  for (int k = 0; k < 50; ++k) {
    const std::int64_t deadline = clock.wait();
    EXPECT_GE(PeriodicClock::now_ns(), deadline);  // clock_nanosleep never returns early
    if (k > 0) {
      EXPECT_EQ((deadline - previous) % kPeriod, 0) << "cycle " << k;
    }
    previous = deadline;
  }
  const auto& s = clock.statistics();
  EXPECT_EQ(s.cycles, 50u);
  EXPECT_GE(s.missed_deadlines, s.overruns);
  EXPECT_EQ(s.wake_up.count(), 50u);
  EXPECT_LE(s.wake_up.quantile_us(0.5), s.wake_up.quantile_us(0.99));
}

TEST(PeriodicClock, AStallLongerThanThePeriodIsOneOverrunAndSkipsTheMissedDeadlines) {
  constexpr std::int64_t kPeriod = 2'000'000;
  PeriodicClock clock(kPeriod);
  clock.start();
  const std::int64_t first = clock.wait();
  busy_until(first + 7 * kPeriod / 2);  // the work of one cycle takes 3.5 periods
  const std::int64_t next = clock.wait();
  const auto& s = clock.statistics();
  EXPECT_GE(s.overruns, 1u);
  EXPECT_GE(s.missed_deadlines, 3u);
  // The next deadline is the first one still ahead of the stall, not the one it missed.
  EXPECT_GE(next, first + 4 * kPeriod);
  EXPECT_EQ((next - first) % kPeriod, 0);
}

TEST(PeriodicClock, WaitingAllocatesNothing) {
  PeriodicClock clock(200'000);
  clock.start();
  ergolift::test::HeapCounter counter;
  for (int k = 0; k < 200; ++k) (void)clock.wait();
  EXPECT_EQ(counter.allocations(), 0);
}

TEST(LatencyHistogram, QuantilesComeFromTheBuckets) {
  ergolift::platform::LatencyHistogram<> h;
  EXPECT_EQ(h.quantile_us(0.5), 0.0);
  for (int k = 0; k < 90; ++k) h.add(4'500);   // 4..5 µs
  for (int k = 0; k < 9; ++k) h.add(49'100);   // 49..50 µs
  h.add(2'000'000);                            // 2 ms: beyond the last bucket
  h.add(-5);                                   // a clock step back counts as 0
  EXPECT_EQ(h.count(), 101u);
  EXPECT_EQ(h.beyond(), 1u);
  EXPECT_EQ(h.max_ns(), 2'000'000);
  EXPECT_EQ(h.quantile_us(0.5), 5.0);
  EXPECT_EQ(h.quantile_us(0.95), 50.0);
  EXPECT_EQ(h.quantile_us(1.0), 1000.0);
  ergolift::platform::LatencyHistogram<100'000> ms;  // 0.1 ms buckets: ages of a 100 Hz stream
  ms.add(7'250'000);
  EXPECT_DOUBLE_EQ(ms.quantile_us(0.5), 7'300.0);
}

}  // namespace
