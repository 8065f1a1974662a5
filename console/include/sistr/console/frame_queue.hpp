#pragma once
// A bounded queue from one producer that must never wait (the control loop, the sensor's logging
// thread) to the console (one consumer): Push takes the lock only if it is free and, when the
// ring is full, overwrites the oldest frame. A frame that meets a held lock or a full ring is
// lost and counted; a cycle (or a scan) never is. The consumer holds the lock only to copy the
// ring out.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <type_traits>
#include <vector>

#include "sistr/console/console_frame.hpp"
#include "sistr/console/console_scan.hpp"
#include "sistr/core/error.hpp"

namespace sistr::console {

template <typename Frame>
class BoundedFrameQueue {
    // A copy into the ring must not allocate, or the producer could wait on the allocator.
    static_assert(std::is_trivially_copyable_v<Frame>);

  public:
    // Throws sistr::Error for a capacity of 0.
    explicit BoundedFrameQueue(std::size_t capacity) : ring_(capacity) {
        if (capacity == 0) throw Error("console: a frame queue needs a capacity of at least 1");
    }

    // Producer side: never blocks.
    void Push(const Frame& frame) {
        std::unique_lock lock(mutex_, std::try_to_lock);
        if (!lock.owns_lock()) {
            // The consumer is copying out (microseconds): waiting would cost the loop a cycle.
            dropped_.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        if (size_ == ring_.size()) {
            ring_[head_] = frame;
            head_ = (head_ + 1) % ring_.size();
            dropped_.fetch_add(1, std::memory_order_relaxed);
            return;
        }
        ring_[(head_ + size_) % ring_.size()] = frame;
        ++size_;
    }

    // Consumer side: appends the queued frames, oldest first, to `out` and empties the queue.
    void DrainInto(std::vector<Frame>& out) {
        out.reserve(out.size() + ring_.size());  // no allocation while the producer is locked out
        const std::lock_guard lock(mutex_);
        for (std::size_t i = 0; i < size_; ++i) out.push_back(ring_[(head_ + i) % ring_.size()]);
        head_ = 0;
        size_ = 0;
    }

    // Frames lost so far: overwritten while queued, or met a lock the consumer held.
    std::uint64_t Dropped() const { return dropped_.load(std::memory_order_relaxed); }

  private:
    std::mutex mutex_;
    std::vector<Frame> ring_;
    std::size_t head_ = 0;  // index of the oldest frame
    std::size_t size_ = 0;
    std::atomic<std::uint64_t> dropped_{0};
};

using FrameQueue = BoundedFrameQueue<ConsoleFrame>;
using ScanQueue = BoundedFrameQueue<ConsoleScan>;

}  // namespace sistr::console
