#pragma once
// Puts the suit's frames back together from samples that arrive one topic at a time
// (suit_topics.hpp): samples are grouped by header stamp, and frames leave in stamp order.
//
// A frame leaves as soon as every channel (each IMU, each shoe's front and rear sensor) has
// arrived for its stamp, or when waiting longer cannot complete it:
//   - each channel it lacks has already delivered a newer stamp (a topic's samples arrive in
//     order, so the missing one was lost), or has been silent for lag_periods (a dead
//     sensor does not hold every frame back), or
//   - a sample newer by more than lag_periods suit periods has arrived, or more than
//     max_pending frames are waiting.
// Such a frame leaves with the missing samples marked invalid (a shoe is valid only with
// both its sensors) and is counted; the estimator goes on without them. A sample for a stamp
// that already left is late and dropped; a stamp more than a second before the last frame
// that left starts a new run (the publisher restarted) and clears what is waiting. Memory is
// bounded: at most max_pending frames wait, and as many that left but were not taken.
#include <cstdint>
#include <deque>
#include <map>
#include <vector>

#include "ergolift/perception/recording.hpp"

namespace ergolift::stream {

struct AssembledFrame {
  perception::RecordingFrame frame;   // t is the stamp in seconds; source_line counts frames
  std::int64_t stamp_ns = 0;
  std::int64_t last_write_ns = 0;     // the newest writer timestamp among its samples (CLOCK_REALTIME)
  int missing = 0;                    // channels missing (0: complete)
  bool new_run = false;               // the first frame after the publisher's stamps went back
};

struct AssemblerSettings {
  std::int64_t period_ns = 10'000'000;  // the suit's sample period
  int lag_periods = 3;
  std::size_t max_pending = 64;
};

struct AssemblerStatistics {
  std::uint64_t samples = 0;          // accepted into a frame
  std::uint64_t complete = 0;         // frames that left complete
  std::uint64_t incomplete = 0;       // frames that left with samples missing
  std::uint64_t late = 0;             // samples for a frame that had already left
  std::uint64_t duplicates = 0;       // a second sample of one channel for one stamp
  std::uint64_t new_runs = 0;
  std::uint64_t dropped = 0;          // frames that left but were not taken before max_pending more
};

class SuitFrameAssembler {
 public:
  SuitFrameAssembler(std::size_t n_sensors, std::size_t n_shoes, const AssemblerSettings& settings = {});

  void add_imu(std::size_t sensor, std::int64_t stamp_ns, const perception::ImuSample& sample, std::int64_t write_ns);
  void add_wrench(std::size_t shoe, bool front, std::int64_t stamp_ns, const perception::Vector6d& wrench_F,
                  std::int64_t write_ns);
  // The next frame that may leave, oldest first; false if none.
  bool pop(AssembledFrame& out);
  // Lets every waiting frame leave as it is (end of a run).
  void flush();

  [[nodiscard]] std::size_t pending() const noexcept { return pending_.size(); }
  [[nodiscard]] const AssemblerStatistics& statistics() const noexcept { return stats_; }

 private:
  struct Pending {
    AssembledFrame out;
    std::vector<bool> have;  // per channel
    int count = 0;
  };
  Pending* slot(std::size_t channel, std::int64_t stamp_ns, std::int64_t write_ns);
  void release_ready();
  bool can_leave(const Pending& p) const;
  void release_front();

  std::size_t n_sensors_, n_shoes_, n_channels_;
  AssemblerSettings settings_;
  std::map<std::int64_t, Pending> pending_;
  std::deque<AssembledFrame> ready_;
  std::vector<std::int64_t> last_stamp_;  // newest stamp seen per channel
  bool started_ = false, released_any_ = false, new_run_ = false;
  std::int64_t newest_ = 0, last_released_ = 0;
  AssemblerStatistics stats_;
};

}  // namespace ergolift::stream
