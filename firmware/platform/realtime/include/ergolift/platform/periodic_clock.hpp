#pragma once
// The loop's own clock: wakes at absolute deadlines t0 + k·period on CLOCK_MONOTONIC
// (clock_nanosleep with TIMER_ABSTIME, so that the work's duration does not drift the
// period), and counts what a deployed loop must report: the wake-up latency (how late
// after its deadline the thread ran) and the overruns (a cycle whose work ended past the
// next deadline; the deadlines it missed are skipped, never run in a burst).
// After start(), wait() neither allocates, locks, nor does I/O other than the sleep.
#include <cstdint>

#include "ergolift/platform/latency_histogram.hpp"

namespace ergolift::platform {

struct ClockStatistics {
  std::uint64_t cycles = 0;
  std::uint64_t overruns = 0;          // cycles whose work ended after the next deadline
  std::uint64_t missed_deadlines = 0;  // the deadlines skipped by those overruns
  LatencyHistogram<> wake_up;            // how late after its deadline each wake-up came
};

class PeriodicClock {
 public:
  explicit PeriodicClock(std::int64_t period_ns) noexcept : period_ns_(period_ns) {}

  [[nodiscard]] std::int64_t period_ns() const noexcept { return period_ns_; }
  // CLOCK_MONOTONIC in nanoseconds.
  [[nodiscard]] static std::int64_t now_ns() noexcept;

  // The first deadline one period from now.
  void start() noexcept;
  // Sleeps until the next deadline and returns it (ns, CLOCK_MONOTONIC). Called after the
  // cycle's work: when that work ended past the deadline, counts an overrun and moves to
  // the first deadline still ahead.
  std::int64_t wait() noexcept;

  [[nodiscard]] const ClockStatistics& statistics() const noexcept { return stats_; }

 private:
  std::int64_t period_ns_;
  std::int64_t deadline_ns_ = 0;
  ClockStatistics stats_{};
};

}  // namespace ergolift::platform
