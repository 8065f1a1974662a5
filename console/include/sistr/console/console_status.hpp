#pragma once
// What GET /status answers and each server-sent event carries: the run as the console last saw
// it.
#include <cstdint>
#include <optional>
#include <string>

#include "sistr/console/console_frame.hpp"

namespace sistr::console {

struct ConsoleEvent {
    double t_s = 0.0;  // on the run's clock: the time of the latest frame when it was posted
    std::string text;  // "clipped: ...", "sensor: ..."
};

struct ConsoleStatus {
    std::string run;                    // the experiment's name
    std::string state;                  // "starting", "running", then the run's final status
    std::optional<ConsoleFrame> frame;  // the latest frame (none before the first cycle)
    std::optional<ConsoleEvent> last_event;
    std::uint64_t frames_dropped = 0;  // lost between loop and console (FrameQueue::Dropped)
    std::uint64_t sequence = 0;        // increases with every update the console publishes
};

// {"run", "state", "t", "progress" (0..1), "pose": {"commanded", "encoder"} (each {"x", ...,
// "yaw"}, m and rad), "last_event" ({"t", "text"} or null), "frames_dropped", "sequence"};
// t, progress and pose are null before the first frame.
std::string StatusJson(const ConsoleStatus& status);

}  // namespace sistr::console
