#pragma once
// Robot side of the human-state stream.
//
//   HumanStateReader   a non-real-time thread (Cyclone's receive thread through a
//                      data-available listener, the default, or a thread of its own waiting
//                      on a waitset): takes every sample of rt/ergolift/human_state
//                      (Cyclone DDS, QoS in ergolift/msg/human_state_dds.hpp), rejects the
//                      ones with out-of-range values (msg::check, counted by kind), stamps the
//                      arrival time and stores the newest in a SeqLock.
//   HumanStateMonitor  the tick side: copies the newest sample out of the SeqLock and tells
//                      its age and the sequence gaps. No allocation, no lock, no system call
//                      (the tick passes its own clock reading).
#include <array>
#include <atomic>
#include <cstdint>
#include <functional>
#include <thread>

#include "ergolift/handoff/seqlock.hpp"
#include "ergolift/msg/human_state.hpp"

namespace ergolift::platform::dds {

// What the reader hands to the tick.
struct HumanStateSample {
  msg::HumanState state;
  std::int64_t receive_stamp_ns = 0;  // CLOCK_REALTIME when the reader took it
};

using HumanStateBox = handoff::SeqLock<HumanStateSample>;

struct ReaderStatistics {
  std::uint64_t received = 0;   // samples taken from DDS
  std::uint64_t accepted = 0;   // passed msg::check and were handed over
  std::array<std::uint64_t, 5> rejected{};  // by msg::HumanStateCheck value
  std::uint64_t deadline_missed = 0;        // requested-deadline-missed count of the reader
};

struct ReaderOptions {
  // Requested deadline (s): a publisher matches if it offers at most this (ergolift-stream
  // offers 4 periods), and a longer silence is counted in deadline_missed.
  double deadline_s = 0.25;
  // Reader history (keep last N): a reader thread that was descheduled drains the burst
  // in order; the tick still sees only the newest sample.
  int history_depth = 16;
  // true: take samples in Cyclone's receive thread (data-available listener), which saves
  // one thread wake-up per sample; false: a thread of the reader's own waits on a waitset.
  bool use_listener = true;
  msg::HumanStateBounds bounds;
  // Called on the reader thread for every accepted sample (tests, logging); may allocate.
  std::function<void(const HumanStateSample&)> on_sample;
};

// The reader takes its Cyclone configuration from CYCLONEDDS_URI as every Cyclone program
// does (unset: Cyclone's defaults); it sets none itself, so that the robot program holds no
// path of the source tree. Host programs and tests call msg::use_default_dds_config() first
// for the project's loopback configuration.
class HumanStateReader {
 public:
  // Creates the participant, topic and reader, and starts the thread; throws
  // std::runtime_error naming the DDS call that failed. Setup only: never from the tick.
  HumanStateReader(HumanStateBox& box, ReaderOptions options = {});
  ~HumanStateReader();  // stops the thread, deletes the participant
  HumanStateReader(const HumanStateReader&) = delete;
  HumanStateReader& operator=(const HumanStateReader&) = delete;

  [[nodiscard]] ReaderStatistics statistics() const noexcept;
  // Number of matched writers (a publisher has been discovered).
  [[nodiscard]] int matched_writers() const noexcept;

 private:
  void run();
  void drain();
  void take_all();
  static void on_data_available(int reader, void* self);

  HumanStateBox& box_;
  ReaderOptions options_;
  int participant_ = 0;
  int reader_ = 0;
  int waitset_ = 0;
  int guard_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<bool> draining_{false}, pending_{false};
  std::atomic<std::uint64_t> received_{0}, accepted_{0};
  std::array<std::atomic<std::uint64_t>, 5> rejected_{};
  std::thread thread_;
};

// Tick side.
enum class HumanStateStatus : std::uint8_t {
  none = 0,   // nothing received yet
  fresh = 1,  // the newest sample is younger than the staleness limit
  stale = 2,  // the newest sample is older than the limit (the stream stalled)
};

struct HumanStateView {
  HumanStateStatus status = HumanStateStatus::none;
  msg::HumanState state;            // the newest sample (valid unless status == none)
  std::int64_t age_ns = 0;          // now - publish_stamp_ns: publisher to tick
  std::int64_t transport_ns = 0;    // receive_stamp_ns - publish_stamp_ns
  bool is_new = false;              // a sample this tick has not seen before
  std::uint64_t gap = 0;            // sequence numbers skipped just before this new sample
  std::uint64_t missed_total = 0;   // all sequence numbers skipped so far
  std::uint64_t restarts = 0;       // times the sequence went backwards (publisher restarted)
};

class HumanStateMonitor {
 public:
  HumanStateMonitor(const HumanStateBox& box, std::int64_t stale_after_ns) noexcept
      : box_(box), stale_after_ns_(stale_after_ns) {}

  // Call once per tick with the tick's CLOCK_REALTIME reading.
  const HumanStateView& poll(std::int64_t now_ns) noexcept {
    HumanStateSample sample;
    const std::uint64_t version = box_.version();
    if (version != seen_version_ && box_.load(sample)) {
      seen_version_ = version;
      const std::uint64_t seq = sample.state.sequence_number;
      view_.is_new = seq != last_sequence_ || view_.status == HumanStateStatus::none;
      view_.gap = 0;
      if (view_.status != HumanStateStatus::none) {
        if (seq > last_sequence_ + 1) view_.gap = seq - last_sequence_ - 1;
        else if (seq < last_sequence_) ++view_.restarts;
      }
      view_.missed_total += view_.gap;
      last_sequence_ = seq;
      view_.state = sample.state;
      view_.transport_ns = sample.receive_stamp_ns - sample.state.publish_stamp_ns;
      if (view_.status == HumanStateStatus::none) view_.status = HumanStateStatus::fresh;
    } else {
      view_.is_new = false;
      view_.gap = 0;
    }
    if (view_.status != HumanStateStatus::none) {
      view_.age_ns = now_ns - view_.state.publish_stamp_ns;
      view_.status = view_.age_ns > stale_after_ns_ ? HumanStateStatus::stale : HumanStateStatus::fresh;
    }
    return view_;
  }

  [[nodiscard]] const HumanStateView& view() const noexcept { return view_; }

 private:
  const HumanStateBox& box_;
  std::int64_t stale_after_ns_;
  std::uint64_t seen_version_ = 0;
  std::uint64_t last_sequence_ = 0;
  HumanStateView view_;
};

}  // namespace ergolift::platform::dds
