// Interposes glibc's allocator entry points. A program that links this object resolves
// malloc and its family here first (the executable precedes libc in symbol lookup); each
// version counts and forwards to glibc's own implementation (__libc_*), or, in a program
// that also links RealtimeSanitizer's runtime (tests/support), to that runtime's
// interceptor, whose weak malloc these definitions displace: it checks the real-time
// context first, so that an allocation inside a RealtimeScope still ends the run.
#include "ergolift/heap_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>

extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void* __libc_valloc(std::size_t);
void __libc_free(void*);

// RealtimeSanitizer's interceptors: null unless its runtime is linked.
void* __interceptor_malloc(std::size_t) __attribute__((weak));
void* __interceptor_calloc(std::size_t, std::size_t) __attribute__((weak));
void* __interceptor_realloc(void*, std::size_t) __attribute__((weak));
void* __interceptor_memalign(std::size_t, std::size_t) __attribute__((weak));
void* __interceptor_aligned_alloc(std::size_t, std::size_t) __attribute__((weak));
int __interceptor_posix_memalign(void**, std::size_t, std::size_t) __attribute__((weak));
void* __interceptor_valloc(std::size_t) __attribute__((weak));
void __interceptor_free(void*) __attribute__((weak));
}

namespace {

std::atomic<std::uint64_t> g_allocations{0};
std::atomic<std::uint64_t> g_deallocations{0};
std::atomic<std::uint64_t> g_bytes{0};

void count_allocation(std::size_t bytes) noexcept {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  g_bytes.fetch_add(bytes, std::memory_order_relaxed);
}

void count_deallocation(void* p) noexcept {
  if (p != nullptr) g_deallocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

namespace ergolift {
std::uint64_t total_allocations() noexcept { return g_allocations.load(std::memory_order_relaxed); }
std::uint64_t total_deallocations() noexcept { return g_deallocations.load(std::memory_order_relaxed); }
std::uint64_t total_allocated_bytes() noexcept { return g_bytes.load(std::memory_order_relaxed); }
}  // namespace ergolift

extern "C" {

void* malloc(std::size_t size) {
  count_allocation(size);
  if (&__interceptor_malloc != nullptr) return __interceptor_malloc(size);
  return __libc_malloc(size);
}

void* calloc(std::size_t n, std::size_t size) {
  count_allocation(n * size);
  if (&__interceptor_calloc != nullptr) return __interceptor_calloc(n, size);
  return __libc_calloc(n, size);
}

void* realloc(void* p, std::size_t size) {
  count_allocation(size);
  if (&__interceptor_realloc != nullptr) return __interceptor_realloc(p, size);
  return __libc_realloc(p, size);
}

void free(void* p) {
  count_deallocation(p);
  if (&__interceptor_free != nullptr) return __interceptor_free(p);
  __libc_free(p);
}

void* memalign(std::size_t alignment, std::size_t size) {
  count_allocation(size);
  if (&__interceptor_memalign != nullptr) return __interceptor_memalign(alignment, size);
  return __libc_memalign(alignment, size);
}

void* aligned_alloc(std::size_t alignment, std::size_t size) {
  count_allocation(size);
  if (&__interceptor_aligned_alloc != nullptr) return __interceptor_aligned_alloc(alignment, size);
  return __libc_memalign(alignment, size);
}

int posix_memalign(void** out, std::size_t alignment, std::size_t size) {
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  count_allocation(size);
  if (&__interceptor_posix_memalign != nullptr) return __interceptor_posix_memalign(out, alignment, size);
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr && size != 0) return ENOMEM;
  *out = p;
  return 0;
}

void* valloc(std::size_t size) {
  count_allocation(size);
  if (&__interceptor_valloc != nullptr) return __interceptor_valloc(size);
  return __libc_valloc(size);
}

}  // extern "C"
