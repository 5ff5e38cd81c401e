#pragma once
// The code that must be real-time safe, marked for RealtimeSanitizer (RTSan, LLVM's
// compiler-rt): inside a RealtimeScope any allocation, free, lock or blocking system call is
// reported with its stack and ends the process. The runtime is linked only into the test
// programs that run the tick, the supervisor and the robot computer's cycle under it
// (tests/support, ERGOLIFT_RTSAN); everywhere else its entry points are weak symbols left
// undefined, and a scope costs two tests of a null address.
//
// The scopes are explicit calls rather than [[clang::nonblocking]] with -fsanitize=realtime
// because the newest clang Debian 12 ships (19) has the runtime but not that option; the
// runtime's context is the same either way.

extern "C" {
void __rtsan_realtime_enter() __attribute__((weak));
void __rtsan_realtime_exit() __attribute__((weak));
void __rtsan_off() __attribute__((weak));
void __rtsan_on() __attribute__((weak));
}

namespace ergolift::safety {

// Real-time context from construction to destruction; scopes nest.
class RealtimeScope {
 public:
  RealtimeScope() noexcept {
    if (&__rtsan_realtime_enter != nullptr) __rtsan_realtime_enter();
  }
  ~RealtimeScope() {
    if (&__rtsan_realtime_exit != nullptr) __rtsan_realtime_exit();
  }
  RealtimeScope(const RealtimeScope&) = delete;
  RealtimeScope& operator=(const RealtimeScope&) = delete;
};

// The one system call a cycle is there to make, inside a real-time scope: a frame handed to
// the bus (a write to a CAN socket on the robot). Nothing else belongs in one.
class BusIoInRealtimeScope {
 public:
  BusIoInRealtimeScope() noexcept {
    if (&__rtsan_off != nullptr) __rtsan_off();
  }
  ~BusIoInRealtimeScope() {
    if (&__rtsan_on != nullptr) __rtsan_on();
  }
  BusIoInRealtimeScope(const BusIoInRealtimeScope&) = delete;
  BusIoInRealtimeScope& operator=(const BusIoInRealtimeScope&) = delete;
};

}  // namespace ergolift::safety
