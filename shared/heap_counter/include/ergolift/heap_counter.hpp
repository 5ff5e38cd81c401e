#pragma once
// Counting interposition of the C allocator: malloc, calloc, realloc, free, posix_memalign,
// aligned_alloc, memalign and valloc are replaced by versions that count each call and
// forward to glibc. Since operator new, Eigen's aligned allocator and every library
// allocate through them, the counts cover all heap use of the process, on every thread.
//
//   ergolift::HeapCounter counter;   // counts from zero
//   run_the_tick();
//   counter.allocations()            // 0 for an allocation-free path
#include <cstdint>

namespace ergolift {

// Totals since the program started.
std::uint64_t total_allocations() noexcept;
std::uint64_t total_deallocations() noexcept;
std::uint64_t total_allocated_bytes() noexcept;

class HeapCounter {
 public:
  HeapCounter() noexcept { reset(); }
  void reset() noexcept {
    allocations_ = total_allocations();
    deallocations_ = total_deallocations();
    bytes_ = total_allocated_bytes();
  }
  [[nodiscard]] std::uint64_t allocations() const noexcept { return total_allocations() - allocations_; }
  [[nodiscard]] std::uint64_t deallocations() const noexcept { return total_deallocations() - deallocations_; }
  [[nodiscard]] std::uint64_t allocated_bytes() const noexcept { return total_allocated_bytes() - bytes_; }

 private:
  std::uint64_t allocations_ = 0;
  std::uint64_t deallocations_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace ergolift
