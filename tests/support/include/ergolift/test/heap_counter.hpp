#pragma once
// The tests' name for the process-wide heap counter of shared/heap_counter, which counts
// at the C allocator: operator new, Eigen's allocator and every library are all seen.
//
//   ergolift::test::HeapCounter counter;   // starts counting from zero
//   run_the_tick();
//   EXPECT_EQ(counter.allocations(), 0);
#include "ergolift/heap_counter.hpp"

namespace ergolift::test {

using ergolift::HeapCounter;
using ergolift::total_allocated_bytes;
using ergolift::total_allocations;
using ergolift::total_deallocations;

}  // namespace ergolift::test
