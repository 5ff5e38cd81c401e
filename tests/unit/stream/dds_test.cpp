// The human-state stream between processes on loopback: ergolift-stream publishes a synthetic
// motion, the robot-side reader here receives every sample in order and the ROS 2 topics
// decode; out-of-range samples are rejected and counted; the command line reports bad
// input in one line and exits non-zero.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <dds/dds.h>
#include <gtest/gtest.h>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/perception/dynamical_ik.hpp"
#include "ergolift/perception/mvnx.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ros2_types.h"

namespace {

using namespace ergolift;
using namespace std::chrono_literals;

// This process's participants (the readers here, and the stream it spawns, which inherits
// the variable) on loopback, as every host program of the project.
const std::string kDdsConfig = msg::use_default_dds_config();
using platform::dds::HumanStateBox;
using platform::dds::HumanStateMonitor;
using platform::dds::HumanStateReader;
using platform::dds::HumanStateSample;
using platform::dds::HumanStateStatus;

std::int64_t now_ns() {
  timespec ts;
  clock_gettime(CLOCK_REALTIME, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1000000000 + ts.tv_nsec;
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

TEST(StreamDds, DeliversEverySampleInOrderBetweenProcesses) {
  HumanStateBox box;
  std::mutex mutex;
  std::vector<std::uint64_t> sequence;
  platform::dds::ReaderOptions options;
  options.on_sample = [&](const HumanStateSample& s) {
    std::lock_guard<std::mutex> lock(mutex);
    sequence.push_back(s.state.sequence_number);
  };
  HumanStateReader reader(box, options);

  // A ROS 2-style subscriber of the joint states, as `ros2 topic echo` would be.
  const dds_entity_t pp = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  ASSERT_GT(pp, 0);
  dds_qos_t* qos = msg::make_stream_qos(0.0, 8);
  const dds_entity_t topic =
      dds_create_topic(pp, &sensor_msgs_msg_dds__JointState__desc, msg::kJointStatesTopic, qos, nullptr);
  const dds_entity_t js_reader = dds_create_reader(pp, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(js_reader, 0);

  constexpr int kCount = 400;
  const ProcessRun r = run_stream("--input synthetic --rate 200 --count " + std::to_string(kCount) +
                           " --wait-readers 1 --wait-timeout 20 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  std::this_thread::sleep_for(200ms);

  {
    std::lock_guard<std::mutex> lock(mutex);
    std::string got;
    for (std::size_t i = 0; i < sequence.size() && i < 5; ++i) got += std::to_string(sequence[i]) + " ";
    ASSERT_EQ(sequence.size(), static_cast<std::size_t>(kCount)) << "first: " << got << " last: " << sequence.back();
    for (int i = 0; i < kCount; ++i) ASSERT_EQ(sequence[i], static_cast<std::uint64_t>(i + 1));
  }
  const auto stats = reader.statistics();
  EXPECT_EQ(stats.received, static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(stats.accepted, static_cast<std::uint64_t>(kCount));

  // The tick sees the last sample, no gaps, and that it is stale by now (200 ms > 50 ms).
  HumanStateMonitor monitor(box, 50'000'000);
  const auto& v = monitor.poll(now_ns());
  EXPECT_EQ(v.status, HumanStateStatus::stale);
  EXPECT_EQ(v.state.sequence_number, static_cast<std::uint64_t>(kCount));
  EXPECT_EQ(v.state.n_joints, 29u);
  EXPECT_GT(v.age_ns, 150'000'000);
  EXPECT_GE(v.transport_ns, 0);
  EXPECT_EQ(msg::check(v.state), msg::HumanStateCheck::ok);

  // The ROS 2 joint states arrived with the model's joint names.
  sensor_msgs_msg_dds__JointState_* js = nullptr;
  void* samples[1] = {nullptr};
  dds_sample_info_t info[1];
  const dds_return_t n = dds_take(js_reader, samples, info, 1, 1);
  ASSERT_GE(n, 1);
  js = static_cast<sensor_msgs_msg_dds__JointState_*>(samples[0]);
  EXPECT_EQ(js->name._length, 29u);
  EXPECT_STREQ(js->name._buffer[0], "lumbar_roll");
  EXPECT_EQ(js->position._length, 29u);
  EXPECT_STREQ(js->header.frame_id, "world");
  dds_return_loan(js_reader, samples, n);
  dds_delete(pp);
}

TEST(StreamDds, SlowPublisherMatchesTheDefaultReaderAndSilenceMissesDeadlines) {
  HumanStateBox box;
  HumanStateReader reader(box, {});  // requests a 0.25 s deadline; 20 Hz offers 0.2 s
  const ProcessRun r = run_stream("--input synthetic --rate 20 --count 10 --wait-readers 1 --wait-timeout 20 --quiet");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_EQ(reader.statistics().accepted, 10u);
  EXPECT_EQ(reader.statistics().deadline_missed, 0u);

  // A writer that stays but falls silent: the reader counts missed deadlines.
  const dds_entity_t pp = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  dds_qos_t* qos = msg::make_stream_qos(0.1, 1);
  const dds_entity_t topic =
      dds_create_topic(pp, &ergolift_msgs_msg_dds__HumanState__desc, msg::kHumanStateTopic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(pp, topic, qos, nullptr);
  dds_delete_qos(qos);
  for (int i = 0; i < 200 && reader.matched_writers() < 1; ++i) std::this_thread::sleep_for(10ms);
  msg::HumanState x;
  x.n_joints = 29;
  x.sequence_number = 1;
  ergolift_msgs_msg_dds__HumanState_ m;
  msg::to_dds(x, m);
  ASSERT_EQ(dds_write(writer, &m), DDS_RETCODE_OK);
  std::this_thread::sleep_for(700ms);
  EXPECT_GE(reader.statistics().deadline_missed, 1u);
  dds_delete(pp);
}

TEST(StreamDds, RejectsAndCountsOutOfRangeSamples) {
  HumanStateBox box;
  platform::dds::ReaderOptions options;
  options.use_listener = false;  // the reader's own waitset thread (the other test: the listener)
  HumanStateReader reader(box, options);
  const dds_entity_t pp = dds_create_participant(DDS_DOMAIN_DEFAULT, nullptr, nullptr);
  ASSERT_GT(pp, 0);
  dds_qos_t* qos = msg::make_stream_qos(0.04, 1);
  const dds_entity_t topic =
      dds_create_topic(pp, &ergolift_msgs_msg_dds__HumanState__desc, msg::kHumanStateTopic, qos, nullptr);
  const dds_entity_t writer = dds_create_writer(pp, topic, qos, nullptr);
  dds_delete_qos(qos);
  ASSERT_GT(writer, 0);
  for (int i = 0; i < 200 && reader.matched_writers() < 1; ++i) std::this_thread::sleep_for(10ms);
  ASSERT_EQ(reader.matched_writers(), 1);

  auto write = [&](const msg::HumanState& x) {
    ergolift_msgs_msg_dds__HumanState_ m;
    msg::to_dds(x, m);
    ASSERT_EQ(dds_write(writer, &m), DDS_RETCODE_OK);
    std::this_thread::sleep_for(20ms);  // one at a time through the keep-last-1 reader
  };
  msg::HumanState good;
  good.n_joints = 29;
  good.publish_stamp_ns = now_ns();
  good.sequence_number = 1;
  write(good);
  msg::HumanState bad = good;
  bad.sequence_number = 2;
  bad.s[3] = std::nan("");
  write(bad);
  bad = good;
  bad.sequence_number = 3;
  bad.quat_IB = {0.9, 0.0, 0.0, 0.0};
  write(bad);
  bad = good;
  bad.sequence_number = 4;
  bad.n_joints = 60;
  write(bad);
  bad = good;
  bad.sequence_number = 5;
  bad.s_dot[0] = 500.0;
  write(bad);
  good.sequence_number = 6;
  write(good);
  std::this_thread::sleep_for(100ms);

  const auto s = reader.statistics();
  EXPECT_EQ(s.received, 6u);
  EXPECT_EQ(s.accepted, 2u);
  EXPECT_EQ(s.rejected[static_cast<int>(msg::HumanStateCheck::not_finite)], 1u);
  EXPECT_EQ(s.rejected[static_cast<int>(msg::HumanStateCheck::quaternion_not_unit)], 1u);
  EXPECT_EQ(s.rejected[static_cast<int>(msg::HumanStateCheck::too_many_joints)], 1u);
  EXPECT_EQ(s.rejected[static_cast<int>(msg::HumanStateCheck::out_of_range)], 1u);
  // The tick only ever sees valid samples: the newest is the last good one.
  HumanStateMonitor monitor(box, 1'000'000'000);
  const auto& v = monitor.poll(now_ns());
  EXPECT_EQ(v.state.sequence_number, 6u);
  dds_delete(pp);
}

TEST(StreamCommandLine, ReportsBadInputInOneLine) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ergolift_stream_test";
  std::filesystem::create_directories(dir);
  const std::string missing = (dir / "missing.rec").string();
  ProcessRun r = run_stream("--input " + missing);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, missing + ": cannot open the recording\n");

  const std::string truncated = (dir / "truncated.rec").string();
  std::ofstream(truncated) << "ergolift-recording 1\nsensor pelvis_imu\ndata\n0 1 1 0 0 0 0 0 0 0 0 0 nan\n";
  r = run_stream("--input " + truncated);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, truncated + ":4: expected 15 fields (time, 1 sensors x 14, 0 shoes x 13), got 13\n");

  const std::string bad_mvnx = (dir / "bad.mvnx").string();
  std::ofstream(bad_mvnx) << "<mvnx><subject frameRate=\"60\"><segments><segment label=\"Pelvis\"/></segments>\n"
                             "<frames><frame time=\"0\" type=\"normal\"><orientation>1 0 0</orientation>"
                             "<position>0 0 1</position></frame></frames></subject></mvnx>\n";
  r = run_stream("--input mvnx:" + bad_mvnx);
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, bad_mvnx + ":2: <orientation> has 3 values, expected 4 (4 per segment)\n");

  const std::string unknown = (dir / "unknown.rec").string();
  std::ofstream(unknown) << "ergolift-recording 1\nsensor tail_imu\ndata\nend\n";
  r = run_stream("--input " + unknown);
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.output.find("sensor frame 'tail_imu' is not a frame of the model"), std::string::npos) << r.output;

  r = run_stream("--input synthetic --rate fast");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --rate: 'fast' is not a positive number\n");
  r = run_stream("--rate 10");
  EXPECT_EQ(r.status, 2);
  r = run_stream("--input " + missing + " --noise");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --noise and --dropout apply to --input synthetic only\n");
  r = run_stream("--input synthetic --dropout 1");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: --dropout: '1' is not START,DURATION\n");
  r = run_stream("--input synthetic --bogus");
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.output, "ergolift stream: unknown option '--bogus'\n");
}

TEST(StreamCommandLine, PublishesRecordingsAndMvnxFiles) {
  using Human = gen::paper::human::Model;
  using namespace perception;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "ergolift_stream_test";
  std::filesystem::create_directories(dir);
  std::vector<std::string> sensors;
  for (const auto& name : Human::frame_names)
    if (name.size() > 4 && name.substr(name.size() - 4) == "_imu") sensors.emplace_back(name);
  rbd::Configuration<Human> q0;
  SyntheticHuman<Human> human(SyntheticHuman<Human>::default_motion(4), q0, ergolift::rbd::frame_index<Human>("l_sole"));
  SyntheticSettings s;
  s.duration = 0.5;
  s.rate = 100.0;
  s.shoe_loaded = {true, false};
  Recording rec = human.record(sensors, {{"l_shoe", "l_shoe_front_ft", "l_shoe_rear_ft"},
                                         {"r_shoe", "r_shoe_front_ft", "r_shoe_rear_ft"}}, s);
  rec.frames[10].imus[0].q_IS.coeffs() *= 2.0;  // reported, skipped, the run goes on
  const std::string file = (dir / "walk.rec").string();
  write_recording(file, rec);
  ProcessRun r = run_stream("--input " + file + " --rate 1000 --loop-only");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("published 50 samples of 50 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("quaternion_not_unit: 1 (first: " + file + ":"), std::string::npos) << r.output;

  // A synthetic recording with noise and a drop-out, written by the command itself.
  const std::string written = (dir / "synthetic.rec").string();
  r = run_stream("--input synthetic --rate 100 --duration 1 --noise --seed 5 --dropout 0.5,0.1 --write-recording " + written);
  EXPECT_EQ(r.status, 0) << r.output;
  const Recording back = read_recording(written);
  ASSERT_EQ(back.frames.size(), 100u);
  EXPECT_FALSE(back.frames[52].imus[0].valid);
  EXPECT_TRUE(back.frames[62].imus[0].valid);

  // The same motion as an MVNX file with Xsens segment names.
  const std::vector<std::pair<std::string, std::string>> segments = {
      {"Pelvis", "pelvis_imu"}, {"T8", "upper_trunk_imu"}, {"RightUpperArm", "r_upper_arm_imu"},
      {"LeftUpperLeg", "l_thigh_imu"}};
  Mvnx m;
  m.frame_rate = s.rate;
  for (const auto& [label, frame] : segments) m.segments.push_back(label);
  for (std::size_t i = 0; i < rec.frames.size(); ++i) {
    MvnxFrame f;
    f.t = rec.frames[i].t;
    f.index = static_cast<int>(i);
    for (const auto& [label, frame] : segments) {
      const Eigen::Isometry3d X = human.frame_pose(f.t, ergolift::rbd::frame_index<Human>(frame));
      f.segment_orientation.emplace_back(X.linear());
      f.segment_position.push_back(X.translation());
    }
    m.frames.push_back(f);
  }
  const std::string mvnx = (dir / "walk.mvnx").string();
  write_mvnx(mvnx, m);
  r = run_stream("--input mvnx:" + mvnx + " --rate 1000 --loop-only");
  EXPECT_EQ(r.status, 0) << r.output;
  // Four segments leave the arms' and legs' rates to the IK: at two frames they leave the
  // plausible range, and those estimates, which the robot would refuse, are not sent.
  EXPECT_NE(r.output.find("published 48 samples of 50 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 estimated samples beyond the plausibility bounds"), std::string::npos) << r.output;

  // A recording paused for 10^6 s in the middle (a bad stamp): the pause is skipped, not slept
  // (the estimates just after it are implausible, and dropped: the estimator does not restart).
  Recording paused = rec;
  paused.frames[10].imus[0].q_IS = Eigen::Quaterniond::Identity();
  for (std::size_t i = 25; i < paused.frames.size(); ++i) paused.frames[i].t += 1e6;
  const std::string paused_file = (dir / "paused.rec").string();
  write_recording(paused_file, paused);
  const auto t0 = std::chrono::steady_clock::now();
  r = run_stream("--input " + paused_file + " --loop-only");
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 30.0);
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("of 50 frames"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 pauses over 1 s skipped"), std::string::npos) << r.output;

  // A shoe reading 10^6 N: a broken file or sensor, refused with its line before anything is sent.
  Recording heavy = rec;
  heavy.frames[10].imus[0].q_IS = Eigen::Quaterniond::Identity();
  heavy.frames[20].shoes[0].wrench_front(2) = 1e6;
  const std::string heavy_file = (dir / "heavy.rec").string();
  write_recording(heavy_file, heavy);
  r = run_stream("--input " + heavy_file + " --rate 1000 --loop-only");
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_NE(r.output.find(heavy_file + ":"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("shoe 'l_shoe' front wrench[2] = 1e+06 N beyond 10000"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_EQ(r.output.find("published"), std::string::npos) << r.output;
}

}  // namespace
