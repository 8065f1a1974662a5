#pragma once
// A bounded queue from the control loop (one producer) to the console (one consumer) that never
// makes the producer wait: Push takes the lock only if it is free and, when the ring is full,
// overwrites the oldest frame. A frame that meets a held lock or a full ring is lost and
// counted; a cycle never is. The consumer holds the lock only to copy the ring out.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "sistr/console/console_frame.hpp"

namespace sistr::console {

class FrameQueue {
  public:
    // Throws sistr::Error for a capacity of 0.
    explicit FrameQueue(std::size_t capacity);

    // Control loop side: never blocks.
    void Push(const ConsoleFrame& frame);

    // Console side: appends the queued frames, oldest first, to `out` and empties the queue.
    void DrainInto(std::vector<ConsoleFrame>& out);

    // Frames lost so far: overwritten while queued, or met a lock the consumer held.
    std::uint64_t Dropped() const { return dropped_.load(std::memory_order_relaxed); }

  private:
    std::mutex mutex_;
    std::vector<ConsoleFrame> ring_;
    std::size_t head_ = 0;  // index of the oldest frame
    std::size_t size_ = 0;
    std::atomic<std::uint64_t> dropped_{0};
};

}  // namespace sistr::console
