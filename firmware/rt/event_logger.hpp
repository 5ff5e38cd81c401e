#pragma once
// The master's events leave the cycle through a bounded lock-free queue (handoff::SpscQueue)
// to a thread of their own, which prints them on stderr, one line each naming the interface,
// the joint and the node (NMT state changes of the enable sequence left out; the first
// `limit` of a run, the rest counted). The cycle only copies events into the queue: a full
// queue drops and counts, never blocks. Every mode of `ergolift-rt run` uses it.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <thread>

#include "ergolift/handoff/spsc_queue.hpp"
#include "ergolift/rt/drive_bus.hpp"

namespace ergolift::rt {

class EventLogger {
 public:
  explicit EventLogger(const DriveBus& drives, long limit = 50)
      : drives_(drives), limit_(limit), queue_(std::make_unique<Queue>()), thread_([this] { run(); }) {}
  ~EventLogger() { finish(); }
  EventLogger(const EventLogger&) = delete;
  EventLogger& operator=(const EventLogger&) = delete;

  // The cycle's side: the master's new events into the queue. No allocation, no I/O.
  void collect(DriveBus& drives, std::uint64_t cycle) noexcept {
    can::Event e;
    while (drives.master().events().pop(e)) (void)queue_->push({e, cycle});
  }

  // Prints what is left, then the count beyond the limit and the events dropped.
  void finish() {
    if (!thread_.joinable()) return;
    done_.store(true, std::memory_order_release);
    thread_.join();
    if (more_ > 0) std::cerr << "event: " << more_ << " more events\n";
    if (queue_->dropped() > 0) std::cerr << "event: " << queue_->dropped() << " events dropped (queue full)\n";
  }

  [[nodiscard]] std::uint64_t dropped() const noexcept { return queue_->dropped(); }

 private:
  struct Logged {
    can::Event event;
    std::uint64_t cycle = 0;
  };
  using Queue = handoff::SpscQueue<Logged, 1024>;

  void run() {
    Logged e;
    for (;;) {
      const bool finished = done_.load(std::memory_order_acquire);
      while (queue_->pop(e)) {
        if (e.event.kind == can::EventKind::nmt_state) continue;
        if (shown_ < limit_) {
          std::cerr << "event: cycle " << e.cycle << ": " << drives_.describe(e.event) << "\n";
          ++shown_;
        } else {
          ++more_;
        }
      }
      if (finished) return;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  }

  const DriveBus& drives_;
  long limit_;
  long shown_ = 0, more_ = 0;
  std::unique_ptr<Queue> queue_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace ergolift::rt
