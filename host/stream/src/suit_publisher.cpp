#include "ergolift/stream/suit_publisher.hpp"

#include <chrono>
#include <stdexcept>
#include <thread>
#include <utility>

#include <dds/dds.h>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ergolift/stream/suit_topics.hpp"
#include "ros2_types.h"  // generated

namespace ergolift::stream {
namespace {

static_assert(DDS_DOMAIN_DEFAULT == 0xFFFFFFFFu, "SuitPublisherOptions::domain's default");

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("DDS: " + what + " failed: " + dds_strretcode(e));
  return e;
}

void diagonal(double (&c)[9], double variance) {
  for (double& x : c) x = 0.0;
  c[0] = c[4] = c[8] = variance;
}

}  // namespace

struct SuitPublisher::Impl {
  std::vector<std::string> sensor_frames;
  std::vector<perception::ShoeChannels> shoes;
  dds_entity_t participant = 0;
  std::vector<dds_entity_t> imu_writers, front_writers, rear_writers;
  double orientation_variance = 0.0, gyro_variance = 0.0, acc_variance = 0.0;
  std::uint64_t published = 0, failures = 0;

  dds_entity_t writer(const dds_topic_descriptor_t* desc, const std::string& name, const dds_qos_t* qos) {
    const dds_entity_t topic = check(dds_create_topic(participant, desc, name.c_str(), qos, nullptr), "dds_create_topic " + name);
    return check(dds_create_writer(participant, topic, qos, nullptr), "dds_create_writer " + name);
  }

  std::vector<dds_entity_t> all_writers() const {
    std::vector<dds_entity_t> w = imu_writers;
    w.insert(w.end(), front_writers.begin(), front_writers.end());
    w.insert(w.end(), rear_writers.begin(), rear_writers.end());
    return w;
  }
};

SuitPublisher::SuitPublisher(std::vector<std::string> sensor_frames, std::vector<perception::ShoeChannels> shoes,
                             const SuitPublisherOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& d = *impl_;
  d.sensor_frames = std::move(sensor_frames);
  d.shoes = std::move(shoes);
  if (options.noise) {
    const auto& n = *options.noise;
    d.orientation_variance = n.orientation_sigma * n.orientation_sigma;
    d.gyro_variance = n.gyro_sigma * n.gyro_sigma + n.gyro_bias_sigma * n.gyro_bias_sigma;
    d.acc_variance = n.acc_sigma * n.acc_sigma;
  }
  msg::use_default_dds_config();
  d.participant = check(dds_create_participant(options.domain, nullptr, nullptr), "dds_create_participant");
  dds_qos_t* qos = msg::make_stream_qos(0.0, options.history_depth);
  try {
    for (const auto& f : d.sensor_frames) d.imu_writers.push_back(d.writer(&sensor_msgs_msg_dds__Imu__desc, suit_imu_topic(f), qos));
    for (const auto& s : d.shoes) {
      d.front_writers.push_back(d.writer(&geometry_msgs_msg_dds__WrenchStamped__desc, shoe_wrench_topic(s.front_frame), qos));
      d.rear_writers.push_back(d.writer(&geometry_msgs_msg_dds__WrenchStamped__desc, shoe_wrench_topic(s.rear_frame), qos));
    }
  } catch (...) {
    dds_delete_qos(qos);
    dds_delete(d.participant);
    throw;
  }
  dds_delete_qos(qos);
}

SuitPublisher::SuitPublisher(const perception::Recording& header, const SuitPublisherOptions& options)
    : SuitPublisher(header.sensor_frames, header.shoes, options) {}

SuitPublisher::~SuitPublisher() {
  if (impl_ && impl_->participant > 0) dds_delete(impl_->participant);
}

bool SuitPublisher::wait_for_readers(int readers, double timeout_s) {
  const auto writers = impl_->all_writers();
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < until) {
    bool all = true;
    for (const dds_entity_t w : writers) {
      dds_publication_matched_status_t st;
      if (dds_get_publication_matched_status(w, &st) != DDS_RETCODE_OK || static_cast<int>(st.current_count) < readers) {
        all = false;
        break;
      }
    }
    if (all) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      return true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

bool SuitPublisher::publish(const perception::RecordingFrame& frame) {
  Impl& d = *impl_;
  if (frame.imus.size() != d.sensor_frames.size() || frame.shoes.size() != d.shoes.size()) {
    ++d.failures;
    return false;
  }
  const StampParts stamp = split_stamp(stamp_ns(frame.t));
  bool ok = true;
  for (std::size_t k = 0; k < frame.imus.size(); ++k) {
    const perception::ImuSample& s = frame.imus[k];
    if (!s.valid) continue;
    sensor_msgs_msg_dds__Imu_ m{};
    m.header.stamp = {stamp.sec, stamp.nanosec};
    m.header.frame_id = d.sensor_frames[k].data();
    m.orientation = {s.q_IS.x(), s.q_IS.y(), s.q_IS.z(), s.q_IS.w()};
    diagonal(m.orientation_covariance, d.orientation_variance);
    m.angular_velocity = {s.omega_S.x(), s.omega_S.y(), s.omega_S.z()};
    diagonal(m.angular_velocity_covariance, d.gyro_variance);
    m.linear_acceleration = {s.acc_S.x(), s.acc_S.y(), s.acc_S.z()};
    diagonal(m.linear_acceleration_covariance, d.acc_variance);
    ok &= dds_write(d.imu_writers[k], &m) == DDS_RETCODE_OK;
  }
  for (std::size_t c = 0; c < frame.shoes.size(); ++c) {
    const perception::ShoeSample& s = frame.shoes[c];
    if (!s.valid) continue;
    const std::pair<const perception::Vector6d*, dds_entity_t> parts[2] = {{&s.wrench_front, d.front_writers[c]},
                                                                            {&s.wrench_rear, d.rear_writers[c]}};
    std::string* frames[2] = {&d.shoes[c].front_frame, &d.shoes[c].rear_frame};
    for (int k = 0; k < 2; ++k) {
      const perception::Vector6d& w = *parts[k].first;
      geometry_msgs_msg_dds__WrenchStamped_ m{};
      m.header.stamp = {stamp.sec, stamp.nanosec};
      m.header.frame_id = frames[k]->data();
      m.wrench.force = {w[0], w[1], w[2]};
      m.wrench.torque = {w[3], w[4], w[5]};
      ok &= dds_write(parts[k].second, &m) == DDS_RETCODE_OK;
    }
  }
  if (ok) ++d.published;
  else ++d.failures;
  return ok;
}

std::uint64_t SuitPublisher::frames_published() const noexcept { return impl_->published; }
std::uint64_t SuitPublisher::write_failures() const noexcept { return impl_->failures; }

}  // namespace ergolift::stream
