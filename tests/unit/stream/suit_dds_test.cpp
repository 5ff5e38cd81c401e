// The suit and the shoes as ROS 2 messages on loopback: SuitPublisher → SuitSubscriber in
// this process gives back every frame as sent, bit for bit; `ergolift-stream --input dds`
// in another process estimates the frames this process publishes at 100 Hz and publishes
// the same states as the estimator run here on the same frames; it stops on --count, on
// the idle timeout and on SIGTERM, and reports bad arguments in one line.
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/msg/dds_config.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ergolift/perception/human_estimator.hpp"
#include "ergolift/perception/suit_layout.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/stream/suit_publisher.hpp"
#include "ergolift/stream/suit_subscriber.hpp"
#include "ergolift/stream/suit_topics.hpp"
#include "ros2_types.h"

namespace {

using namespace ergolift;
using namespace std::chrono_literals;
using Human = gen::paper::human::Model;

// This process's participants and the streams it starts (which inherit the variable) on
// loopback, as every host program of the project, but in a domain of their own: other
// programs on this machine (a simulator, ergolift-rt, another build's tests) publish the same
// topics on the default domain, and a stranger's human state here would fail the counts.
// A CYCLONEDDS_URI set by the user is kept.
struct PrivateLoopbackDomain {
  std::filesystem::path file;
  std::string uri;

  PrivateLoopbackDomain() {
    if (const char* set = std::getenv("CYCLONEDDS_URI"); set != nullptr && set[0] != '\0') {
      uri = set;
      return;
    }
    std::ifstream in(msg::kLoopbackConfigPath);
    std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string any = "<Domain Id=\"any\">";
    const auto at = xml.find(any);
    if (at == std::string::npos) {
      uri = msg::use_default_dds_config();
      return;
    }
    xml.replace(at, any.size(), "<Domain Id=\"" + std::to_string(1 + getpid() % 200) + "\">");
    file = std::filesystem::temp_directory_path() / ("ergolift_suit_dds_" + std::to_string(getpid()) + ".xml");
    std::ofstream(file) << xml;
    uri = msg::use_default_dds_config(file.string());
  }
  ~PrivateLoopbackDomain() {
    std::error_code ignored;
    if (!file.empty()) std::filesystem::remove(file, ignored);
  }
};
const PrivateLoopbackDomain kDds;

// The synthetic person `ergolift stream --input synthetic` publishes (run_stream.cpp), with
// noise so that no value is special, and, optionally, a sensor missing for a while.
perception::Recording synthetic_recording(double duration, bool dropout = false,
                                          std::vector<rbd::Configuration<Human>>* truth = nullptr) {
  rbd::Configuration<Human> q0;
  q0.p_IB = {0.0, 0.0, 1.0};
  perception::SyntheticHuman<Human> human(perception::SyntheticHuman<Human>::default_motion(1), q0,
                                          rbd::frame_index<Human>("l_sole"));
  perception::SyntheticSettings s;
  s.rate = 100.0;
  s.duration = duration;
  s.shoe_loaded = {true, false};
  s.noise.orientation_sigma = 0.5 * M_PI / 180.0;
  s.noise.gyro_sigma = 0.02;
  s.noise.gyro_bias_sigma = 0.01;
  s.noise.acc_sigma = 0.05;
  s.noise.wrench_sigma = 2.0;
  s.noise.seed = 7;
  if (dropout) s.dropouts.push_back({1.0, 0.1, 2});
  return human.record(perception::imu_frames<Human>(), perception::default_shoe_channels(), s, truth);
}

bool same(const perception::RecordingFrame& a, const perception::RecordingFrame& b, std::string& why) {
  std::ostringstream o;
  if (a.t != b.t) o << "t " << a.t << " != " << b.t << "; ";
  for (std::size_t k = 0; k < a.imus.size(); ++k) {
    const auto &x = a.imus[k], &y = b.imus[k];
    if (x.valid != y.valid) o << "imu " << k << " valid; ";
    if (x.valid && (x.q_IS.coeffs() != y.q_IS.coeffs() || x.omega_S != y.omega_S || x.acc_S != y.acc_S))
      o << "imu " << k << " values; ";
  }
  for (std::size_t c = 0; c < a.shoes.size(); ++c) {
    const auto &x = a.shoes[c], &y = b.shoes[c];
    if (x.valid != y.valid) o << "shoe " << c << " valid; ";
    if (x.valid && (x.wrench_front != y.wrench_front || x.wrench_rear != y.wrench_rear)) o << "shoe " << c << " values; ";
  }
  why = o.str();
  return why.empty();
}

TEST(SuitDds, FramesComeBackAsSentInThisProcess) {
  const perception::Recording rec = synthetic_recording(3.0, true);
  stream::SuitSubscriber subscriber(rec.sensor_frames, rec.shoes);
  perception::SyntheticNoise noise;
  noise.orientation_sigma = 0.01;
  stream::SuitPublisher publisher(rec, {noise});
  ASSERT_TRUE(publisher.wait_for_readers(1, 20.0));
  EXPECT_EQ(subscriber.matched_writers(), static_cast<int>(rec.sensor_frames.size() + 2 * rec.shoes.size()));

  std::vector<stream::AssembledFrame> received;
  std::thread consumer([&] {
    stream::AssembledFrame f;
    // Until 0.5 s without a frame after the last one was sent.
    while (subscriber.next(f, 0.5)) received.push_back(f);
  });
  for (const auto& frame : rec.frames) {
    ASSERT_TRUE(publisher.publish(frame));
    std::this_thread::sleep_for(2ms);
  }
  consumer.join();
  EXPECT_EQ(publisher.frames_published(), rec.frames.size());

  std::map<std::int64_t, const perception::RecordingFrame*> sent;
  for (const auto& f : rec.frames) sent[stream::stamp_ns(f.t)] = &f;
  std::size_t equal = 0;
  std::int64_t previous = -1;
  for (const auto& f : received) {
    EXPECT_GT(f.stamp_ns, previous) << "frames leave in stamp order";
    previous = f.stamp_ns;
    ASSERT_TRUE(sent.count(f.stamp_ns)) << f.stamp_ns;
    std::string why;
    if (same(f.frame, *sent[f.stamp_ns], why)) ++equal;
    else ADD_FAILURE() << "frame at " << f.frame.t << ": " << why;
  }
  // Best effort on loopback within one process loses nothing in practice; 1 % is allowed.
  // The frames of the drop-out leave with sensor 2 missing, as sent, and count as incomplete.
  std::printf("[ figures ] %zu of %zu frames back, %zu equal, %llu incomplete, %llu late\n", received.size(),
              rec.frames.size(), equal, static_cast<unsigned long long>(subscriber.statistics().frames.incomplete),
              static_cast<unsigned long long>(subscriber.statistics().frames.late));
  EXPECT_GE(equal, rec.frames.size() * 99 / 100);
  EXPECT_EQ(subscriber.statistics().frames.incomplete, 10u);
  EXPECT_EQ(subscriber.pending(), 0u);
}

TEST(SuitDds, TheMessagesAreStandardRos2Imu) {
  // A ROS 2-style reader of one sensor's topic sees the fields where ROS 2 puts them.
  const perception::Recording rec = synthetic_recording(0.1);
  const dds_entity_t pp = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  ASSERT_GT(pp, 0);
  dds_qos_t* qos = msg::make_stream_qos(0.0, 16);
  const std::string topic_name = stream::suit_imu_topic("pelvis_imu");
  EXPECT_EQ(topic_name, "rt/suit/pelvis_imu/imu");
  const dds_entity_t topic = dds_create_topic(pp, &sensor_msgs_msg_dds__Imu__desc, topic_name.c_str(), qos, nullptr);
  const dds_entity_t reader = dds_create_reader(pp, topic, qos, nullptr);
  const std::string shoe_name = stream::shoe_wrench_topic("l_shoe_front_ft");
  EXPECT_EQ(shoe_name, "rt/shoes/l_shoe_front_ft/wrench");
  const dds_entity_t shoe_topic =
      dds_create_topic(pp, &geometry_msgs_msg_dds__WrenchStamped__desc, shoe_name.c_str(), qos, nullptr);
  const dds_entity_t shoe_reader = dds_create_reader(pp, shoe_topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(reader, 0);
  ASSERT_GT(shoe_reader, 0);
  {
    stream::SuitPublisher publisher(rec);  // no noise model: covariances unknown (zeros)
    for (int i = 0; i < 500; ++i) {
      dds_subscription_matched_status_t a, b;
      dds_get_subscription_matched_status(reader, &a);
      dds_get_subscription_matched_status(shoe_reader, &b);
      if (a.current_count > 0 && b.current_count > 0) break;
      std::this_thread::sleep_for(10ms);
    }
    std::this_thread::sleep_for(100ms);
    ASSERT_TRUE(publisher.publish(rec.frames[7]));
    std::this_thread::sleep_for(200ms);
  }
  const int pelvis = static_cast<int>(std::find(rec.sensor_frames.begin(), rec.sensor_frames.end(), "pelvis_imu") -
                                      rec.sensor_frames.begin());
  const perception::ImuSample& x = rec.frames[7].imus[pelvis];
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  ASSERT_EQ(dds_take(reader, samples, info, 1, 1), 1);
  const auto& m = *static_cast<const sensor_msgs_msg_dds__Imu_*>(samples[0]);
  EXPECT_STREQ(m.header.frame_id, "pelvis_imu");
  EXPECT_EQ(m.header.stamp.sec, 0);
  EXPECT_EQ(m.header.stamp.nanosec, 70'000'000u);
  EXPECT_EQ(m.orientation.w, x.q_IS.w());
  EXPECT_EQ(m.orientation.x, x.q_IS.x());
  EXPECT_EQ(m.angular_velocity.z, x.omega_S.z());
  EXPECT_EQ(m.linear_acceleration.z, x.acc_S.z());
  for (int i = 0; i < 9; ++i) EXPECT_EQ(m.orientation_covariance[i], 0.0);
  dds_return_loan(reader, samples, 1);
  samples[0] = nullptr;
  ASSERT_EQ(dds_take(shoe_reader, samples, info, 1, 1), 1);
  const auto& w = *static_cast<const geometry_msgs_msg_dds__WrenchStamped_*>(samples[0]);
  EXPECT_STREQ(w.header.frame_id, "l_shoe_front_ft");
  EXPECT_EQ(w.wrench.force.z, rec.frames[7].shoes[0].wrench_front[2]);
  EXPECT_EQ(w.wrench.torque.x, rec.frames[7].shoes[0].wrench_front[3]);
  dds_return_loan(shoe_reader, samples, 1);
  dds_delete(pp);
}

// ergolift-stream in another process, its stderr in a file; the pid to signal it.
struct Child {
  pid_t pid = -1;
  std::string log;

  Child(const std::vector<std::string>& args, const std::string& log_path) : log(log_path) {
    // Everything the child needs is ready before fork(): this process has DDS threads.
    std::vector<std::string> strings = {ERGOLIFT_STREAM_EXE};
    strings.insert(strings.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : strings) argv.push_back(a.data());
    argv.push_back(nullptr);
    const int fd = open(log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    pid = fork();
    if (pid == 0) {
      dup2(fd, 2);
      dup2(fd, 1);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(fd);
  }
  ~Child() {
    std::error_code ignored;
    std::filesystem::remove(log, ignored);
  }
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;
  // Exit status (or -1 if it did not exit normally within timeout_s, when it is killed).
  int wait(double timeout_s) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    int st = 0;
    while (std::chrono::steady_clock::now() < until) {
      if (waitpid(pid, &st, WNOHANG) == pid) return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      std::this_thread::sleep_for(10ms);
    }
    kill(pid, SIGKILL);
    waitpid(pid, &st, 0);
    return -1;
  }
  std::string output() const {
    std::ifstream in(log);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
};

std::string log_path(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / "ergolift_suit_dds_test";
  std::filesystem::create_directories(dir);
  return (dir / (name + "_" + std::to_string(getpid()) + ".log")).string();
}

TEST(SuitDds, StreamEstimatesTheSuitFramesOfAnotherProcess) {
  constexpr int kCount = 200;
  std::vector<rbd::Configuration<Human>> truth;
  const perception::Recording rec = synthetic_recording(kCount / 100.0, false, &truth);

  platform::dds::HumanStateBox box;
  std::mutex mutex;
  std::vector<msg::HumanState> states;
  platform::dds::ReaderOptions options;
  options.history_depth = 64;
  options.on_sample = [&](const platform::dds::HumanStateSample& s) {
    std::lock_guard<std::mutex> lock(mutex);
    states.push_back(s.state);
  };
  platform::dds::HumanStateReader reader(box, options);

  Child stream({"--input", "dds", "--count", std::to_string(kCount), "--wait-readers", "1", "--wait-timeout", "20",
                "--loop-only"},
               log_path("estimates"));
  stream::SuitPublisher publisher(rec);
  ASSERT_TRUE(publisher.wait_for_readers(1, 20.0)) << stream.output();
  // The suit at 100 Hz, live.
  auto due = std::chrono::steady_clock::now();
  for (const auto& frame : rec.frames) {
    std::this_thread::sleep_until(due);
    due += 10ms;
    ASSERT_TRUE(publisher.publish(frame));
  }
  const int status = stream.wait(20.0);
  const std::string output = stream.output();
  ASSERT_EQ(status, 0) << output;
  std::printf("[ stream ] %s", output.c_str());
  EXPECT_NE(output.find("published 200 samples of 200 frames from dds (count reached): 0 incomplete"),
            std::string::npos)
      << output;

  // The same frames estimated here, by stamp.
  auto estimator = std::make_unique<perception::HumanEstimator<Human>>(rec, perception::HumanEstimatorSettings{}, "here");
  std::map<std::int64_t, std::pair<msg::HumanState, std::size_t>> expected;
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    perception::RecordingFrame f = rec.frames[i];
    msg::HumanState x;
    ASSERT_TRUE(estimator->step(f, x));
    expected[x.source_stamp_ns] = {x, i};
  }
  std::this_thread::sleep_for(200ms);
  std::lock_guard<std::mutex> lock(mutex);
  ASSERT_EQ(states.size(), static_cast<std::size_t>(kCount));
  double same_max = 0.0, truth_max = 0.0;
  for (std::size_t k = 0; k < states.size(); ++k) {
    const msg::HumanState& got = states[k];
    EXPECT_EQ(got.sequence_number, k + 1);
    const auto it = expected.find(got.source_stamp_ns);
    ASSERT_NE(it, expected.end()) << got.source_stamp_ns;
    const auto& [want, i] = it->second;
    EXPECT_EQ(got.flags, want.flags);
    for (int j = 0; j < Human::n_joints; ++j) {
      same_max = std::max(same_max, std::abs(got.s[j] - want.s[j]));
      if (rec.frames[i].t >= 0.5) truth_max = std::max(truth_max, std::abs(got.s[j] - truth[i].s[j]));
    }
  }
  std::printf("[ figures ] stream vs the estimator here: joints within %.3g rad; vs the true motion "
              "(from 0.5 s): max %.3f deg\n", same_max, truth_max * 180.0 / M_PI);
  // The same code on the same bits: equal up to rounding.
  EXPECT_LE(same_max, 1e-9);
  // And the estimator's accuracy with this noise (test_perception_ik: max 0.71 deg over 6 s).
  EXPECT_LE(truth_max, 2.0 * M_PI / 180.0);
}

TEST(SuitDds, StreamStopsWhenTheSuitFallsSilentOrOnSigterm) {
  const perception::Recording rec = synthetic_recording(0.3);
  {
    Child stream({"--input", "dds", "--idle-timeout", "0.5", "--wait-timeout", "20", "--loop-only"}, log_path("idle"));
    stream::SuitPublisher publisher(rec);
    ASSERT_TRUE(publisher.wait_for_readers(1, 20.0)) << stream.output();
    for (const auto& frame : rec.frames) {
      ASSERT_TRUE(publisher.publish(frame));
      std::this_thread::sleep_for(10ms);
    }
    const auto stopped = std::chrono::steady_clock::now();
    EXPECT_EQ(stream.wait(10.0), 0) << stream.output();
    const double waited = std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
    EXPECT_GE(waited, 0.5);  // not before the idle timeout (no upper bound asserted: not a real-time kernel)
    EXPECT_NE(stream.output().find("published 30 samples of 30 frames from dds (no suit data for the idle timeout)"),
              std::string::npos)
        << stream.output();
  }
  {
    Child stream({"--input", "dds", "--wait-timeout", "20", "--loop-only"}, log_path("sigterm"));
    stream::SuitPublisher publisher(rec);
    ASSERT_TRUE(publisher.wait_for_readers(1, 20.0)) << stream.output();
    for (const auto& frame : rec.frames) {
      ASSERT_TRUE(publisher.publish(frame));
      std::this_thread::sleep_for(10ms);
    }
    std::this_thread::sleep_for(100ms);
    kill(stream.pid, SIGTERM);
    EXPECT_EQ(stream.wait(10.0), 0) << stream.output();
    EXPECT_NE(stream.output().find("published 30 samples of 30 frames from dds (stopped by a signal)"),
              std::string::npos)
        << stream.output();
  }
}

struct ProcessRun {
  int status = -1;
  std::string output;
};

ProcessRun run_stream(const std::string& args) {
  ProcessRun r;
  const std::string cmd = std::string(ERGOLIFT_STREAM_EXE) + " " + args + " 2>&1";
  FILE* p = popen(cmd.c_str(), "r");
  char buf[512];
  while (p && fgets(buf, sizeof buf, p)) r.output += buf;
  const int st = p ? pclose(p) : -1;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return r;
}

TEST(SuitDdsCommandLine, ReportsBadArgumentsInOneLine) {
  ProcessRun r = run_stream("--input dds --idle-timeout soon");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --idle-timeout: 'soon' is not a positive number\n");
  r = run_stream("--input dds --idle-timeout");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --idle-timeout needs a value\n");
  r = run_stream("--input synthetic --idle-timeout 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --idle-timeout applies to --input dds only\n");
  r = run_stream("--input dds --noise");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --noise and --dropout apply to --input synthetic only\n");
  r = run_stream("--input dds --write-recording x.rec");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --write-recording does not apply to --input dds\n");
  r = run_stream("--input dds --duration 3");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --duration does not apply to --input dds (use --count or --idle-timeout)\n");
  r = run_stream("--input dds --count -1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --count: '-1' is not a whole number from 1 to 1000000000\n");
  // No suit: exit 1 after the wait, naming a topic it listened to.
  r = run_stream("--input dds --wait-timeout 0.3");
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(r.output, "ergolift stream: no suit data on rt/suit/head_imu/imu within 0.3 s\n");
  r = run_stream("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("--input FILE|mvnx:FILE|synthetic|dds"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("--idle-timeout S"), std::string::npos) << r.output;
}

}  // namespace
