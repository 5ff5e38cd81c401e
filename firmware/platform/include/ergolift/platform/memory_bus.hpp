#pragma once
// In-memory CAN bus for tests and in-process simulation. Every frame one endpoint sends
// reaches every other endpoint on the same channel (not the sender), like a real bus.
// Queues have a fixed capacity chosen at attach(); a full receiver loses the frame and
// counts it. Single-threaded: the owner steps all endpoints from one thread.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "ergolift/platform/transport.hpp"

namespace ergolift::platform {

class MemoryBus {
 public:
  class Endpoint final : public Transport {
   public:
    Endpoint(MemoryBus& bus, std::size_t capacity);
    [[nodiscard]] std::size_t channel_count() const noexcept override;
    can::TransportStatus send(const can::Frame& frame) noexcept override;
    can::TransportStatus receive(can::Frame& frame) noexcept override;
    [[nodiscard]] std::uint64_t overruns() const noexcept { return overruns_; }
    [[nodiscard]] std::size_t pending() const noexcept { return size_; }

   private:
    friend class MemoryBus;
    void deliver(const can::Frame& frame) noexcept;
    MemoryBus& bus_;
    std::vector<can::Frame> queue_;
    std::size_t head_ = 0;
    std::size_t size_ = 0;
    std::uint64_t overruns_ = 0;
  };

  explicit MemoryBus(std::vector<can::pdo::BusKind> channels);
  // Setup: a new endpoint with room for `capacity` waiting frames.
  Endpoint& attach(std::size_t capacity = 1024);
  // Stamps every frame sent from now on with this time (0: keep the sender's stamp).
  void set_time(std::int64_t now_ns) noexcept { now_ns_ = now_ns; }
  [[nodiscard]] std::size_t channel_count() const noexcept { return channels_.size(); }
  [[nodiscard]] std::uint64_t frames_sent() const noexcept { return frames_sent_; }

 private:
  std::vector<can::pdo::BusKind> channels_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::int64_t now_ns_ = 0;
  std::uint64_t frames_sent_ = 0;
};

}  // namespace ergolift::platform
