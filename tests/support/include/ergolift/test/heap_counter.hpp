#pragma once
// Counting replacement of the global allocation functions, for allocation-free tests.
//
// Linking ergolift_test_heap_counter replaces every form of the global operator new and
// operator delete (plain, nothrow, aligned, sized). Each call increments process-wide
// atomic counters; the allocation itself goes to std::malloc / std::aligned_alloc.
//
// Usage:
//   ergolift::test::HeapCounter counter;   // starts counting from zero
//   run_the_tick();
//   EXPECT_EQ(counter.allocations(), 0);
//
// Counts are process-wide (all threads), so keep other threads quiet inside a scope.
// malloc/calloc/realloc called directly (not through operator new) are not counted.

#include <cstdint>

namespace ergolift::test {

// Totals since program start.
std::uint64_t total_allocations() noexcept;
std::uint64_t total_deallocations() noexcept;
std::uint64_t total_allocated_bytes() noexcept;

// Counts the allocations and deallocations made between construction and the call.
class HeapCounter {
 public:
  HeapCounter() noexcept { reset(); }
  void reset() noexcept {
    allocations_at_start_ = total_allocations();
    deallocations_at_start_ = total_deallocations();
    bytes_at_start_ = total_allocated_bytes();
  }
  [[nodiscard]] std::uint64_t allocations() const noexcept {
    return total_allocations() - allocations_at_start_;
  }
  [[nodiscard]] std::uint64_t deallocations() const noexcept {
    return total_deallocations() - deallocations_at_start_;
  }
  [[nodiscard]] std::uint64_t allocated_bytes() const noexcept {
    return total_allocated_bytes() - bytes_at_start_;
  }

 private:
  std::uint64_t allocations_at_start_ = 0;
  std::uint64_t deallocations_at_start_ = 0;
  std::uint64_t bytes_at_start_ = 0;
};

}  // namespace ergolift::test
