#pragma once
// The real-time setup of the robot program, done once before the loop starts: memory
// locked (mlockall, so that no page fault stalls a tick), the loop thread on SCHED_FIFO at
// a priority, and pinned to a CPU. What the process is not permitted to get (no
// CAP_SYS_NICE, an RLIMIT_MEMLOCK too small, a CPU not in the affinity mask) is one
// warning line each, or, with `require`, an error.
#include <string>
#include <vector>

namespace ergolift::platform {

struct RealtimeRequest {
  bool lock_memory = true;
  int fifo_priority = 80;  // SCHED_FIFO 1..99; 0 keeps the default scheduler
  int cpu = -1;            // -1 keeps the affinity mask the process has
  bool require = false;    // every item granted, or the setup fails
};

struct RealtimeGrant {
  bool ok = true;            // false only when `require` and something was refused
  bool memory_locked = false;
  bool fifo = false;
  bool pinned = false;
  std::vector<std::string> refused;  // one line each: what, the call and its errno text
};

// For the calling thread (the loop's thread) and the process.
RealtimeGrant acquire_realtime(const RealtimeRequest& request);

}  // namespace ergolift::platform
