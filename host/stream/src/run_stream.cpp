#include "ergolift/stream/run_stream.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <signal.h>
#include <cerrno>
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
#include "ergolift/perception/suit_layout.hpp"
#include "ergolift/perception/synthetic.hpp"
#include "ergolift/stream/human_state_publisher.hpp"
#include "ergolift/stream/suit_subscriber.hpp"
#include "ergolift/stream/suit_topics.hpp"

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
  double idle_timeout = 2.0;
  bool idle_timeout_set = false;
  bool duration_set = false;
  bool quiet = false;
  bool ros_topics = true;
  bool noise = false;
  unsigned seed = 1;
  std::vector<perception::DropOut> dropouts;
  std::string write_recording;
  double max_gap = 1.0;  // s: a longer pause between a file's frames is skipped, not slept
};

constexpr long kMaxFrames = 360000;

double positive(const std::string& option, const std::string& value) {
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (end == value.c_str() || *end != '\0' || !std::isfinite(v) || v <= 0.0)
    throw InputError("ergolift stream: " + option + ": '" + value + "' is not a positive number");
  return v;
}

// A whole number from 1 to `max`: "0.5" or "1e20" is no count and no seed.
long whole(const std::string& option, const std::string& value, long max) {
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(value.c_str(), &end, 10);
  if (end == value.c_str() || *end != '\0' || errno == ERANGE || v < 1 || v > max)
    throw InputError("ergolift stream: " + option + ": '" + value + "' is not a whole number from 1 to " +
                     std::to_string(max));
  return static_cast<long>(v);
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
    else if (o == "--count") a.count = whole(o, value(), 1000000000L);
    else if (o == "--duration") {
      a.duration = positive(o, value());
      a.duration_set = true;
    }
    else if (o == "--idle-timeout") {
      a.idle_timeout = positive(o, value());
      a.idle_timeout_set = true;
    }
    else if (o == "--wait-readers") a.wait_readers = static_cast<int>(whole(o, value(), 1000));
    else if (o == "--wait-timeout") a.wait_timeout = positive(o, value());
    else if (o == "--quiet") a.quiet = true;
    else if (o == "--loop-only") a.ros_topics = false;
    else if (o == "--noise") a.noise = true;
    else if (o == "--seed") a.seed = static_cast<unsigned>(whole(o, value(), 4294967295L));
    else if (o == "--dropout") {
      const std::string v = value();
      const auto comma = v.find(',');
      if (comma == std::string::npos) throw InputError("ergolift stream: --dropout: '" + v + "' is not START,DURATION");
      a.dropouts.push_back({positive(o + " start", v.substr(0, comma)), positive(o + " duration", v.substr(comma + 1)), -1});
    }
    else if (o == "--max-gap") a.max_gap = positive(o, value());
    else if (o == "--write-recording") a.write_recording = value();
    else throw InputError("ergolift stream: unknown option '" + o + "'");
  }
  if (a.input.empty()) throw InputError("ergolift stream: --input FILE|mvnx:FILE|synthetic|dds is required");
  // The synthetic person is made whole before streaming: its length bounds the memory.
  const double rate = a.rate > 0.0 ? a.rate : 100.0;
  if (a.input == "synthetic" && (a.count > 0 ? a.count : a.duration * rate) > kMaxFrames)
    throw InputError("ergolift stream: --input synthetic: " + std::to_string(a.count > 0 ? a.count : a.duration * rate) +
                     " frames is beyond " + std::to_string(kMaxFrames) + " (one hour at 100 Hz)");
  if ((a.noise || !a.dropouts.empty()) && a.input != "synthetic")
    throw InputError("ergolift stream: --noise and --dropout apply to --input synthetic only");
  if (a.input == "dds") {
    if (!a.write_recording.empty()) throw InputError("ergolift stream: --write-recording does not apply to --input dds");
    if (a.duration_set) throw InputError("ergolift stream: --duration does not apply to --input dds (use --count or --idle-timeout)");
  } else if (a.idle_timeout_set) {
    throw InputError("ergolift stream: --idle-timeout applies to --input dds only");
  }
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
    const std::vector<std::string> sensors = perception::imu_frames<Human>();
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
    return human.record(sensors, perception::default_shoe_channels(), s);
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

PublisherOptions publisher_options(const Arguments& a, double period_s) {
  PublisherOptions options;
  options.period_s = period_s;
  options.ros_topics = a.ros_topics;
  for (const auto& n : Human::joint_names) options.joint_names.emplace_back(n);
  return options;
}

bool wait_for_state_readers(const Arguments& a, HumanStatePublisher& publisher) {
  if (a.wait_readers > 0 && !publisher.wait_for_readers(a.wait_readers, a.wait_timeout)) {
    std::fprintf(stderr, "ergolift stream: no reader of %s within %.1f s\n", msg::kHumanStateTopic, a.wait_timeout);
    return false;
  }
  return true;
}

// Latencies in 1 us bins up to 100 ms (and one bin beyond): percentiles of a run of any
// length in fixed memory.
class LatencyHistogram {
 public:
  void add(std::int64_t ns) {
    const std::int64_t us = std::max<std::int64_t>(0, ns / 1000);
    ++bins_[static_cast<std::size_t>(std::min<std::int64_t>(us, kBins - 1))];
    ++n_;
    max_us_ = std::max(max_us_, static_cast<double>(ns) / 1e3);
  }
  [[nodiscard]] std::uint64_t count() const noexcept { return n_; }
  [[nodiscard]] double max_us() const noexcept { return max_us_; }
  // Upper edge of the bin holding the p-quantile (us).
  [[nodiscard]] double quantile_us(double p) const {
    const auto rank = static_cast<std::uint64_t>(std::ceil(p * static_cast<double>(n_)));
    std::uint64_t seen = 0;
    for (std::size_t b = 0; b < bins_.size(); ++b)
      if ((seen += bins_[b]) >= std::max<std::uint64_t>(rank, 1)) return static_cast<double>(b + 1);
    return max_us_;
  }

 private:
  static constexpr std::int64_t kBins = 100001;
  std::vector<std::uint64_t> bins_ = std::vector<std::uint64_t>(kBins, 0);
  std::uint64_t n_ = 0;
  double max_us_ = 0.0;
};

volatile sig_atomic_t g_stop = 0;
extern "C" void request_stop(int) { g_stop = 1; }

// SIGINT and SIGTERM end a live run normally (the summary is printed, exit 0) while it runs.
class StopOnSignals {
 public:
  StopOnSignals() {
    g_stop = 0;
    struct sigaction sa {};
    sa.sa_handler = request_stop;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~StopOnSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  StopOnSignals(const StopOnSignals&) = delete;
  StopOnSignals& operator=(const StopOnSignals&) = delete;

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// --input dds: the suit's and the shoes' samples as they arrive (suit_subscriber.hpp), each
// frame estimated and published as soon as it is complete.
int run_dds(const Arguments& a) {
  perception::Recording header;
  header.sensor_frames = perception::imu_frames<Human>();
  header.shoes = perception::default_shoe_channels();
  const std::string source = "dds";
  auto estimator = std::make_unique<perception::HumanEstimator<Human>>(header, perception::HumanEstimatorSettings{}, source);
  const double period_s = 1.0 / (a.rate > 0.0 ? a.rate : 100.0);
  HumanStatePublisher publisher(publisher_options(a, period_s));
  StopOnSignals signals;
  if (!wait_for_state_readers(a, publisher)) return 1;
  SuitSubscriberOptions so;
  so.period_s = period_s;
  SuitSubscriber suit(header.sensor_frames, header.shoes, so);

  using clock = std::chrono::steady_clock;
  const auto seconds_since = [](clock::time_point t) { return std::chrono::duration<double>(clock::now() - t).count(); };
  const auto start = clock::now();
  auto last_frame = start;
  bool started = false, stamps_realtime = false;
  const char* stop_reason = "stopped";
  msg::HumanState state;
  std::uint64_t sequence = 0, frames = 0, write_failures = 0, skipped = 0, restarts = 0, implausible = 0;
  LatencyHistogram from_write, from_stamp;
  AssembledFrame f;
  for (;;) {
    if (g_stop) {
      stop_reason = "stopped by a signal";
      break;
    }
    if (a.count > 0 && static_cast<long>(sequence) >= a.count) {
      stop_reason = "count reached";
      break;
    }
    // Short waits, so that a signal is seen within 50 ms; a frame wakes the wait at once.
    if (!suit.next(f, 0.05)) {
      if (!started && seconds_since(start) > a.wait_timeout) {
        std::fprintf(stderr, "ergolift stream: no suit data on %s within %.1f s\n",
                     suit_imu_topic(header.sensor_frames.front()).c_str(), a.wait_timeout);
        return 1;
      }
      if (started && seconds_since(last_frame) > a.idle_timeout) {
        stop_reason = "no suit data for the idle timeout";
        break;
      }
      continue;
    }
    if (!started) stamps_realtime = std::abs(f.stamp_ns - realtime_ns()) < 60'000'000'000LL;
    started = true;
    last_frame = clock::now();
    ++frames;
    if (f.new_run) {
      // The publisher's time started again: a new person to estimate from a standing start.
      estimator = std::make_unique<perception::HumanEstimator<Human>>(header, perception::HumanEstimatorSettings{}, source);
      ++restarts;
    }
    if (!estimator->step(f.frame, state)) {
      ++skipped;
      continue;
    }
    if (msg::check(state) != msg::HumanStateCheck::ok) {
      ++implausible;
      continue;
    }
    state.sequence_number = ++sequence;
    if (!publisher.publish(state)) ++write_failures;
    from_write.add(state.publish_stamp_ns - f.last_write_ns);
    if (stamps_realtime) from_stamp.add(state.publish_stamp_ns - f.stamp_ns);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  if (!a.quiet) {
    const SuitSubscriberStatistics st = suit.statistics();
    std::fprintf(stderr, "ergolift stream: published %llu samples of %llu frames from %s (%s): %llu incomplete, "
                 "%llu skipped, %llu late samples",
                 static_cast<unsigned long long>(sequence), static_cast<unsigned long long>(frames), source.c_str(),
                 stop_reason, static_cast<unsigned long long>(st.frames.incomplete),
                 static_cast<unsigned long long>(skipped), static_cast<unsigned long long>(st.frames.late));
    if (st.no_orientation) std::fprintf(stderr, ", %llu IMU samples without orientation", static_cast<unsigned long long>(st.no_orientation));
    if (restarts) std::fprintf(stderr, ", %llu publisher restarts", static_cast<unsigned long long>(restarts));
    if (write_failures) std::fprintf(stderr, ", %llu writes failed", static_cast<unsigned long long>(write_failures));
    if (implausible) std::fprintf(stderr, ", %llu implausible samples not sent", static_cast<unsigned long long>(implausible));
    std::fprintf(stderr, "\n");
    const auto print = [](const char* what, const LatencyHistogram& h) {
      if (h.count() == 0) return;
      std::fprintf(stderr, "ergolift stream: %s: median %.0f us, p99 %.0f us, max %.0f us\n", what, h.quantile_us(0.5),
                   h.quantile_us(0.99), h.max_us());
    };
    print("latency from the suit's last write of a frame to its state's publication", from_write);
    print("latency from the suit's stamp to the state's publication", from_stamp);
    const auto& d = estimator->diagnostics();
    if (d.total() > 0) std::fprintf(stderr, "%s", d.summary().c_str());
  }
  return write_failures || implausible ? 1 : 0;
}

// The shoes' readings within what a force-torque shoe under a person can measure (the bounds
// every published sample must meet, msg/human_state.hpp): a reading of 10^6 N is a broken
// file or sensor, refused with its line before anything is sent.
void check_shoe_readings(const perception::Recording& rec, const std::string& source) {
  const msg::HumanStateBounds bounds;
  for (const auto& f : rec.frames)
    for (std::size_t k = 0; k < f.shoes.size(); ++k) {
      if (!f.shoes[k].valid) continue;
      for (const auto* w : {&f.shoes[k].wrench_front, &f.shoes[k].wrench_rear})
        for (int i = 0; i < 6; ++i)
          if (!(std::abs((*w)(i)) <= (i < 3 ? bounds.max_force : bounds.max_torque))) {
            char value[64];
            std::snprintf(value, sizeof value, "%g %s beyond %g", (*w)(i), i < 3 ? "N" : "N m",
                          i < 3 ? bounds.max_force : bounds.max_torque);
            throw InputError("ergolift stream: " + source + ":" + std::to_string(f.source_line) + ": shoe '" +
                             (k < rec.shoes.size() ? rec.shoes[k].name : std::to_string(k)) + "' " +
                             (w == &f.shoes[k].wrench_front ? "front" : "rear") + " wrench[" + std::to_string(i) +
                             "] = " + value);
          }
    }
}

// The recording's frame period: the median of its frame intervals, which one pause does
// not move (their mean would: one pause of 10^6 s makes it hours); `fallback` for fewer
// than two frames.
double median_interval(const perception::Recording& rec, double fallback) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < rec.frames.size(); ++i)
    if (rec.frames[i].t > rec.frames[i - 1].t) dt.push_back(rec.frames[i].t - rec.frames[i - 1].t);
  if (dt.empty()) return fallback;
  std::nth_element(dt.begin(), dt.begin() + dt.size() / 2, dt.end());
  return dt[dt.size() / 2];
}

int run(const Arguments& a) {
  if (a.input == "dds") return run_dds(a);
  perception::Recording rec = load(a);
  const std::string source = a.input;
  check_shoe_readings(rec, source);
  if (!a.write_recording.empty()) {
    perception::write_recording(a.write_recording, rec);
    if (!a.quiet) std::fprintf(stderr, "ergolift stream: wrote %zu frames to %s\n", rec.frames.size(), a.write_recording.c_str());
    return 0;
  }
  auto estimator = std::make_unique<perception::HumanEstimator<Human>>(rec, perception::HumanEstimatorSettings{}, source);

  const double period_s = a.rate > 0.0 ? 1.0 / a.rate : median_interval(rec, 0.01);
  HumanStatePublisher publisher(publisher_options(a, period_s));
  if (!wait_for_state_readers(a, publisher)) return 1;

  using clock = std::chrono::steady_clock;
  const auto start = clock::now();
  msg::HumanState state;
  std::uint64_t sequence = 0, write_failures = 0, gaps = 0, implausible = 0;
  double t0 = rec.frames.empty() ? 0.0 : rec.frames.front().t;
  double previous_t = t0;
  for (auto& frame : rec.frames) {
    if (a.count > 0 && static_cast<long>(sequence) >= a.count) break;
    // A pause in the file longer than --max-gap (a recording stopped and resumed, a bad
    // stamp) is skipped: the stream goes on one period later instead of sleeping through it.
    if (frame.t - previous_t > a.max_gap) {
      t0 += frame.t - previous_t - period_s;
      ++gaps;
    }
    previous_t = frame.t;
    // The frame arrives at its time (or at the rate's next slot) and is estimated and sent at
    // once, as a live suit's frame would be: the state leaves as fresh as it can, and the
    // estimate's compute does not run beside the readers just after a write.
    const double due = a.rate > 0.0 ? static_cast<double>(sequence) / a.rate : frame.t - t0;
    std::this_thread::sleep_until(start + std::chrono::duration_cast<clock::duration>(std::chrono::duration<double>(due)));
    if (!estimator->step(frame, state)) continue;
    // The robot refuses an implausible sample (a 10^6 N shoe force); it is not sent at all.
    if (msg::check(state) != msg::HumanStateCheck::ok) {
      ++implausible;
      continue;
    }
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
    if (gaps) std::fprintf(stderr, ", %llu pauses over %g s skipped", static_cast<unsigned long long>(gaps), a.max_gap);
    std::fprintf(stderr, "\n");
    if (d.total() > 0) std::fprintf(stderr, "%s", d.summary().c_str());
  }
  if (implausible)
    std::fprintf(stderr, "ergolift stream: %s: %llu estimated samples beyond the plausibility bounds (msg/human_state.hpp) not sent\n",
                 source.c_str(), static_cast<unsigned long long>(implausible));
  return write_failures ? 1 : 0;
}

}  // namespace

int run_stream(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "-h") == 0 || std::strcmp(argv[i], "--help") == 0) {
      std::printf(
          "usage: ergolift stream --input FILE|mvnx:FILE|synthetic|dds [--rate HZ] [--count N] "
          "[--duration S] [--noise] [--seed N] [--dropout START,DURATION] [--write-recording FILE] "
          "[--wait-readers N] [--wait-timeout S] [--idle-timeout S] [--max-gap S] [--loop-only] [--quiet]\n"
          "  --max-gap: a pause between a file's frames longer than this (default 1 s) is skipped\n"
          "  --input dds: the suit's sensor_msgs/Imu on rt/suit/<sensor_frame>/imu and the shoes'\n"
          "  geometry_msgs/WrenchStamped on rt/shoes/<ft_frame>/wrench, live (--rate: the suit's rate,\n"
          "  default 100 Hz; --wait-timeout: for the first sample; --idle-timeout: stop after this\n"
          "  long without data, default 2 s)\n");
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
