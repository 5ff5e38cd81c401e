#pragma once
// The supervisor's transitions with the cycle each happened in, kept in a fixed array for
// the loop to report after the run (no I/O in the cycle); the ones beyond its capacity
// are counted.
#include <array>
#include <cstddef>
#include <cstdint>

#include "ergolift/safety/supervisor.hpp"

namespace ergolift::safety {

class TransitionLog {
 public:
  struct Entry {
    std::uint64_t cycle = 0;
    Transition transition;
  };
  static constexpr std::size_t kCapacity = 64;

  void add(std::uint64_t cycle, const Transition& t) noexcept {
    if (count_ < kCapacity) entries_[count_++] = {cycle, t};
    else ++dropped_;
  }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  [[nodiscard]] std::size_t dropped() const noexcept { return dropped_; }
  [[nodiscard]] const Entry& operator[](std::size_t i) const noexcept { return entries_[i]; }

 private:
  std::array<Entry, kCapacity> entries_{};
  std::size_t count_ = 0, dropped_ = 0;
};

}  // namespace ergolift::safety
