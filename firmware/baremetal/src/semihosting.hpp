#pragma once
// Arm semihosting (the debugger's or the emulator's console and exit, through BKPT 0xAB on
// M-profile): the image's only output, outside the tick. Nothing here allocates.
#include <cstdint>
#include <string_view>

namespace ergolift::baremetal::semihosting {

inline int call(int operation, const void* argument) noexcept {
  register int r0 asm("r0") = operation;
  register const void* r1 asm("r1") = argument;
  asm volatile("bkpt 0xab" : "+r"(r0) : "r"(r1) : "memory");
  return r0;
}

// SYS_WRITE0: a NUL-terminated string to the console.
inline void write(const char* text) noexcept { call(0x04, text); }

// SYS_EXIT: ADP_Stopped_ApplicationExit ends qemu-system-arm with status 0, any other reason
// (here ADP_Stopped_RunTimeErrorUnknown) with status 1.
[[noreturn]] inline void exit(bool success) noexcept {
  const std::uintptr_t reason = success ? 0x20026u : 0x20023u;
  call(0x18, reinterpret_cast<const void*>(reason));
  for (;;) {
  }
}

// A line assembled in a fixed buffer (no printf: newlib's would allocate its stream buffer).
class Line {
 public:
  Line& operator<<(std::string_view text) noexcept {
    for (char c : text) put(c);
    return *this;
  }
  Line& operator<<(long value) noexcept {
    char digits[24];
    int n = 0;
    unsigned long magnitude = value < 0 ? 0ul - static_cast<unsigned long>(value) : static_cast<unsigned long>(value);
    do {
      digits[n++] = static_cast<char>('0' + magnitude % 10);
      magnitude /= 10;
    } while (magnitude != 0);
    if (value < 0) put('-');
    while (n > 0) put(digits[--n]);
    return *this;
  }
  Line& operator<<(int value) noexcept { return *this << static_cast<long>(value); }
  Line& operator<<(unsigned value) noexcept { return *this << static_cast<long>(value); }
  // 16 hexadecimal digits: a double's IEEE-754 bits, exactly.
  Line& hex(std::uint64_t bits) noexcept {
    for (int shift = 60; shift >= 0; shift -= 4) put("0123456789abcdef"[(bits >> shift) & 0xf]);
    return *this;
  }
  void end() noexcept {
    put('\n');
    buffer_[size_] = '\0';
    write(buffer_);
    size_ = 0;
  }

 private:
  void put(char c) noexcept {
    if (size_ < static_cast<int>(sizeof buffer_) - 1) buffer_[size_++] = c;
  }
  char buffer_[640];
  int size_ = 0;
};

}  // namespace ergolift::baremetal::semihosting
