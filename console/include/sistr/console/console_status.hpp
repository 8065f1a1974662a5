#pragma once
// What GET /status answers and each server-sent event carries: the run as the console last saw
// it (docs/console.md lists every field).
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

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

// One run of a campaign as the console lists it.
struct CampaignRunStatus {
    std::string name;  // the run's name, also its folder under the campaign's --out directory
    // Each swept key with this run's value as YAML flow text, in the campaign file's order.
    std::vector<std::pair<std::string, std::string>> swept;
    std::optional<long long> seed;
    std::string status = "pending";  // "pending", "running", then the run's final status
    bool has_report = false;         // DIR/<name>/report/report.html is written
};

// The campaign a console serves (none for a single experiment): its runs, or this shard's.
struct CampaignProgress {
    std::string name;
    std::vector<CampaignRunStatus> runs;
    bool ended = false;     // no run is left to start (all done, or stopped)
    bool has_page = false;  // DIR/report/campaign.html is written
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
    std::optional<CampaignProgress> campaign;
};

// Where the console serves a campaign's reports (docs/console.md): a run's files under
// /runs/<name>/report/, the campaign's own under /campaign/report/.
std::string RunReportLink(const std::string& run_name);  // .../report.html
std::string CampaignPageLink();                          // .../campaign.html

// {"run", "state", "t", "progress" (0..1), "eta_s", "pose": {"commanded", "encoder"} (each
// {"x", ..., "yaw"}, m and rad), "obscurant", "scan", "link", "last_event" ({"t", "text"} or
// null), "events", "frames_dropped", "scans_dropped", "sequence", "campaign" ({"name", "ended",
// "page", "runs": [{"name", "swept", "seed", "status", "report"}]} or null)}; what is not known
// yet is null.
std::string StatusJson(const ConsoleStatus& status);

}  // namespace sistr::console
