#include "sistr/console/frame_queue.hpp"

#include "sistr/core/error.hpp"

namespace sistr::console {

FrameQueue::FrameQueue(std::size_t capacity) : ring_(capacity) {
    if (capacity == 0) throw Error("console: the frame queue needs a capacity of at least 1");
}

void FrameQueue::Push(const ConsoleFrame& frame) {
    std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) {
        // The consumer is copying out (a few microseconds): waiting would cost the loop a cycle.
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

void FrameQueue::DrainInto(std::vector<ConsoleFrame>& out) {
    out.reserve(out.size() + ring_.size());  // no allocation while the loop could be locked out
    const std::lock_guard lock(mutex_);
    for (std::size_t i = 0; i < size_; ++i) out.push_back(ring_[(head_ + i) % ring_.size()]);
    head_ = 0;
    size_ = 0;
}

}  // namespace sistr::console
