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
  ++stats_.cycles;
  stats_.wake_up.add(woke - deadline_ns_);
  const std::int64_t deadline = deadline_ns_;
  deadline_ns_ += period_ns_;
  return deadline;
}

}  // namespace ergolift::platform
