#include "ergolift/stream/run_stream.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "ergolift/gen/paper/human/model.hpp"
#include "ergolift/msg/human_state_dds.hpp"
#include "ergolift/perception/human_estimator.hpp"
#include "ergolift/input_error.hpp"
#include "ergolift/perception/mvnx.hpp"
#include "ergolift/perception/recording.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ergolift/stream/human_state_publisher.hpp"

namespace ergolift::stream {
namespace {

using Human = gen::paper::human::Model;
using ergolift::InputError;

struct Arguments {
  std::string input;
  double rate = 0.0;
  long count = -1;
  double duration = 10.0;
  int wait_readers = 0;
  double wait_timeout = 10.0;
  bool quiet = false;
  bool ros_topics = true;
  bool noise = false;
  unsigned seed = 1;
  std::vector<perception::DropOut> dropouts;
  std::string write_recording;
};

double positive(const std::string& option, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
    throw InputError("ergolift stream: " + option + ": '" + value + "' is not a positive number");
  return v;
}

Arguments parse(int argc, char** argv) {
  Arguments a;
  for (int i = 1; i < argc; ++i) {
    const std::string o = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError("ergolift stream: " + o + " needs a value");
      return argv[++i];
    };
    if (o == "--input") a.input = value();
    else if (o == "--rate") a.rate = positive(o, value());
    else if (o == "--count") a.count = static_cast<long>(positive(o, value()));
    else if (o == "--duration") a.duration = positive(o, value());
    else if (o == "--wait-readers") a.wait_readers = static_cast<int>(positive(o, value()));
    else if (o == "--wait-timeout") a.wait_timeout = positive(o, value());
    else if (o == "--quiet") a.quiet = true;
    else if (o == "--loop-only") a.ros_topics = false;
    else if (o == "--noise") a.noise = true;
    else if (o == "--seed") a.seed = static_cast<unsigned>(positive(o, value()));
    else if (o == "--dropout") {
      const std::string v = value();
      const auto comma = v.find(',');
      if (comma == std::string::npos) throw InputError("ergolift stream: --dropout: '" + v + "' is not START,DURATION");
      a.dropouts.push_back({positive(o + " start", v.substr(0, comma)), positive(o + " duration", v.substr(comma + 1)), -1});
    }
    else if (o == "--write-recording") a.write_recording = value();
    else throw InputError("ergolift stream: unknown option '" + o + "'");
  }
  if (a.input.empty()) throw InputError("ergolift stream: --input FILE|mvnx:FILE|synthetic is required");
  return a;
}

// Xsens MVN segments and the paper human's sensor frames.
const std::vector<std::pair<std::string, std::string>> kMvnSegments = {
    {"Pelvis", "pelvis_imu"}, {"L3", "middle_trunk_imu"}, {"T8", "upper_trunk_imu"},
    {"Head", "head_imu"}, {"LeftUpperArm", "l_upper_arm_imu"}, {"LeftForeArm", "l_forearm_imu"},
    {"LeftHand", "l_hand_imu"}, {"RightUpperArm", "r_upper_arm_imu"},
    {"RightForeArm", "r_forearm_imu"}, {"RightHand", "r_hand_imu"},
    {"LeftUpperLeg", "l_thigh_imu"}, {"LeftLowerLeg", "l_shank_imu"}, {"LeftFoot", "l_foot_imu"},
    {"RightUpperLeg", "r_thigh_imu"}, {"RightLowerLeg", "r_shank_imu"}, {"RightFoot", "r_foot_imu"}};

perception::Recording load(const Arguments& a) {
  if (a.input == "synthetic") {
    std::vector<std::string> sensors;
    for (const auto& name : Human::frame_names)
      if (name.size() > 4 && name.substr(name.size() - 4) == "_imu") sensors.emplace_back(name);
    rbd::Configuration<Human> q0;
    q0.p_IB = {0.0, 0.0, 1.0};
    perception::SyntheticHuman<Human> human(perception::SyntheticHuman<Human>::default_motion(1), q0,
                                            rbd::frame_index<Human>("l_sole"));
    perception::SyntheticSettings s;
    s.rate = a.rate > 0.0 ? a.rate : 100.0;
    s.duration = a.count > 0 ? a.count / s.rate : a.duration;
    s.shoe_loaded = {true, false};
    if (a.noise) {
      s.noise.orientation_sigma = 0.5 * M_PI / 180.0;
      s.noise.gyro_sigma = 0.02;
      s.noise.gyro_bias_sigma = 0.01;
      s.noise.acc_sigma = 0.05;
      s.noise.wrench_sigma = 2.0;
    }
    s.noise.seed = a.seed;
    s.dropouts = a.dropouts;
    return human.record(sensors, {{"l_shoe", "l_shoe_front_ft", "l_shoe_rear_ft"},
                                  {"r_shoe", "r_shoe_front_ft", "r_shoe_rear_ft"}}, s);
  }
  if (a.input.rfind("mvnx:", 0) == 0) {
    const std::string path = a.input.substr(5);
    const perception::Mvnx m = perception::read_mvnx(path);
    std::vector<std::pair<std::string, std::string>> mapping;
    for (const auto& seg : kMvnSegments)
      for (const auto& label : m.segments)
        if (label == seg.first) mapping.push_back(seg);
    if (mapping.empty() || mapping.front().first != "Pelvis")
      throw InputError(path + ": the file has no Pelvis segment");
    return perception::to_recording(m, mapping, false, path);
  }
  return perception::read_recording(a.input);
}

int run(const Arguments& a) {
  if ((a.noise || !a.dropouts.empty()) && a.input != "synthetic")
    throw InputError("ergolift stream: --noise and --dropout apply to --input synthetic only");
  perception::Recording rec = load(a);
  const std::string source = a.input;
  if (!a.write_recording.empty()) {
    perception::write_recording(a.write_recording, rec);
    if (!a.quiet) std::fprintf(stderr, "ergolift stream: wrote %zu frames to %s\n", rec.frames.size(), a.write_recording.c_str());
    return 0;
  }
  auto estimator = std::make_unique<perception::HumanEstimator<Human>>(rec, perception::HumanEstimatorSettings{}, source);

  PublisherOptions options;
  options.period_s = a.rate > 0.0 ? 1.0 / a.rate
                     : rec.frames.size() > 1 ? (rec.frames.back().t - rec.frames.front().t) / (rec.frames.size() - 1)
                                             : 0.01;
  options.ros_topics = a.ros_topics;
  for (const auto& n : Human::joint_names) options.joint_names.emplace_back(n);
  HumanStatePublisher publisher(options);
  if (a.wait_readers > 0 && !publisher.wait_for_readers(a.wait_readers, a.wait_timeout)) {
    std::fprintf(stderr, "ergolift stream: no reader of %s within %.1f s\n", msg::kHumanStateTopic, a.wait_timeout);
    return 1;
  }

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  msg::HumanState state;
  std::uint64_t sequence = 0, write_failures = 0;
  double t0 = rec.frames.empty() ? 0.0 : rec.frames.front().t;
  for (auto& frame : rec.frames) {
    if (a.count > 0 && static_cast<long>(sequence) >= a.count) break;
    // The frame arrives at its time (or at the rate's next slot) and is estimated and sent at
    // once, as a live suit's frame would be: the state leaves as fresh as it can, and the
    // estimate's compute does not run beside the readers just after a write.
    const double due = a.rate > 0.0 ? static_cast<double>(sequence) / a.rate : frame.t - t0;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(due)));
    if (!estimator->step(frame, state)) continue;
    state.sequence_number = ++sequence;
    if (!publisher.publish(state)) ++write_failures;
  }
  // Best effort: give the last samples time to leave before the participant goes away.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const auto& d = estimator->diagnostics();
  if (!a.quiet) {
    std::fprintf(stderr, "ergolift stream: published %llu samples of %zu frames from %s",
                 static_cast<unsigned long long>(sequence), rec.frames.size(), source.c_str());
    if (write_failures) std::fprintf(stderr, ", %llu writes failed", static_cast<unsigned long long>(write_failures));
    std::fprintf(stderr, "\n");
    if (d.total() > 0) std::fprintf(stderr, "%s", d.summary().c_str());
  }
  return write_failures ? 1 : 0;
}

}  // namespace

int run_stream(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0) {
      std::printf(
          "usage: ergolift stream --input FILE|mvnx:FILE|synthetic [--rate HZ] [--count N] "
          "[--duration S] [--noise] [--seed N] [--dropout START,DURATION] [--write-recording FILE] "
          "[--wait-readers N] [--wait-timeout S] [--loop-only] [--quiet]\n");
      return 0;
    }
  try {
    return run(parse(argc, argv));
  } catch (const ergolift::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ergolift stream: %s\n", e.what());
    return 1;
  }
}

}  // namespace ergolift::stream
