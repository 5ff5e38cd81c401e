// acquire_realtime: what it cannot get is one line each naming the call and its errno text,
// and an error only when required. Which items a test machine grants depends on its
// privileges (in a container without CAP_SYS_NICE, SCHED_FIFO is refused): the test asserts
// that each item is either granted or refused with its line, never both or neither.
#include <gtest/gtest.h>

#include <sched.h>

#include "ergolift/platform/realtime_setup.hpp"

namespace {

using ergolift::platform::acquire_realtime;
using ergolift::platform::RealtimeRequest;

TEST(RealtimeSetup, EachItemIsGrantedOrRefusedWithOneLine) {
  RealtimeRequest r;
  r.lock_memory = false;  // the test process keeps its memory unlocked
  r.fifo_priority = 10;
  r.cpu = 0;
  const auto g = acquire_realtime(r);
  const std::size_t refused = (g.fifo ? 0u : 1u) + (g.pinned ? 0u : 1u);
  EXPECT_EQ(g.refused.size(), refused);
  for (const auto& line : g.refused) {
    EXPECT_EQ(line.find('\n'), std::string::npos);
    EXPECT_NE(line.find("pthread_"), std::string::npos) << line;
  }
  EXPECT_TRUE(g.ok);  // not required
  // Back to the default scheduler for the rest of the test process.
  sched_param p{};
  (void)pthread_setschedparam(pthread_self(), SCHED_OTHER, &p);
}

TEST(RealtimeSetup, AnImpossibleRequestFailsOnlyWhenRequired) {
  RealtimeRequest r;
  r.lock_memory = false;
  r.fifo_priority = 0;
  r.cpu = CPU_SETSIZE + 1;  // no such CPU
  auto g = acquire_realtime(r);
  ASSERT_EQ(g.refused.size(), 1u);
  EXPECT_NE(g.refused[0].find("not pinned to CPU"), std::string::npos) << g.refused[0];
  EXPECT_TRUE(g.ok);
  r.require = true;
  g = acquire_realtime(r);
  EXPECT_FALSE(g.ok);
}

}  // namespace
