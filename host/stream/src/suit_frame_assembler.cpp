#include "ergolift/stream/suit_frame_assembler.hpp"

#include <algorithm>
#include <utility>

#include "ergolift/stream/suit_topics.hpp"

namespace ergolift::stream {
namespace {
// A stamp this far before the last frame that left is a new run, not a late sample.
constexpr std::int64_t kNewRunNs = 1'000'000'000;
}  // namespace

SuitFrameAssembler::SuitFrameAssembler(std::size_t n_sensors, std::size_t n_shoes, const AssemblerSettings& settings)
    : n_sensors_(n_sensors), n_shoes_(n_shoes), n_channels_(n_sensors + 2 * n_shoes), settings_(settings),
      last_stamp_(n_channels_, 0) {}

SuitFrameAssembler::Pending* SuitFrameAssembler::slot(std::size_t channel, std::int64_t stamp, std::int64_t write_ns) {
  if (channel >= n_channels_) return nullptr;
  if (started_ && released_any_ && stamp <= last_released_) {
    if (stamp >= last_released_ - kNewRunNs) {
      ++stats_.late;
      return nullptr;
    }
    // The frames still waiting belong to the old run; those already released stay released.
    pending_.clear();
    started_ = false;
    released_any_ = false;
    new_run_ = true;
    ++stats_.new_runs;
  }
  if (!started_) {
    // Channels never heard from count as silent from one period before the first stamp, so
    // that a sensor dead from the start stops holding frames back after lag_periods.
    started_ = true;
    newest_ = stamp;
    std::fill(last_stamp_.begin(), last_stamp_.end(), stamp - settings_.period_ns);
  }
  auto [it, inserted] = pending_.try_emplace(stamp);
  Pending& p = it->second;
  if (inserted) {
    p.out.stamp_ns = stamp;
    p.out.frame.t = stamp_time(stamp);
    p.out.frame.imus.resize(n_sensors_);
    p.out.frame.shoes.resize(n_shoes_);
    p.have.assign(n_channels_, false);
  }
  if (p.have[channel]) {
    ++stats_.duplicates;
    return nullptr;
  }
  p.have[channel] = true;
  ++p.count;
  p.out.last_write_ns = std::max(p.out.last_write_ns, write_ns);
  last_stamp_[channel] = std::max(last_stamp_[channel], stamp);
  newest_ = std::max(newest_, stamp);
  ++stats_.samples;
  return &p;
}

void SuitFrameAssembler::add_imu(std::size_t sensor, std::int64_t stamp, const perception::ImuSample& sample,
                                 std::int64_t write_ns) {
  if (sensor >= n_sensors_) return;
  if (Pending* p = slot(sensor, stamp, write_ns)) p->out.frame.imus[sensor] = sample;
  release_ready();
}

void SuitFrameAssembler::add_wrench(std::size_t shoe, bool front, std::int64_t stamp, const perception::Vector6d& w,
                                    std::int64_t write_ns) {
  if (shoe >= n_shoes_) return;
  if (Pending* p = slot(n_sensors_ + 2 * shoe + (front ? 0 : 1), stamp, write_ns))
    (front ? p->out.frame.shoes[shoe].wrench_front : p->out.frame.shoes[shoe].wrench_rear) = w;
  release_ready();
}

bool SuitFrameAssembler::can_leave(const Pending& p) const {
  if (p.count == static_cast<int>(n_channels_)) return true;
  const std::int64_t window = settings_.lag_periods * settings_.period_ns;
  if (newest_ - p.out.stamp_ns > window || pending_.size() > settings_.max_pending) return true;
  for (std::size_t c = 0; c < n_channels_; ++c) {
    if (p.have[c]) continue;
    const bool moved_on = last_stamp_[c] > p.out.stamp_ns;
    const bool silent = last_stamp_[c] < newest_ - window;
    if (!moved_on && !silent) return false;
  }
  return true;
}

void SuitFrameAssembler::release_front() {
  auto it = pending_.begin();
  Pending& p = it->second;
  for (std::size_t c = 0; c < n_shoes_; ++c)
    p.out.frame.shoes[c].valid = p.have[n_sensors_ + 2 * c] && p.have[n_sensors_ + 2 * c + 1];
  p.out.missing = static_cast<int>(n_channels_) - p.count;
  p.out.frame.source_line = static_cast<int>(stats_.complete + stats_.incomplete);
  ++(p.out.missing == 0 ? stats_.complete : stats_.incomplete);
  p.out.new_run = new_run_;
  new_run_ = false;
  last_released_ = p.out.stamp_ns;
  released_any_ = true;
  ready_.push_back(std::move(p.out));
  pending_.erase(it);
  // Nobody is taking frames: the oldest are worth the least.
  while (ready_.size() > settings_.max_pending) {
    ready_.pop_front();
    ++stats_.dropped;
  }
}

void SuitFrameAssembler::release_ready() {
  while (!pending_.empty() && can_leave(pending_.begin()->second)) release_front();
}

void SuitFrameAssembler::flush() {
  while (!pending_.empty()) release_front();
}

bool SuitFrameAssembler::pop(AssembledFrame& out) {
  if (ready_.empty()) return false;
  out = std::move(ready_.front());
  ready_.pop_front();
  return true;
}

}  // namespace ergolift::stream
