#pragma once
// Single-writer, many-reader hand-off of the newest value of a trivially copyable T.
//
// The writer (a non-real-time thread) never waits; a reader (the tick) never blocks, never
// allocates and never takes a lock: it copies the value and retries only if the writer
// was writing during the copy. The payload is stored as relaxed atomic words, so the
// copy is free of data races in the C++ memory model; the sequence counter orders it.
//
//   SeqLock<Sample> box;
//   writer thread:  box.store(sample);              // one writer only
//   tick:           Sample s; if (box.load(s)) ...  // false: nothing stored yet, or the
//                                                   // writer kept it busy for max_retries
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace ergolift::handoff {

template <class T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>, "SeqLock needs a trivially copyable type");

 public:
  static constexpr std::size_t kWords = (sizeof(T) + sizeof(std::uint64_t) - 1) / sizeof(std::uint64_t);

  // Publishes a new value. Only one thread may call store().
  void store(const T& value) noexcept {
    std::array<std::uint64_t, kWords> words{};
    std::memcpy(words.data(), static_cast<const void*>(&value), sizeof(T));
    const std::uint64_t seq = sequence_.load(std::memory_order_relaxed);
    sequence_.store(seq + 1, std::memory_order_relaxed);  // odd: write in progress
    std::atomic_thread_fence(std::memory_order_release);
    for (std::size_t i = 0; i < kWords; ++i) data_[i].store(words[i], std::memory_order_relaxed);
    sequence_.store(seq + 2, std::memory_order_release);  // even: consistent
  }

  // Copies the newest consistent value into `out`. Returns false if nothing was ever
  // stored or no consistent copy was obtained within max_retries attempts.
  [[nodiscard]] bool load(T& out, int max_retries = 64) const noexcept {
    std::array<std::uint64_t, kWords> words;
    for (int attempt = 0; attempt < max_retries; ++attempt) {
      const std::uint64_t before = sequence_.load(std::memory_order_acquire);
      if (before == 0) return false;
      if (before & 1u) continue;
      for (std::size_t i = 0; i < kWords; ++i) words[i] = data_[i].load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);
      if (sequence_.load(std::memory_order_relaxed) == before) {
        std::memcpy(static_cast<void*>(&out), words.data(), sizeof(T));
        return true;
      }
    }
    return false;
  }

  // Number of completed stores (a reader can tell whether anything new arrived).
  [[nodiscard]] std::uint64_t version() const noexcept {
    return sequence_.load(std::memory_order_acquire) / 2;
  }

 private:
  alignas(64) std::atomic<std::uint64_t> sequence_{0};
  alignas(64) std::array<std::atomic<std::uint64_t>, kWords> data_{};
};

}  // namespace ergolift::handoff
