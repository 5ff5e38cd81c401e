#pragma once
// The code that must be real-time safe, marked for RealtimeSanitizer (RTSan, LLVM's
// compiler-rt): inside a real-time context any allocation, free, lock or blocking system
// call is reported with its stack and ends the process.
//
// Two marks, one context. ERGOLIFT_NONBLOCKING is clang's [[clang::nonblocking]]: built with
// clang ≥ 20 and -fsanitize=realtime, the function runs in the context (and clang's
// -Wfunction-effects can check it at compile time). The main build is GCC, which has neither:
// there the same functions open a RealtimeScope, which enters the context through the
// runtime's entry points, linked only into the test programs that run the tick, the
// supervisor and the robot computer's cycle (tests/support, ERGOLIFT_RTSAN). Everywhere else
// those entry points are weak symbols left undefined, and a scope costs two tests of a null
// address. Contexts nest, so the two marks together are harmless.

#if defined(__clang__) && __clang_major__ >= 20
#define ERGOLIFT_NONBLOCKING [[clang::nonblocking]]
#else
#define ERGOLIFT_NONBLOCKING
#endif

// The runtime's entry points (sanitizer/rtsan_interface.h declares the last two; the header
// is not on a GCC build's path).
extern "C" {
void __rtsan_realtime_enter() __attribute__((weak));
void __rtsan_realtime_exit() __attribute__((weak));
void __rtsan_disable() __attribute__((weak));
void __rtsan_enable() __attribute__((weak));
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
    if (&__rtsan_disable != nullptr) __rtsan_disable();
  }
  ~BusIoInRealtimeScope() {
    if (&__rtsan_enable != nullptr) __rtsan_enable();
  }
  BusIoInRealtimeScope(const BusIoInRealtimeScope&) = delete;
  BusIoInRealtimeScope& operator=(const BusIoInRealtimeScope&) = delete;
};

}  // namespace ergolift::safety
