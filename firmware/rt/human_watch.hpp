#pragma once
// ergolift-rt run --clock realtime, --human dds: what the cycles see of the person's state.
// Every cycle polls the seqlock hand-off once (HumanStateMonitor); each new sample becomes
// the controller's person inputs (control::human_inputs: the shoes' wrenches carried to the
// soles), ready for the tick.
#include <cstdint>
#include <ctime>
#include <memory>
#include <ostream>

#include "run_setup.hpp"
#include "ergolift/control/human_inputs.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/platform/latency_histogram.hpp"

namespace ergolift::rt {

// What the cycles saw of the person's state: every cycle polls the hand-off once.
// Each new sample becomes the controller's person inputs (control::human_inputs: the shoes'
// wrenches carried to the soles), ready for the tick.
class HumanWatch {
 public:
  HumanWatch(const platform::dds::HumanStateBox& box, double max_age_s, const control::ShoeFrames& shoes)
      : monitor_(box, static_cast<std::int64_t>(max_age_s * 1e9)), max_age_s_(max_age_s), shoes_(shoes),
        inputs_(std::make_unique<control::ControllerInputs<S>>()),
        ws_(std::make_unique<rbd::Workspace<typename S::Human>>()) {}

  void poll() noexcept {
    timespec t{};
    ::clock_gettime(CLOCK_REALTIME, &t);  // the publisher stamps CLOCK_REALTIME
    const auto& v = monitor_.poll(static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec);
    using platform::dds::HumanStateStatus;
    if (v.status == HumanStateStatus::none) {
      ++cycles_without_;
      return;
    }
    cycles_since_new_ = v.is_new ? 0 : cycles_since_new_ + 1;
    if (v.is_new) {
      ++samples_;
      const control::HumanInputStatus status = control::human_inputs<S>(v.state, shoes_, *ws_, *inputs_);
      wrong_joints_ += status == control::HumanInputStatus::joint_count;
      usable_ += status != control::HumanInputStatus::joint_count;
      without_shoes_ += status == control::HumanInputStatus::no_shoes;
      arrival_age_.add(v.age_ns);
    }
    stale_cycles_ += v.status == HumanStateStatus::stale;
  }

  // A sample of the scenario's person has reached a cycle.
  [[nodiscard]] bool has_sample() const noexcept { return usable_ > 0; }
  // Samples of the scenario's person that reached a cycle.
  [[nodiscard]] std::uint64_t usable_samples() const noexcept { return usable_; }
  // The person's part of the inputs (q_human, nu_human, shoe_wrenches, human_momentum_rate,
  // human_timestamp): the newest sample's.
  [[nodiscard]] const control::ControllerInputs<S>& inputs() const noexcept { return *inputs_; }
  [[nodiscard]] std::uint64_t stale_cycles() const noexcept { return stale_cycles_; }
  // The newest sample is younger than the scenario's limit.
  [[nodiscard]] bool fresh() const noexcept {
    return monitor_.view().status == platform::dds::HumanStateStatus::fresh;
  }
  // Cycles since the newest sample reached a cycle (0: this one).
  [[nodiscard]] std::uint64_t cycles_since_new() const noexcept { return cycles_since_new_; }

  void report(std::ostream& out, const platform::dds::HumanStateReader& reader) const {
    const auto& v = monitor_.view();
    const auto r = reader.statistics();
    std::uint64_t rejected = 0;
    for (auto n : r.rejected) rejected += n;
    out << "  person's state over DDS: " << samples_ << " samples in the cycles (" << r.received << " received, "
        << rejected << " rejected by the reader's checks, " << wrong_joints_ << " with a joint count other than "
        << S::Human::n_joints << ", " << without_shoes_ << " without shoe data); age on reaching a cycle p50 " << arrival_age_.quantile_us(0.5) / 1e3
        << " ms, p99 " << arrival_age_.quantile_us(0.99) / 1e3 << " ms, max "
        << static_cast<double>(arrival_age_.max_ns()) / 1e6 << " ms; "
        << stale_cycles_ << " cycles on a state older than " << max_age_s_ * 1e3 << " ms, " << cycles_without_
        << " before the first; " << v.missed_total << " sequence numbers skipped, " << v.restarts
        << " publisher restarts\n";
  }

 private:
  platform::dds::HumanStateMonitor monitor_;
  double max_age_s_;
  control::ShoeFrames shoes_;
  std::unique_ptr<control::ControllerInputs<S>> inputs_;  // the person's part: the newest sample's
  std::unique_ptr<rbd::Workspace<typename S::Human>> ws_;
  std::uint64_t usable_ = 0;
  std::uint64_t cycles_since_new_ = 0;
  std::uint64_t samples_ = 0, wrong_joints_ = 0, without_shoes_ = 0, stale_cycles_ = 0, cycles_without_ = 0;
  // Publisher to the first cycle that sees the sample: 10 µs buckets, to 10 ms.
  platform::LatencyHistogram<10'000> arrival_age_;
};

}  // namespace ergolift::rt
