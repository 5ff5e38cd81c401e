// RealtimeScope (firmware/core/include/ergolift/safety/realtime_scope.hpp) under
// RealtimeSanitizer's runtime, which this program links (tests/support): inside a scope an
// allocation or a lock ends the process with the sanitizer's report; outside it, or in the
// bus I/O's bypass, the same calls pass. The tick, the supervisor and the robot computer's
// cycle run inside such scopes in the controller, safety, real-time and HIL tests.
#include <gtest/gtest.h>

#include <time.h>

#include <cstddef>
#include <cstdlib>
#include <mutex>

#include "ergolift/safety/realtime_scope.hpp"

namespace {

using ergolift::safety::BusIoInRealtimeScope;
using ergolift::safety::RealtimeScope;

// Through volatile function pointers: the compiler may drop a malloc/free pair it sees.
void* (*volatile allocate)(std::size_t) = std::malloc;
void (*volatile release)(void*) = std::free;

void allocate_and_free() { release(allocate(64)); }

void sleep_a_microsecond() {
  const timespec pause{0, 1000};
  nanosleep(&pause, nullptr);
}

#if defined(__has_feature)
#if __has_feature(realtime_sanitizer)
#define ERGOLIFT_REALTIME_SANITIZER_BUILD 1
#endif
#endif

#ifdef ERGOLIFT_RTSAN
TEST(RealtimeScope, AnAllocationInsideItEndsTheProcess) {
  EXPECT_DEATH(
      {
        const RealtimeScope realtime;
        allocate_and_free();
      },
      "call to real-time unsafe function `malloc`");
}

TEST(RealtimeScope, ALockInsideANestedScopeEndsTheProcess) {
  EXPECT_DEATH(
      {
        std::mutex m;
        const RealtimeScope outer;
        {
          const RealtimeScope inner;
        }
        const std::lock_guard<std::mutex> lock(m);  // still inside `outer`
      },
      "call to real-time unsafe function `pthread_mutex_lock`");
}

TEST(RealtimeScope, ASleepInsideItEndsTheProcess) {
  EXPECT_DEATH(
      {
        const RealtimeScope realtime;
        sleep_a_microsecond();
      },
      "call to real-time unsafe function `nanosleep`");
}

TEST(RealtimeScope, OutsideItAndInTheBusIoBypassTheSameCallsPass) {
  allocate_and_free();
  {
    const RealtimeScope realtime;
    const BusIoInRealtimeScope io;
    allocate_and_free();
  }
  allocate_and_free();
  SUCCEED();
}
#ifdef ERGOLIFT_REALTIME_SANITIZER_BUILD
// clang's -fsanitize=realtime: the mark alone puts the function in the real-time context.
void allocate_in_a_nonblocking_function() noexcept ERGOLIFT_NONBLOCKING { allocate_and_free(); }

TEST(RealtimeScope, AnAllocationInANonblockingFunctionEndsTheProcess) {
  EXPECT_DEATH(allocate_in_a_nonblocking_function(),
               "call to real-time unsafe function `malloc`");
}
#endif
#else
TEST(RealtimeScope, RuntimeLinked) {
  GTEST_SKIP() << "built with -DERGOLIFT_RTSAN=OFF: the real-time scopes are not checked";
}
#endif

}  // namespace
