#pragma once
// Durations in a fixed histogram of 1000 buckets of BucketNs each (1 µs: 0 to 1 ms, and a
// count beyond), for the medians and 99th percentiles a real-time loop reports without
// allocating or sorting.
#include <array>
#include <cstdint>

namespace ergolift::platform {

template <std::int64_t BucketNs = 1000>
class LatencyHistogram {
 public:
  static constexpr int kBuckets = 1000;
  static constexpr double kBucketUs = static_cast<double>(BucketNs) / 1e3;

  void add(std::int64_t ns) noexcept {
    const std::int64_t d = ns > 0 ? ns : 0;
    ++count_;
    sum_ns_ += static_cast<std::uint64_t>(d);
    if (d > max_ns_) max_ns_ = d;
    const std::int64_t bucket = d / BucketNs;
    if (bucket < kBuckets)
      ++buckets_[static_cast<std::size_t>(bucket)];
    else
      ++beyond_;
  }

  // The duration below which a fraction q of the samples fell (µs; a bucket's upper edge,
  // that of the last bucket when q falls among the samples beyond it, 0 without samples).
  [[nodiscard]] double quantile_us(double q) const noexcept {
    if (count_ == 0) return 0.0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(count_ - 1)) + 1;
    std::uint64_t seen = 0;
    for (int b = 0; b < kBuckets; ++b) {
      seen += buckets_[static_cast<std::size_t>(b)];
      if (seen >= rank) return (b + 1) * kBucketUs;
    }
    return kBuckets * kBucketUs;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::uint64_t beyond() const noexcept { return beyond_; }
  [[nodiscard]] std::int64_t max_ns() const noexcept { return max_ns_; }
  [[nodiscard]] double mean_us() const noexcept {
    return count_ == 0 ? 0.0 : static_cast<double>(sum_ns_) / static_cast<double>(count_) / 1e3;
  }

 private:
  std::array<std::uint32_t, kBuckets> buckets_{};
  std::uint64_t count_ = 0, beyond_ = 0, sum_ns_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace ergolift::platform
