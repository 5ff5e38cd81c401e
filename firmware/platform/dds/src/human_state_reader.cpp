#include "ergolift/platform/dds/human_state_reader.hpp"

#include <time.h>

#include <stdexcept>
#include <string>

#include <dds/dds.h>

#include "ergolift/msg/human_state_dds.hpp"

namespace ergolift::platform::dds {
namespace {

dds_entity_t check(dds_entity_t e, const char* what) {
  if (e < 0) throw std::runtime_error(std::string("DDS: ") + what + " failed: " + dds_strretcode(e));
  return e;
}

std::int64_t realtime_ns() noexcept {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
}

}  // namespace

HumanStateReader::HumanStateReader(HumanStateBox& box, ReaderOptions options)
    : box_(box), options_(std::move(options)) {
  participant_ = check(dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr), "dds_create_participant");
  dds_qos_t* qos = msg::make_stream_qos(options_.deadline_s, options_.history_depth);
  const dds_entity_t topic = check(
      dds_create_topic(participant_, &ergolift_msgs_msg_dds__HumanState__desc, msg::kHumanStateTopic, qos, nullptr),
      "dds_create_topic");
  dds_listener_t* listener = nullptr;
  if (options_.use_listener) {
    listener = dds_create_listener(this);
    dds_lset_data_available(listener, &HumanStateReader::on_data_available);
  }
  reader_ = check(dds_create_reader(participant_, topic, qos, listener), "dds_create_reader");
  if (listener) dds_delete_listener(listener);
  dds_delete_qos(qos);
  if (options_.use_listener) return;
  waitset_ = check(dds_create_waitset(participant_), "dds_create_waitset");
  const dds_entity_t readcond = check(dds_create_readcondition(reader_, DDS_ANY_STATE), "dds_create_readcondition");
  check(dds_waitset_attach(waitset_, readcond, reader_), "dds_waitset_attach");
  guard_ = check(dds_create_guardcondition(participant_), "dds_create_guardcondition");
  check(dds_waitset_attach(waitset_, guard_, 0), "dds_waitset_attach");
  thread_ = std::thread([this] { run(); });
}

void HumanStateReader::on_data_available(int /*reader*/, void* self) {
  static_cast<HumanStateReader*>(self)->drain();
}

HumanStateReader::~HumanStateReader() {
  stop_.store(true);
  if (guard_ > 0) dds_set_guardcondition(guard_, true);
  if (thread_.joinable()) thread_.join();
  dds_delete(participant_);  // also waits for a listener call in progress
}

void HumanStateReader::run() {
  while (!stop_.load(std::memory_order_relaxed)) {
    dds_waitset_wait(waitset_, nullptr, 0, DDS_MSECS(100));
    drain();
  }
}

// Takes every sample available. The seqlock has one writer: if a drain is in progress on
// another thread, the call leaves a note and that drain takes the new samples too.
void HumanStateReader::drain() {
  pending_.store(true, std::memory_order_release);
  while (!draining_.exchange(true, std::memory_order_acquire)) {
    while (pending_.exchange(false, std::memory_order_acq_rel)) take_all();
    draining_.store(false, std::memory_order_release);
    if (!pending_.load(std::memory_order_acquire)) return;
  }
}

void HumanStateReader::take_all() {
  // One preallocated sample: the type is fixed-size, so take() copies into it.
  ergolift_msgs_msg_dds__HumanState_ m;
  void* samples[1] = {&m};
  dds_sample_info_t info[1];
  HumanStateSample out;
  for (;;) {
    const dds_return_t n = dds_take(reader_, samples, info, 1, 1);
    if (n <= 0) break;
    if (!info[0].valid_data) continue;
    const std::int64_t now = realtime_ns();
    received_.fetch_add(1, std::memory_order_relaxed);
    msg::from_dds(m, out.state);
    const msg::HumanStateCheck c = msg::check(out.state, options_.bounds);
    if (c != msg::HumanStateCheck::ok) {
      rejected_[static_cast<int>(c)].fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    out.receive_stamp_ns = now;
    box_.store(out);
    accepted_.fetch_add(1, std::memory_order_relaxed);
    if (options_.on_sample) options_.on_sample(out);
  }
}

ReaderStatistics HumanStateReader::statistics() const noexcept {
  ReaderStatistics s;
  s.received = received_.load();
  s.accepted = accepted_.load();
  for (std::size_t i = 0; i < s.rejected.size(); ++i) s.rejected[i] = rejected_[i].load();
  dds_requested_deadline_missed_status_t d;
  if (dds_get_requested_deadline_missed_status(reader_, &d) == DDS_RETCODE_OK) s.deadline_missed = d.total_count;
  return s;
}

int HumanStateReader::matched_writers() const noexcept {
  dds_subscription_matched_status_t st;
  if (dds_get_subscription_matched_status(reader_, &st) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(st.current_count);
}

}  // namespace ergolift::platform::dds
