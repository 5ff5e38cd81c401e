#pragma once
// Subscribes to the suit's and the shoes' topics (suit_topics.hpp) and hands back whole
// frames, in stamp order, as SuitFrameAssembler puts them together: what `ergolift stream
// --input dds` estimates from. A message's header stamp is the frame's time; its frame_id is
// not checked (the topic names the sensor). An Imu whose orientation_covariance[0] is -1
// (ROS 2: orientation not measured) is kept as a missing sensor, since the estimator needs
// the orientation.
//
// The readers are taken on the caller's thread (a waitset inside next()), so frames are
// assembled and handed over without another thread or a lock.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/perception/recording.hpp"
#include "ergolift/stream/suit_frame_assembler.hpp"

namespace ergolift::stream {

struct SuitSubscriberOptions {
  double period_s = 0.01;             // the suit's sample period
  int lag_periods = 3;                // how long a frame may wait for a late sample
  int history_depth = 0;              // keep last, per topic; 0: kSuitReaderDepth
  std::uint32_t domain = 0xFFFFFFFFu; // DDS_DOMAIN_DEFAULT
};

struct SuitSubscriberStatistics {
  AssemblerStatistics frames;
  std::uint64_t no_orientation = 0;   // Imu samples without an orientation
};

class SuitSubscriber {
 public:
  // Creates a participant and a reader per sensor and per shoe FT sensor; throws
  // std::runtime_error naming the DDS call and topic that failed.
  SuitSubscriber(std::vector<std::string> sensor_frames, std::vector<perception::ShoeChannels> shoes,
                 const SuitSubscriberOptions& options = {});
  ~SuitSubscriber();
  SuitSubscriber(const SuitSubscriber&) = delete;
  SuitSubscriber& operator=(const SuitSubscriber&) = delete;

  // The next frame, waiting up to timeout_s for the samples that complete one; false on
  // timeout (or a DDS error, which is counted as a timeout).
  bool next(AssembledFrame& out, double timeout_s);
  // Lets the frames still waiting leave as they are (end of a run); next() returns them.
  void flush();

  // Writers matched, summed over every topic (a full suit: sensors + 2 per shoe).
  [[nodiscard]] int matched_writers() const;
  [[nodiscard]] std::size_t pending() const noexcept;
  [[nodiscard]] SuitSubscriberStatistics statistics() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ergolift::stream
