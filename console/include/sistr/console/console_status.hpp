#pragma once
// What GET /status answers and each server-sent event carries: the run as the console last saw
// it (docs/console.md lists every field).
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "sistr/console/console_frame.hpp"
#include "sistr/console/console_scan.hpp"

namespace sistr::console {

struct ConsoleEvent {
    double t_s = 0.0;  // on the run's clock: the time of the latest frame when it was posted
    std::string text;  // "clipped: ...", "sensor: ...", "obscurant: ..."
};

// The obscurant from `from_t_s` (run clock, s) until the next phase: the run's plan.
struct ObscurantPhase {
    double from_t_s = 0.0;
    std::string kind;  // "none", "uniform", "candle"
    std::string text;  // "clear air", "smoke, visibility 15.0 m", "candle lit at 12.0 s"
};

inline constexpr std::size_t kEventsKept = 20;  // the newest, for the page's list

struct ConsoleStatus {
    std::string run;                    // the experiment's name
    std::string state;                  // "starting", "running", then the run's final status
    std::optional<ConsoleFrame> frame;  // the latest frame (none before the first cycle)
    std::optional<ConsoleEvent> last_event;
    std::deque<ConsoleEvent> events;          // the newest kEventsKept, oldest first
    std::optional<ObscurantPhase> obscurant;  // at the latest frame's time (none: not planned)
    std::optional<ScanView> scan;             // the latest scan (none before the first)
    std::optional<LinkCounters> link;         // with the latest scan
    std::optional<double> eta_s;       // wall-clock seconds to the run's end, at the rate so far
    std::uint64_t frames_dropped = 0;  // lost between loop and console (FrameQueue::Dropped)
    std::uint64_t scans_dropped = 0;   // scans the console did not take (ScanQueue::Dropped)
    std::uint64_t sequence = 0;        // increases with every update the console publishes
};

// {"run", "state", "t", "progress" (0..1), "eta_s", "pose": {"commanded", "encoder"} (each
// {"x", ..., "yaw"}, m and rad), "obscurant", "scan", "link", "last_event" ({"t", "text"} or
// null), "events", "frames_dropped", "scans_dropped", "sequence"}; what is not known yet is null.
std::string StatusJson(const ConsoleStatus& status);

}  // namespace sistr::console
