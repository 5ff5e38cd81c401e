// End-to-end latency of the human-state stream on loopback: ergolift-stream (another
// process) publishes at --rate, the robot-side reader here takes each sample and stores it
// in the seqlock; the figure is the store time minus the publish stamp (both CLOCK_REALTIME),
// i.e. publisher write to tick hand-off. Beside it, ddsperf ping-pong with a payload of the
// same size on the same loopback configuration; its one-way figure is half the round trip.
//
//   bench_dds_latency [--json] [--count N] [--rate HZ] [--no-ddsperf] [--loop-only] [--waitset]
//     --loop-only  the publisher writes only the loop topic (no ROS 2 topics)
//     --waitset    the reader takes samples on its own thread instead of Cyclone's listener
//
// Figures: the stream's median, p99 and max over the whole run, and, to compare with ddsperf
// (which reports percentiles per one-second window), the median over one-second windows of
// each window's median and p99; the ratios use the latter. Compare only within one run: this
// machine is shared and noisy.
#include <sys/wait.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "ergolift/msg/dds_config.hpp"
#include "ergolift/platform/dds/human_state_reader.hpp"
#include "human_state.h"

namespace {

using namespace ergolift;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t i = std::min(v.size() - 1, static_cast<std::size_t>(p * (v.size() - 1) + 0.5));
  return v[i];
}

// Values after `key` (e.g. "50%") on every ddsperf statistics line, in microseconds.
std::vector<double> column(const std::string& text, const std::string& key) {
  std::vector<double> out;
  std::size_t pos = 0;
  while ((pos = text.find(" " + key + " ", pos)) != std::string::npos) {
    pos += key.size() + 2;
    char* end = nullptr;
    const double v = std::strtod(text.c_str() + pos, &end);
    if (end && std::string(end, end + 2) == "us") out.push_back(v);
    else if (end && std::string(end, end + 2) == "ms") out.push_back(1e3 * v);
    else if (end && std::string(end, end + 2) == "ns") out.push_back(1e-3 * v);
  }
  return out;
}

std::string run(const std::string& cmd) {
  std::string out;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return out;
  char buf[512];
  while (fgets(buf, sizeof buf, p)) out += buf;
  pclose(p);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false, with_ddsperf = true, loop_only = false, waitset = false;
  int count = 5000;
  double rate = 1000.0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--json") json = true;
    else if (a == "--no-ddsperf") with_ddsperf = false;
    else if (a == "--loop-only") loop_only = true;
    else if (a == "--waitset") waitset = true;
    else if (a == "--count" && i + 1 < argc) count = std::atoi(argv[++i]);
    else if (a == "--rate" && i + 1 < argc) rate = std::atof(argv[++i]);
    else {
      std::fprintf(stderr, "bench_dds_latency: unknown argument '%s'\n", a.c_str());
      return 2;
    }
  }
  const std::string config = msg::use_default_dds_config();

  // Publisher to hand-off.
  std::vector<double> handoff_us;
  handoff_us.reserve(static_cast<std::size_t>(count));
  std::mutex mutex;
  std::uint64_t last_seq = 0, out_of_order = 0;
  platform::dds::HumanStateBox box;
  platform::dds::ReaderOptions options;
  options.use_listener = !waitset;
  options.on_sample = [&](const platform::dds::HumanStateSample& s) {
    std::lock_guard<std::mutex> lock(mutex);
    handoff_us.push_back(1e-3 * static_cast<double>(s.receive_stamp_ns - s.state.publish_stamp_ns));
    if (s.state.sequence_number != last_seq + 1) ++out_of_order;
    last_seq = s.state.sequence_number;
  };
  std::size_t received = 0;
  {
    platform::dds::HumanStateReader reader(box, options);
    const std::string cmd = std::string(ERGOLIFT_STREAM_EXE) + " --input synthetic --rate " + std::to_string(rate) +
                            " --count " + std::to_string(count) + " --wait-readers 1 --wait-timeout 20 --quiet" +
                            (loop_only ? " --loop-only" : "") + " 2>&1";
    const std::string out = run(cmd);
    if (!out.empty()) std::fprintf(stderr, "%s", out.c_str());
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    std::lock_guard<std::mutex> lock(mutex);
    received = handoff_us.size();
  }

  // ddsperf ping-pong, best effort, same payload size, same configuration.
  std::vector<double> rtt50, rtt99;
  const std::size_t payload = sizeof(ergolift_msgs_msg_dds__HumanState_);
  if (with_ddsperf) {
    const int seconds = std::max(3, static_cast<int>(count / rate));
    std::thread pong([&] { run("ddsperf -u -D " + std::to_string(seconds + 2) + " pong >/dev/null 2>&1"); });
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const std::string out = run("ddsperf -u -D " + std::to_string(seconds) + " ping " +
                                std::to_string(static_cast<int>(rate)) + "Hz size " + std::to_string(payload) + " 2>&1");
    pong.join();
    rtt50 = column(out, "50%");
    rtt99 = column(out, "99%");
  }
  const double h50 = percentile(handoff_us, 0.5), h99 = percentile(handoff_us, 0.99),
               hmax = percentile(handoff_us, 1.0);
  const double d50 = percentile(rtt50, 0.5) / 2.0, d99 = percentile(rtt99, 0.5) / 2.0;
  // The stream's figures the way ddsperf reports them: per one-second window, then the median.
  std::vector<double> w50, w99;
  const std::size_t window = std::max<std::size_t>(1, static_cast<std::size_t>(rate));
  for (std::size_t i = 0; i + window <= handoff_us.size(); i += window) {
    const std::vector<double> w(handoff_us.begin() + static_cast<long>(i), handoff_us.begin() + static_cast<long>(i + window));
    w50.push_back(percentile(w, 0.5));
    w99.push_back(percentile(w, 0.99));
  }
  const double s50 = percentile(w50, 0.5), s99 = percentile(w99, 0.5);
  if (json) {
    std::printf("{\n  \"config\": \"%s\",\n  \"ros_topics\": %s,\n  \"reader\": \"%s\",\n"
                "  \"rate_hz\": %.1f,\n  \"payload_bytes\": %zu,\n"
                "  \"handoff_latency_us\": {\"median\": %.2f, \"p99\": %.2f, \"max\": %.2f, \"samples\": %zu, "
                "\"sent\": %d, \"out_of_order_or_gaps\": %llu},\n"
                "  \"handoff_latency_per_second_us\": {\"median\": %.2f, \"p99\": %.2f, \"seconds\": %zu},\n"
                "  \"ddsperf_one_way_us\": {\"median\": %.2f, \"p99\": %.2f, \"seconds\": %zu},\n"
                "  \"ratio_median\": %.2f,\n  \"ratio_p99\": %.2f\n}\n",
                config.c_str(), loop_only ? "false" : "true", waitset ? "waitset" : "listener", rate, payload, h50, h99, hmax, received, count,
                static_cast<unsigned long long>(out_of_order), s50, s99, w50.size(), d50, d99, rtt50.size(),
                d50 > 0 ? s50 / d50 : 0.0, d99 > 0 ? s99 / d99 : 0.0);
  } else {
    std::printf("human-state stream, %d samples at %.0f Hz, %zu-byte payload, %s, reader %s, %s\n", count, rate,
                payload, loop_only ? "loop topic only" : "loop and ROS 2 topics", waitset ? "waitset thread" : "listener",
                config.c_str());
    std::printf("  publisher -> tick hand-off: median %.1f us, p99 %.1f us, max %.1f us (%zu received, %llu gaps)\n",
                h50, h99, hmax, received, static_cast<unsigned long long>(out_of_order));
    std::printf("  the same per one-second window (median of the windows): median %.1f us, p99 %.1f us (%zu windows)\n",
                s50, s99, w50.size());
    if (with_ddsperf)
      std::printf("  ddsperf ping-pong one-way (RTT/2), same statistic: median %.1f us, p99 %.1f us (%zu windows)\n"
                  "  ratio stream/ddsperf (per-window medians): median %.2f, p99 %.2f (goal: <= 2)\n",
                  d50, d99, rtt50.size(), d50 > 0 ? s50 / d50 : 0.0, d99 > 0 ? s99 / d99 : 0.0);
  }
  return 0;
}
