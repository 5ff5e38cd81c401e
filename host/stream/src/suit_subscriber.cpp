#include "ergolift/stream/suit_subscriber.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <dds/dds.h>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ergolift/stream/suit_topics.hpp"
#include "ros2_types.h"  // generated

namespace ergolift::stream {
namespace {

static_assert(DDS_DOMAIN_DEFAULT == 0xFFFFFFFFu, "SuitSubscriberOptions::domain's default");

dds_entity_t check(dds_entity_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("DDS: " + what + " failed: " + dds_strretcode(e));
  return e;
}

// One sample as taken, before it goes to the assembler.
struct Taken {
  std::int64_t stamp_ns = 0;
  std::int64_t write_ns = 0;
  std::size_t channel = 0;  // sensors first, then front and rear of each shoe
  perception::ImuSample imu;
  perception::Vector6d wrench = perception::Vector6d::Zero();
};

}  // namespace

struct SuitSubscriber::Impl {
  std::size_t n_sensors = 0, n_shoes = 0;
  dds_entity_t participant = 0, waitset = 0;
  std::vector<dds_entity_t> readers;  // per channel
  SuitFrameAssembler assembler;
  std::vector<Taken> batch;
  std::vector<std::pair<std::int64_t, std::size_t>> order;
  std::uint64_t no_orientation = 0;

  Impl(std::size_t sensors, std::size_t shoes, const AssemblerSettings& s)
      : n_sensors(sensors), n_shoes(shoes), assembler(sensors, shoes, s) {}

  void reader(const dds_topic_descriptor_t* desc, const std::string& name, const dds_qos_t* qos) {
    const dds_entity_t topic = check(dds_create_topic(participant, desc, name.c_str(), qos, nullptr), "dds_create_topic " + name);
    const dds_entity_t r = check(dds_create_reader(participant, topic, qos, nullptr), "dds_create_reader " + name);
    const dds_entity_t cond = check(dds_create_readcondition(r, DDS_ANY_STATE), "dds_create_readcondition " + name);
    check(dds_waitset_attach(waitset, cond, static_cast<dds_attach_t>(readers.size())), "dds_waitset_attach " + name);
    readers.push_back(r);
  }

  // Takes everything the readers hold, then hands it to the assembler in stamp order, so
  // that the order the topics are visited in does not matter after a late wake-up.
  void drain() {
    batch.clear();
    constexpr int kMax = 32;
    void* samples[kMax];
    dds_sample_info_t infos[kMax];
    for (std::size_t c = 0; c < readers.size(); ++c) {
      for (;;) {
        std::fill(std::begin(samples), std::end(samples), nullptr);
        const dds_return_t n = dds_take(readers[c], samples, infos, kMax, kMax);
        if (n <= 0) break;
        for (int i = 0; i < n; ++i) {
          if (!infos[i].valid_data) continue;
          Taken t;
          t.channel = c;
          t.write_ns = infos[i].source_timestamp;
          if (c < n_sensors) {
            const auto& m = *static_cast<const sensor_msgs_msg_dds__Imu_*>(samples[i]);
            t.stamp_ns = join_stamp(m.header.stamp.sec, m.header.stamp.nanosec);
            t.imu.valid = m.orientation_covariance[0] != -1.0;
            if (!t.imu.valid) ++no_orientation;
            t.imu.q_IS = Eigen::Quaterniond(m.orientation.w, m.orientation.x, m.orientation.y, m.orientation.z);
            t.imu.omega_S = {m.angular_velocity.x, m.angular_velocity.y, m.angular_velocity.z};
            t.imu.acc_S = {m.linear_acceleration.x, m.linear_acceleration.y, m.linear_acceleration.z};
          } else {
            const auto& m = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[i]);
            t.stamp_ns = join_stamp(m.header.stamp.sec, m.header.stamp.nanosec);
            t.wrench << m.wrench.force.x, m.wrench.force.y, m.wrench.force.z, m.wrench.torque.x, m.wrench.torque.y,
                m.wrench.torque.z;
          }
          batch.push_back(std::move(t));
        }
        dds_return_loan(readers[c], samples, n);
        if (n < kMax) break;
      }
    }
    // Sorted through an index: std::stable_sort's buffer is not aligned for Eigen's members.
    order.clear();
    for (std::size_t i = 0; i < batch.size(); ++i) order.emplace_back(batch[i].stamp_ns, i);
    std::sort(order.begin(), order.end());
    for (const auto& [stamp, i] : order) {
      const Taken& t = batch[i];
      if (t.channel < n_sensors) {
        assembler.add_imu(t.channel, t.stamp_ns, t.imu, t.write_ns);
      } else {
        const std::size_t k = t.channel - n_sensors;
        assembler.add_wrench(k / 2, k % 2 == 0, t.stamp_ns, t.wrench, t.write_ns);
      }
    }
  }
};

SuitSubscriber::SuitSubscriber(std::vector<std::string> sensor_frames, std::vector<perception::ShoeChannels> shoes,
                               const SuitSubscriberOptions& options) {
  AssemblerSettings a;
  a.period_ns = static_cast<std::int64_t>(std::llround(options.period_s * 1e9));
  a.lag_periods = options.lag_periods;
  impl_ = std::make_unique<Impl>(sensor_frames.size(), shoes.size(), a);
  Impl& d = *impl_;
  msg::use_default_dds_config();
  d.participant = check(dds_create_participant(options.domain, nullptr, nullptr), "dds_create_participant");
  dds_qos_t* qos = msg::make_stream_qos(0.0, options.history_depth > 0 ? options.history_depth : kSuitReaderDepth);
  try {
    d.waitset = check(dds_create_waitset(d.participant), "dds_create_waitset");
    for (const auto& f : sensor_frames) d.reader(&sensor_msgs_msg_dds__Imu__desc, suit_imu_topic(f), qos);
    for (const auto& s : shoes) {
      d.reader(&geometry_msgs_msg_dds__WrenchStamped__desc, shoe_wrench_topic(s.front_frame), qos);
      d.reader(&geometry_msgs_msg_dds__WrenchStamped__desc, shoe_wrench_topic(s.rear_frame), qos);
    }
  } catch (...) {
    dds_delete_qos(qos);
    dds_delete(d.participant);
    throw;
  }
  dds_delete_qos(qos);
}

SuitSubscriber::~SuitSubscriber() {
  if (impl_ && impl_->participant > 0) dds_delete(impl_->participant);
}

bool SuitSubscriber::next(AssembledFrame& out, double timeout_s) {
  Impl& d = *impl_;
  using clock = std::chrono::steady_clock;
  const auto until = clock::now() + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(timeout_s));
  for (;;) {
    if (d.assembler.pop(out)) return true;
    const auto left = std::chrono::duration_cast<std::chrono::nanoseconds>(until - clock::now()).count();
    if (left <= 0) return false;
    const dds_return_t n = dds_waitset_wait(d.waitset, nullptr, 0, static_cast<dds_duration_t>(left));
    if (n < 0) return false;
    if (n == 0) return d.assembler.pop(out);
    d.drain();
  }
}

void SuitSubscriber::flush() { impl_->assembler.flush(); }

int SuitSubscriber::matched_writers() const {
  int total = 0;
  for (const dds_entity_t r : impl_->readers) {
    dds_subscription_matched_status_t st;
    if (dds_get_subscription_matched_status(r, &st) == DDS_RETCODE_OK) total += static_cast<int>(st.current_count);
  }
  return total;
}

std::size_t SuitSubscriber::pending() const noexcept { return impl_->assembler.pending(); }

SuitSubscriberStatistics SuitSubscriber::statistics() const noexcept {
  return {impl_->assembler.statistics(), impl_->no_orientation};
}

}  // namespace ergolift::stream
