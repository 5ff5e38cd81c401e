// What newlib and libstdc++ would otherwise take from an operating system, for the image.
#include <cstddef>

#include "semihosting.hpp"

namespace {

[[noreturn]] void heap_used(const char* what) {
  ergolift::baremetal::semihosting::write(what);
  ergolift::baremetal::semihosting::exit(false);
}

}  // namespace

extern "C" {

// No heap. Eigen's matrix products keep a path to malloc for temporaries larger than
// EIGEN_STACK_ALLOCATION_LIMIT, which the controller's fixed sizes do not reach: compiled
// in, never called. A call ends the image as a failure, and newlib's allocator, which would
// make one work, is never linked (mps2-an500.ld checks).
void* malloc(std::size_t) { heap_used("heap: malloc called in the image\n"); }
void* calloc(std::size_t, std::size_t) { heap_used("heap: calloc called in the image\n"); }
void* realloc(void*, std::size_t) { heap_used("heap: realloc called in the image\n"); }
void free(void* p) {
  if (p != nullptr) heap_used("heap: free called in the image\n");
}

// The image ends in startup.cpp when run_image() returns, through the emulator's exit: static
// objects are never destroyed, so their destructors are not registered (newlib's atexit
// table would need the heap).
void* __dso_handle = nullptr;
int __aeabi_atexit(void*, void (*)(void*), void*) { return 0; }

}
