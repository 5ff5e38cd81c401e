#pragma once
// Bounded single-producer, single-consumer queue of a trivially copyable T: how events and
// telemetry leave the real-time cycle for a thread that prints and writes. The producer
// (the cycle) never waits, never allocates and takes no lock: a full queue drops the item
// and counts it. The consumer polls. Capacity is a power of two; indices grow without
// wrapping (2^64 items), so full and empty need no spare slot.
//
//   SpscQueue<Event, 256> q;
//   cycle:   q.push(e);                      // false: full, dropped and counted
//   logger:  Event e; while (q.pop(e)) print(e);
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace ergolift::handoff {

template <class T, std::size_t Capacity>
class SpscQueue {
  static_assert(std::is_trivially_copyable_v<T>, "SpscQueue needs a trivially copyable type");
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity must be a power of two");

 public:
  // Producer side only.
  bool push(const T& item) noexcept {
    const std::uint64_t tail = tail_.load(std::memory_order_relaxed);
    if (tail - head_.load(std::memory_order_acquire) == Capacity) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    slots_[tail & (Capacity - 1)] = item;
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  // Consumer side only.
  bool pop(T& item) noexcept {
    const std::uint64_t head = head_.load(std::memory_order_relaxed);
    if (head == tail_.load(std::memory_order_acquire)) return false;
    item = slots_[head & (Capacity - 1)];
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Items dropped because the queue was full (either side may read it).
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_.load(std::memory_order_relaxed); }
  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return Capacity; }

 private:
  std::array<T, Capacity> slots_{};
  alignas(64) std::atomic<std::uint64_t> head_{0};  // the consumer's
  alignas(64) std::atomic<std::uint64_t> tail_{0};  // the producer's
  std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace ergolift::handoff
