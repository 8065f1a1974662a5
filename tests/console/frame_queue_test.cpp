#include "sistr/console/frame_queue.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "sistr/core/error.hpp"

namespace sistr::console {
namespace {

ConsoleFrame FrameAt(double t) {
    ConsoleFrame frame;
    frame.sample.t = t;
    return frame;
}

TEST(FrameQueue, KeepsTheNewestFramesInOrderAndCountsTheOverwrittenOnes) {
    FrameQueue queue(4);
    for (int k = 0; k < 10; ++k) queue.Push(FrameAt(k));
    std::vector<ConsoleFrame> out;
    queue.DrainInto(out);
    ASSERT_EQ(out.size(), 4u);
    for (std::size_t i = 0; i < out.size(); ++i) EXPECT_EQ(out[i].sample.t, 6.0 + double(i));
    EXPECT_EQ(queue.Dropped(), 6u);
}

TEST(FrameQueue, IsEmptyAfterADrainAndFillsAgainFromTheStart) {
    FrameQueue queue(3);
    queue.Push(FrameAt(1));
    queue.Push(FrameAt(2));
    std::vector<ConsoleFrame> first;
    queue.DrainInto(first);
    ASSERT_EQ(first.size(), 2u);
    queue.Push(FrameAt(3));
    std::vector<ConsoleFrame> second;
    queue.DrainInto(second);
    ASSERT_EQ(second.size(), 1u);
    EXPECT_EQ(second[0].sample.t, 3.0);
    EXPECT_EQ(queue.Dropped(), 0u);
}

TEST(FrameQueue, RefusesACapacityOfZero) { EXPECT_THROW(FrameQueue(0), Error); }

}  // namespace
}  // namespace sistr::console
