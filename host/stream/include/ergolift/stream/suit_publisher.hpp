#pragma once
// Publishes the inertial suit's and the force shoes' frames over Cyclone DDS as standard
// ROS 2 messages, one topic per sensor (suit_topics.hpp): what a suit driver sends, and what
// the simulator sends for its simulated person.
//   rt/suit/<sensor_frame>/imu     sensor_msgs/msg/Imu, frame_id the sensor frame
//   rt/shoes/<ft_frame>/wrench     geometry_msgs/msg/WrenchStamped, frame_id the FT frame
// Every message of a frame is stamped with the frame's measurement time t. A sample marked
// invalid (a sensor missing from the frame) is not sent. Covariances: diagonal, from the
// noise model when one is given (the gyro's includes its bias); all zeros otherwise, which
// ROS 2 reads as "unknown".
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/synthetic.hpp"

namespace ergolift::stream {

struct SuitPublisherOptions {
  std::optional<perception::SyntheticNoise> noise;  // for the covariances
  int history_depth = 4;                            // keep last, per topic
  std::uint32_t domain = 0xFFFFFFFFu;               // DDS_DOMAIN_DEFAULT
};

class SuitPublisher {
 public:
  // Creates a participant and a writer per sensor and per shoe FT sensor; throws
  // std::runtime_error naming the DDS call and topic that failed. Uses the loopback
  // configuration unless CYCLONEDDS_URI is set (msg::use_default_dds_config()).
  SuitPublisher(std::vector<std::string> sensor_frames, std::vector<perception::ShoeChannels> shoes,
                const SuitPublisherOptions& options = {});
  // The recording's sensors and shoes (its frames are not used).
  explicit SuitPublisher(const perception::Recording& header, const SuitPublisherOptions& options = {});
  ~SuitPublisher();
  SuitPublisher(const SuitPublisher&) = delete;
  SuitPublisher& operator=(const SuitPublisher&) = delete;

  // Waits up to timeout_s until every topic has at least `readers` matched readers, then
  // 0.1 s more so that they have matched these writers too (best effort drops earlier samples).
  bool wait_for_readers(int readers, double timeout_s);
  // Writes every valid sample of the frame. False if a write failed or the frame's sample
  // counts differ from the sensors and shoes given at construction (nothing is written then).
  bool publish(const perception::RecordingFrame& frame);

  [[nodiscard]] std::uint64_t frames_published() const noexcept;
  [[nodiscard]] std::uint64_t write_failures() const noexcept;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ergolift::stream
