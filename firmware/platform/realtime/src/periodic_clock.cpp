#include "ergolift/platform/periodic_clock.hpp"

#include <cerrno>
#include <ctime>

namespace ergolift::platform {
namespace {

timespec to_timespec(std::int64_t ns) noexcept {
  timespec t{};
  t.tv_sec = static_cast<time_t>(ns / 1'000'000'000);
  t.tv_nsec = static_cast<long>(ns % 1'000'000'000);
  return t;
}

}  // namespace

double ClockStatistics::latency_quantile_us(double q) const noexcept {
  const std::uint64_t n = cycles;
  if (n == 0) return 0.0;
  const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(n - 1)) + 1;
  std::uint64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += latency_us[static_cast<std::size_t>(b)];
    if (seen >= rank) return b + 1;
  }
  return kBuckets;
}

std::int64_t PeriodicClock::now_ns() noexcept {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

void PeriodicClock::start() noexcept { deadline_ns_ = now_ns() + period_ns_; }

std::int64_t PeriodicClock::wait() noexcept {
  const std::int64_t done = now_ns();
  if (done > deadline_ns_) {
    // The work of this cycle ended past the deadline it was due by: skip to the first
    // deadline still ahead rather than running the missed ones back to back.
    const std::int64_t missed = (done - deadline_ns_) / period_ns_ + 1;
    ++stats_.overruns;
    stats_.missed_deadlines += static_cast<std::uint64_t>(missed);
    deadline_ns_ += missed * period_ns_;
  }
  const timespec t = to_timespec(deadline_ns_);
  while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &t, nullptr) == EINTR) {
  }
  const std::int64_t woke = now_ns();
  const std::int64_t latency = woke > deadline_ns_ ? woke - deadline_ns_ : 0;
  ++stats_.cycles;
  stats_.latency_sum_ns += static_cast<std::uint64_t>(latency);
  if (latency > stats_.latency_max_ns) stats_.latency_max_ns = latency;
  const std::int64_t bucket = latency / 1000;
  if (bucket < ClockStatistics::kBuckets)
    ++stats_.latency_us[static_cast<std::size_t>(bucket)];
  else
    ++stats_.latency_beyond;
  const std::int64_t deadline = deadline_ns_;
  deadline_ns_ += period_ns_;
  return deadline;
}

}  // namespace ergolift::platform
