#pragma once
// Publishes the estimated human state over Cyclone DDS (C API): the fixed-size loop topic
// rt/ergolift/human_state (ergolift_msgs::msg::dds_::HumanState_) and ROS 2 topics for
// inspection (names and QoS in ergolift/msg/human_state_dds.hpp):
//   rt/human/joint_states         sensor_msgs/JointState (names, positions, velocities)
//   rt/human/base_pose            geometry_msgs/PoseStamped   frame "world"
//   rt/human/base_twist           geometry_msgs/TwistStamped  frame "world" (mixed: pelvis
//                                 origin velocity and angular velocity, both in world)
//   rt/human/center_of_mass       geometry_msgs/PointStamped  frame "world"
//   rt/human/momentum_rate        geometry_msgs/WrenchStamped frame "world", about the CoM
//   rt/human/{l,r}_shoe_{front,rear}/wrench  geometry_msgs/WrenchStamped, oriented as world
//                                 at the FT sensor origin, frame_id the FT frame's name
// Header stamps are the publish time (CLOCK_REALTIME) of the ROS 2 messages.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "ergolift/msg/human_state.hpp"

namespace ergolift::stream {

struct PublisherOptions {
  double period_s = 0.01;    // publishing period, for the deadline QoS
  bool ros_topics = true;    // also publish the ROS 2 topics
  std::vector<std::string> joint_names;
  std::vector<std::string> shoe_frames = {"l_shoe_front_ft", "l_shoe_rear_ft", "r_shoe_front_ft",
                                          "r_shoe_rear_ft"};
};

class HumanStatePublisher {
 public:
  // Creates the participant, topics and writers; throws std::runtime_error naming the
  // DDS call that failed.
  explicit HumanStatePublisher(const PublisherOptions& options);
  ~HumanStatePublisher();
  HumanStatePublisher(const HumanStatePublisher&) = delete;
  HumanStatePublisher& operator=(const HumanStatePublisher&) = delete;

  // Waits up to timeout_s for at least `readers` matched readers of the loop topic, then
  // 0.1 s more so that they have matched this writer too (best effort drops earlier samples).
  bool wait_for_readers(int readers, double timeout_s);
  // Writes the ROS 2 topics, then stamps publish_stamp_ns and writes the loop topic.
  // Returns false if a write failed.
  bool publish(msg::HumanState& state);

 private:
  bool publish_ros(const msg::HumanState& state);
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// CLOCK_REALTIME in nanoseconds (the clock of publish_stamp_ns).
std::int64_t realtime_ns() noexcept;

}  // namespace ergolift::stream
