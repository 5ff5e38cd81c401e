#include "ergolift/stream/human_state_publisher.hpp"

#include <time.h>

#include <chrono>
#include <stdexcept>
#include <thread>

#include <dds/dds.h>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ros2_types.h"  // generated

namespace ergolift::stream {
namespace {

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DDS: ") + what + " failed: " + dds_strretcode(e));
  return e;
}

void stamp(std_msgs_msg_dds__Header_& h, std::int64_t ns, char* frame) {
  h.stamp.sec = static_cast<std::int32_t>(ns / 1000000000);
  h.stamp.nanosec = static_cast<std::uint32_t>(ns % 1000000000);
  h.frame_id = frame;
}

}  // namespace

std::int64_t realtime_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

struct HumanStatePublisher::Impl {
  PublisherOptions options;
  dds_entity_t participant = 0;
  dds_entity_t loop_writer = 0;
  dds_entity_t joints_writer = 0, pose_writer = 0, twist_writer = 0, com_writer = 0, hdot_writer = 0;
  dds_entity_t shoe_writers[msg::kShoeWrenches] = {};
  std::vector<std::string> names;
  std::vector<char*> name_ptrs;
  std::vector<double> position, velocity;
  std::string world = "world";
  std::vector<std::string> shoe_frames;

  dds_entity_t writer(const dds_topic_descriptor_t* desc, const char* name, dds_qos_t* qos) {
    const dds_entity_t topic = check(dds_create_topic(participant, desc, name, qos, nullptr), name);
    return check(dds_create_writer(participant, topic, qos, nullptr), name);
  }
};

HumanStatePublisher::HumanStatePublisher(const PublisherOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.options = options;
  msg::use_default_dds_config();
  d.participant = check(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr), "dds_create_participant");
  dds_qos_t* loop_qos = msg::make_stream_qos(4.0 * options.period_s, 1);
  d.loop_writer = d.writer(&ergolift_msgs_msg_dds__HumanState__desc, msg::kHumanStateTopic, loop_qos);
  dds_delete_qos(loop_qos);
  if (options.ros_topics) {
    dds_qos_t* qos = msg::make_stream_qos(4.0 * options.period_s, 8);
    d.joints_writer = d.writer(&sensor_msgs_msg_dds__JointState__desc, msg::kJointStatesTopic, qos);
    d.pose_writer = d.writer(&geometry_msgs_msg_dds__PoseStamped__desc, msg::kBasePoseTopic, qos);
    d.twist_writer = d.writer(&geometry_msgs_msg_dds__TwistStamped__desc, msg::kBaseTwistTopic, qos);
    d.com_writer = d.writer(&geometry_msgs_msg_dds__PointStamped__desc, msg::kCenterOfMassTopic, qos);
    d.hdot_writer = d.writer(&geometry_msgs_msg_dds__WrenchStamped__desc, msg::kMomentumRateTopic, qos);
    for (int i = 0; i < msg::kShoeWrenches; ++i)
      d.shoe_writers[i] = d.writer(&geometry_msgs_msg_dds__WrenchStamped__desc, msg::kShoeWrenchTopics[i], qos);
    dds_delete_qos(qos);
  }
  d.names = options.joint_names;
  for (auto& n : d.names) d.name_ptrs.push_back(n.data());
  d.position.resize(d.names.size());
  d.velocity.resize(d.names.size());
  d.shoe_frames = options.shoe_frames;
  d.shoe_frames.resize(msg::kShoeWrenches, "world");
}

HumanStatePublisher::~HumanStatePublisher() {
  if (impl_ && impl_->participant > 0) dds_delete(impl_->participant);
}

bool HumanStatePublisher::wait_for_readers(int readers, double timeout_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(impl_->loop_writer, &st) == DDS_RETCODE_OK &&
        static_cast<int>(st.current_count) >= readers) {
      // Discovery is two-sided: give the readers time to match this writer as well, since
      // best-effort samples written before that are lost.
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

bool HumanStatePublisher::publish(msg::HumanState& x) {
  Impl& d = *impl_;
  // The ROS 2 topics first, the loop topic last: its stamp is the moment of its own write,
  // and the receiving side is not disturbed by the inspection topics right after it.
  bool ok = true;
  if (d.options.ros_topics) ok = publish_ros(x);
  x.publish_stamp_ns = realtime_ns();
  ergolift_msgs_msg_dds__HumanState_ m;
  msg::to_dds(x, m);
  ok &= dds_write(d.loop_writer, &m) == DDS_RETCODE_OK;
  return ok;
}

bool HumanStatePublisher::publish_ros(const msg::HumanState& x) {
  Impl& d = *impl_;
  bool ok = true;
  const std::int64_t t = realtime_ns();
  char* world = d.world.data();
  sensor_msgs_msg_dds__JointState_ js{};
  stamp(js.header, t, world);
  const std::size_t n = std::min<std::size_t>(d.names.size(), x.n_joints);
  for (std::size_t j = 0; j < n; ++j) {
    d.position[j] = x.s[j];
    d.velocity[j] = x.s_dot[j];
  }
  js.name._length = js.name._maximum = static_cast<std::uint32_t>(n);
  js.name._buffer = d.name_ptrs.data();
  js.name._release = false;
  js.position._length = js.position._maximum = static_cast<std::uint32_t>(n);
  js.position._buffer = d.position.data();
  js.position._release = false;
  js.velocity._length = js.velocity._maximum = static_cast<std::uint32_t>(n);
  js.velocity._buffer = d.velocity.data();
  js.velocity._release = false;
  ok &= dds_write(d.joints_writer, &js) == DDS_RETCODE_OK;

  geometry_msgs_msg_dds__PoseStamped_ pose{};
  stamp(pose.header, t, world);
  pose.pose.position = {x.p_IB[0], x.p_IB[1], x.p_IB[2]};
  pose.pose.orientation = {x.quat_IB[1], x.quat_IB[2], x.quat_IB[3], x.quat_IB[0]};
  ok &= dds_write(d.pose_writer, &pose) == DDS_RETCODE_OK;

  geometry_msgs_msg_dds__TwistStamped_ twist{};
  stamp(twist.header, t, world);
  twist.twist.linear = {x.v_IB[0], x.v_IB[1], x.v_IB[2]};
  twist.twist.angular = {x.omega_IB[0], x.omega_IB[1], x.omega_IB[2]};
  ok &= dds_write(d.twist_writer, &twist) == DDS_RETCODE_OK;

  geometry_msgs_msg_dds__PointStamped_ com{};
  stamp(com.header, t, world);
  com.point = {x.p_IG[0], x.p_IG[1], x.p_IG[2]};
  ok &= dds_write(d.com_writer, &com) == DDS_RETCODE_OK;

  geometry_msgs_msg_dds__WrenchStamped_ w{};
  stamp(w.header, t, world);
  w.wrench.force = {x.momentum_rate_G[0], x.momentum_rate_G[1], x.momentum_rate_G[2]};
  w.wrench.torque = {x.momentum_rate_G[3], x.momentum_rate_G[4], x.momentum_rate_G[5]};
  ok &= dds_write(d.hdot_writer, &w) == DDS_RETCODE_OK;
  for (int i = 0; i < msg::kShoeWrenches; ++i) {
    stamp(w.header, t, d.shoe_frames[i].data());
    const auto& s = x.shoe_wrench[i];
    w.wrench.force = {s[0], s[1], s[2]};
    w.wrench.torque = {s[3], s[4], s[5]};
    ok &= dds_write(d.shoe_writers[i], &w) == DDS_RETCODE_OK;
  }
  return ok;
}

}  // namespace ergolift::stream
