#include "ergolift/platform/memory_bus.hpp"

namespace ergolift::platform {

MemoryBus::MemoryBus(std::vector<can::pdo::BusKind> channels) : channels_(std::move(channels)) {}

MemoryBus::Endpoint& MemoryBus::attach(std::size_t capacity) {
  endpoints_.push_back(std::make_unique<Endpoint>(*this, capacity));
  return *endpoints_.back();
}

MemoryBus::Endpoint::Endpoint(MemoryBus& bus, std::size_t capacity)
    : bus_(bus), queue_(capacity == 0 ? 1 : capacity) {}

std::size_t MemoryBus::Endpoint::channel_count() const noexcept { return bus_.channels_.size(); }

can::TransportStatus MemoryBus::Endpoint::send(const can::Frame& frame) noexcept {
  if (frame.bus >= bus_.channels_.size()) return can::TransportStatus::bad_channel;
  if (!fits_channel(frame, bus_.channels_[frame.bus])) return can::TransportStatus::frame_too_long;
  can::Frame stamped = frame;
  if (bus_.now_ns_ != 0) stamped.timestamp_ns = bus_.now_ns_;
  ++bus_.frames_sent_;
  for (auto& e : bus_.endpoints_)
    if (e.get() != this) e->deliver(stamped);
  return can::TransportStatus::ok;
}

void MemoryBus::Endpoint::deliver(const can::Frame& frame) noexcept {
  if (size_ == queue_.size()) {
    ++overruns_;
    return;
  }
  queue_[(head_ + size_) % queue_.size()] = frame;
  ++size_;
}

can::TransportStatus MemoryBus::Endpoint::receive(can::Frame& frame) noexcept {
  if (size_ == 0) return can::TransportStatus::empty;
  frame = queue_[head_];
  head_ = (head_ + 1) % queue_.size();
  --size_;
  return can::TransportStatus::ok;
}

}  // namespace ergolift::platform
