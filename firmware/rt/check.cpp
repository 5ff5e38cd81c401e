// `ergolift-rt check`: whether this computer can run the loop, before anything moves. One
// line per item, PASS / WARN / FAIL, and exit 1 when any item fails:
//   kernel      a real-time kernel (PREEMPT_RT) or not
//   memlock     mlockall permitted (RLIMIT_MEMLOCK, CAP_IPC_LOCK)
//   sched_fifo  SCHED_FIFO at the loop's priority permitted (RLIMIT_RTPRIO, CAP_SYS_NICE)
//   cpu         the loop's CPU in the process's affinity mask (when --cpu is given)
//   can <if>    each bus of the compiled-in drives table: present, a CAN device, up, CAN FD
//               or classic as the table says (MTU 72 or 16), and its bit rates
//   clock       CLOCK_MONOTONIC's resolution
//   wake-up     the lateness of absolute wake-ups one period apart over --seconds, on the
//               loop's scheduler and CPU
//   tick        the controller's tick time (--ticks of the standing scene) against the period
#include "check.hpp"

// glibc's net/if.h before the kernel's headers: in that order linux/if.h defers to it.
#include <net/if.h>
#include <linux/can/netlink.h>
#include <linux/if_arp.h>
#include <linux/netlink.h>
#include <linux/rtnetlink.h>
#include <sched.h>
#include <sys/ioctl.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/socket.h>
#include <sys/utsname.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include ERGOLIFT_RT_DRIVES_HEADER
#include "bench.hpp"
#include "ergolift/platform/drives_table.hpp"
#include "ergolift/platform/realtime_setup.hpp"

namespace ergolift::rt {
namespace {

enum class Verdict { pass, warn, fail };

struct Report {
  bool failed = false;
  void line(Verdict v, const std::string& item, const std::string& text) {
    const char* word = v == Verdict::pass ? "PASS" : v == Verdict::warn ? "WARN" : "FAIL";
    std::cout << word << "  " << item << ": " << text << "\n";
    failed = failed || v == Verdict::fail;
  }
};

struct Options {
  double seconds = 3.0;
  long ticks = 2000;
  int priority = 80;
  int cpu = -1;
};

constexpr const char* kUsage =
    "usage: ergolift-rt check [--seconds S] [--ticks N] [--priority P] [--cpu C]\n"
    "  whether this computer can run the loop: real-time kernel, memlock, SCHED_FIFO, the CAN\n"
    "  interfaces of the compiled-in drives, the clock, the wake-up latency over S seconds\n"
    "  (default 3) and the tick's time over N ticks (default 2000) against the period\n"
    "  one line per item, PASS / WARN / FAIL; exit status 0 no FAIL, 1 a FAIL, 2 bad arguments\n";

bool parse(int argc, char** argv, Options& o) {
  for (int i = 1; i < argc; i += 2) {  // every option takes one value
    const std::string a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    char* end = nullptr;
    if (a == "--seconds" && v) {
      o.seconds = std::strtod(v, &end);
      if (*end != '\0' || !(o.seconds >= 0.1 && o.seconds <= 600.0)) {
        std::cerr << "ergolift-rt check: --seconds: expected 0.1 to 600, got '" << v << "'\n";
        return false;
      }
    } else if (a == "--ticks" && v) {
      o.ticks = std::strtol(v, &end, 10);
      if (*end != '\0' || o.ticks < 1 || o.ticks > 1'000'000) {
        std::cerr << "ergolift-rt check: --ticks: expected an integer from 1 to 1000000, got '" << v << "'\n";
        return false;
      }
    } else if (a == "--priority" && v) {
      o.priority = static_cast<int>(std::strtol(v, &end, 10));
      if (*end != '\0' || o.priority < 1 || o.priority > 99) {
        std::cerr << "ergolift-rt check: --priority: expected an integer from 1 to 99, got '" << v << "'\n";
        return false;
      }
    } else if (a == "--cpu" && v) {
      o.cpu = static_cast<int>(std::strtol(v, &end, 10));
      if (*end != '\0' || o.cpu < 0 || o.cpu >= CPU_SETSIZE) {
        std::cerr << "ergolift-rt check: --cpu: expected a CPU number, got '" << v << "'\n";
        return false;
      }
    } else {
      std::cerr << "ergolift-rt check: unknown option or missing value '" << a << "'\n" << kUsage;
      return false;
    }
  }
  return true;
}

std::string first_line(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  return line;
}

std::string fixed(double x, int digits) {
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(digits);
  s << x;
  return s.str();
}

void check_kernel(Report& r) {
  utsname u{};
  ::uname(&u);
  const std::string version = u.version;
  const std::string release = u.release;
  if (first_line("/sys/kernel/realtime") == "1" || version.find("PREEMPT_RT") != std::string::npos)
    r.line(Verdict::pass, "kernel", release + ", PREEMPT_RT");
  else if (version.find("PREEMPT") != std::string::npos)
    r.line(Verdict::warn, "kernel", release + ", preemptible but not PREEMPT_RT: wake-ups may be late under load");
  else
    r.line(Verdict::warn, "kernel", release + ", not a real-time kernel: wake-ups may be late under load");
}

std::string rlimit_text(int resource) {
  rlimit l{};
  if (::getrlimit(resource, &l) != 0) return "unknown";
  return l.rlim_cur == RLIM_INFINITY ? "unlimited" : std::to_string(l.rlim_cur);
}

// The bit rates the kernel holds for a CAN interface, from rtnetlink (IFLA_CAN_BITTIMING and
// IFLA_CAN_DATA_BITTIMING inside IFLA_LINKINFO / IFLA_INFO_DATA). 0 where it has none
// (a virtual CAN device).
struct CanRates {
  bool read = false;
  std::uint32_t bitrate = 0, data_bitrate = 0;
};

CanRates read_can_rates(unsigned index) {
  CanRates rates;
  const int fd = ::socket(AF_NETLINK, SOCK_RAW | SOCK_CLOEXEC, NETLINK_ROUTE);
  if (fd < 0) return rates;
  struct {
    nlmsghdr header;
    ifinfomsg info;
  } request{};
  request.header.nlmsg_len = sizeof request;
  request.header.nlmsg_type = RTM_GETLINK;
  request.header.nlmsg_flags = NLM_F_REQUEST;
  request.info.ifi_family = AF_UNSPEC;
  request.info.ifi_index = static_cast<int>(index);
  std::vector<char> reply(65536);
  if (::send(fd, &request, sizeof request, 0) == static_cast<ssize_t>(sizeof request)) {
    const ssize_t n = ::recv(fd, reply.data(), reply.size(), 0);
    auto* h = reinterpret_cast<nlmsghdr*>(reply.data());
    if (n > 0 && NLMSG_OK(h, static_cast<unsigned>(n)) && h->nlmsg_type == RTM_NEWLINK) {
      rates.read = true;
      auto* info = static_cast<ifinfomsg*>(NLMSG_DATA(h));
      int length = static_cast<int>(IFLA_PAYLOAD(h));
      for (rtattr* a = IFLA_RTA(info); RTA_OK(a, length); a = RTA_NEXT(a, length)) {
        if (a->rta_type != IFLA_LINKINFO) continue;
        int link_length = static_cast<int>(RTA_PAYLOAD(a));
        for (rtattr* l = static_cast<rtattr*>(RTA_DATA(a)); RTA_OK(l, link_length); l = RTA_NEXT(l, link_length)) {
          if (l->rta_type != IFLA_INFO_DATA) continue;
          int data_length = static_cast<int>(RTA_PAYLOAD(l));
          for (rtattr* d = static_cast<rtattr*>(RTA_DATA(l)); RTA_OK(d, data_length); d = RTA_NEXT(d, data_length)) {
            if (RTA_PAYLOAD(d) < sizeof(can_bittiming)) continue;
            can_bittiming timing{};
            std::memcpy(&timing, RTA_DATA(d), sizeof timing);
            if (d->rta_type == IFLA_CAN_BITTIMING) rates.bitrate = timing.bitrate;
            if (d->rta_type == IFLA_CAN_DATA_BITTIMING) rates.data_bitrate = timing.bitrate;
          }
        }
      }
    }
  }
  ::close(fd);
  return rates;
}

void check_can(Report& r, const platform::BusConfig& bus) {
  const std::string item = "can " + bus.interface;
  const bool fd = bus.kind == can::pdo::BusKind::canfd;
  const std::string wanted = std::string(fd ? "CAN FD" : "classic CAN") + " at " + fixed(bus.bitrate / 1e3, 0) +
                             " kbit/s" + (fd ? " / " + fixed(bus.data_bitrate / 1e3, 0) + " kbit/s" : "");
  const unsigned index = ::if_nametoindex(bus.interface.c_str());
  if (index == 0) {
    r.line(Verdict::fail, item, "no such interface (bus " + bus.name + ": " + wanted + ")");
    return;
  }
  const std::string sys = "/sys/class/net/" + bus.interface + "/";
  if (first_line(sys + "type") != std::to_string(ARPHRD_CAN)) {
    r.line(Verdict::fail, item, "not a CAN device (type " + first_line(sys + "type") + ")");
    return;
  }
  ifreq request{};
  std::strncpy(request.ifr_name, bus.interface.c_str(), IFNAMSIZ - 1);
  const int s = ::socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  const bool up = s >= 0 && ::ioctl(s, SIOCGIFFLAGS, &request) == 0 && (request.ifr_flags & IFF_UP) != 0;
  if (s >= 0) ::close(s);
  if (!up) {
    r.line(Verdict::fail, item, "down (ip link set " + bus.interface + " up)");
    return;
  }
  const std::string mtu = first_line(sys + "mtu");
  if (fd && mtu != "72") {
    r.line(Verdict::fail, item, "MTU " + mtu + ": CAN FD is off, the table wants " + wanted);
    return;
  }
  const CanRates rates = read_can_rates(index);
  if (!rates.read || rates.bitrate == 0) {
    r.line(Verdict::warn, item, "up, MTU " + mtu + ", no bit timing (a virtual device?); the table wants " + wanted);
    return;
  }
  const bool nominal_ok = std::abs(rates.bitrate - bus.bitrate) <= 1e-3 * bus.bitrate;
  const bool data_ok = !fd || std::abs(rates.data_bitrate - bus.data_bitrate) <= 1e-3 * bus.data_bitrate;
  const std::string have = fixed(rates.bitrate / 1e3, 0) + " kbit/s" +
                           (fd ? " / " + fixed(rates.data_bitrate / 1e3, 0) + " kbit/s" : "");
  r.line(nominal_ok && data_ok ? Verdict::pass : Verdict::fail, item,
         "up, MTU " + mtu + ", " + have + (nominal_ok && data_ok ? "" : "; the table wants " + wanted));
}

void check_clock(Report& r, double period_s) {
  timespec res{};
  ::clock_getres(CLOCK_MONOTONIC, &res);
  const double resolution = static_cast<double>(res.tv_sec) + 1e-9 * static_cast<double>(res.tv_nsec);
  r.line(resolution <= 1e-6 ? Verdict::pass : resolution <= 0.01 * period_s ? Verdict::warn : Verdict::fail,
         "clock", "CLOCK_MONOTONIC resolution " + fixed(resolution * 1e9, 0) + " ns");
}

std::int64_t now_ns() {
  timespec t{};
  ::clock_gettime(CLOCK_MONOTONIC, &t);
  return static_cast<std::int64_t>(t.tv_sec) * 1'000'000'000 + t.tv_nsec;
}

// On a thread of its own with the loop's real-time setup, so that the check leaves this
// process as it found it: absolute wake-ups one period apart, their lateness.
void check_wakeups(Report& r, const Options& o, double period_s) {
  platform::RealtimeGrant grant;
  std::vector<double> late_us;
  std::thread t([&] {
    platform::RealtimeRequest request;
    request.fifo_priority = o.priority;
    request.cpu = o.cpu;
    grant = platform::acquire_realtime(request);
    const auto period = static_cast<std::int64_t>(std::llround(period_s * 1e9));
    const auto n = std::max<std::size_t>(1, static_cast<std::size_t>(o.seconds / period_s));
    late_us.reserve(n);
    std::int64_t deadline = now_ns() + period;
    for (std::size_t k = 0; k < n; ++k, deadline += period) {
      const timespec at{static_cast<time_t>(deadline / 1'000'000'000), static_cast<long>(deadline % 1'000'000'000)};
      while (::clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &at, nullptr) == EINTR) {
      }
      late_us.push_back(1e-3 * static_cast<double>(now_ns() - deadline));
    }
    if (grant.memory_locked) ::munlockall();
  });
  t.join();

  r.line(grant.memory_locked ? Verdict::pass : Verdict::fail, "memlock",
         grant.memory_locked ? "mlockall granted (RLIMIT_MEMLOCK " + rlimit_text(RLIMIT_MEMLOCK) + ")"
                             : "refused (RLIMIT_MEMLOCK " + rlimit_text(RLIMIT_MEMLOCK) +
                                   "): LimitMEMLOCK=infinity in the service unit, or CAP_IPC_LOCK");
  r.line(grant.fifo ? Verdict::pass : Verdict::fail, "sched_fifo",
         grant.fifo ? "priority " + std::to_string(o.priority) + " granted (RLIMIT_RTPRIO " + rlimit_text(RLIMIT_RTPRIO) + ")"
                    : "priority " + std::to_string(o.priority) + " refused (RLIMIT_RTPRIO " +
                          rlimit_text(RLIMIT_RTPRIO) + "): LimitRTPRIO=99 in the service unit, or CAP_SYS_NICE");
  if (o.cpu >= 0)
    r.line(grant.pinned ? Verdict::pass : Verdict::fail, "cpu",
           "CPU " + std::to_string(o.cpu) + (grant.pinned ? " pinned" : " not in the affinity mask"));

  std::sort(late_us.begin(), late_us.end());
  const auto at = [&](double q) { return late_us[std::min(late_us.size() - 1, static_cast<std::size_t>(q * late_us.size()))]; };
  const double period_us = 1e6 * period_s;
  const double worst = late_us.back();
  const std::string text = std::to_string(late_us.size()) + " wake-ups at " + fixed(period_us, 0) +
                           " us: late p50 " + fixed(at(0.5), 1) + ", p99 " + fixed(at(0.99), 1) + ", max " +
                           fixed(worst, 1) + " us";
  r.line(worst <= 0.1 * period_us ? Verdict::pass : worst <= 0.5 * period_us ? Verdict::warn : Verdict::fail,
         "wake-up", text + (worst <= 0.1 * period_us ? "" : " (a tenth of the period is the aim)"));
}

void check_tick(Report& r, const Options& o, double period_s) {
  TickTiming timing;
  if (!time_ticks(o.ticks, timing)) {
    r.line(Verdict::fail, "tick", "the controller could not be set up");
    return;
  }
  const double period_us = 1e6 * period_s;
  const std::string text = std::to_string(timing.ticks) + " ticks: p50 " + fixed(timing.p50_us, 1) + ", p99 " +
                           fixed(timing.p99_us, 1) + ", max " + fixed(timing.max_us, 1) + " us of a " +
                           fixed(period_us, 0) + " us period; " + std::to_string(timing.failed) + " failed, " +
                           fixed(timing.allocations_per_tick, 1) + " allocations a tick";
  const bool broken = timing.failed > 0 || timing.allocations_per_tick > 0.0;
  r.line(broken || timing.p99_us > 0.8 * period_us ? Verdict::fail
         : timing.p99_us > 0.5 * period_us         ? Verdict::warn
                                                   : Verdict::pass,
         "tick", text);
}

}  // namespace

int run_check(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::cout << kUsage;
      return 0;
    }
  Options o;
  if (!parse(argc, argv, o)) return 2;
  const platform::DrivesConfig drives = platform::drives_config(ERGOLIFT_RT_DRIVES_TYPE::table);
  const double period_s = 1.0 / drives.loop_rate;
  Report r;
  check_kernel(r);
  check_wakeups(r, o, period_s);
  for (const platform::BusConfig& bus : drives.buses) check_can(r, bus);
  check_clock(r, period_s);
  check_tick(r, o, period_s);
  std::cout << (r.failed ? "this computer cannot run the loop as it is (see FAIL)\n"
                         : "this computer can run the loop\n");
  return r.failed ? 1 : 0;
}

}  // namespace ergolift::rt
