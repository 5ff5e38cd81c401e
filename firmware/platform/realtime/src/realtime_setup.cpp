#include "ergolift/platform/realtime_setup.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/prctl.h>

#include <cerrno>
#include <cstring>

namespace ergolift::platform {
namespace {

std::string refusal(const std::string& what, const char* call, int error) {
  return what + ": " + call + ": " + std::strerror(error);
}

}  // namespace

RealtimeGrant acquire_realtime(const RealtimeRequest& request) {
  RealtimeGrant g;
  // A thread on the default scheduler wakes up to 50 µs after its deadline by default (the
  // timer slack that lets the kernel batch wake-ups); the loop wants its deadline. SCHED_FIFO
  // threads have no slack; this matters when FIFO is refused.
  (void)::prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  if (request.lock_memory) {
    if (::mlockall(MCL_CURRENT | MCL_FUTURE) == 0)
      g.memory_locked = true;
    else
      g.refused.push_back(refusal("memory not locked (page faults may stall a tick)", "mlockall", errno));
  }
  if (request.fifo_priority > 0) {
    sched_param p{};
    p.sched_priority = request.fifo_priority;
    const int error = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p);
    if (error == 0)
      g.fifo = true;
    else
      g.refused.push_back(refusal("no SCHED_FIFO priority " + std::to_string(request.fifo_priority) +
                                      " (the loop runs at the default scheduler's mercy)",
                                  "pthread_setschedparam", error));
  }
  if (request.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    if (request.cpu < CPU_SETSIZE) CPU_SET(request.cpu, &set);
    const int error = request.cpu < CPU_SETSIZE
                          ? ::pthread_setaffinity_np(::pthread_self(), sizeof set, &set)
                          : EINVAL;
    if (error == 0)
      g.pinned = true;
    else
      g.refused.push_back(refusal("not pinned to CPU " + std::to_string(request.cpu), "pthread_setaffinity_np", error));
  }
  g.ok = !request.require || g.refused.empty();
  return g;
}

}  // namespace ergolift::platform
