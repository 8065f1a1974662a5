#pragma once
// The conditions of a run as recording.json states them, as rows of (label, value) text for a
// report: name, sensor (model, beams, units, range, mount), the scene in counts of primitives,
// and every other key (such as the `run` object our runs write: status, seed, clock, rate and
// sensor counters) shown generically, nested objects flattened to dotted labels; the run's
// events (`run.events`: clips, obscurant changes) apart, one row each.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sistr::reports {

// One entry of `run.events`: its time, its kind, and what it says. An event without a `text`
// (an obscurant change) is described by its other keys, "type: uniform, visibility_m: 15".
struct RunEvent {
    std::string t_s;  // seconds on the run's clock, 3 decimals ("" when the entry has no `t`)
    std::string kind;
    std::string text;
};

struct RunConditions {
    std::string name;
    std::vector<std::pair<std::string, std::string>> rows;  // in the order shown
    std::vector<RunEvent> events;                           // in the order recorded
};

// Reads DIR/recording.json (and the scene file it names, if any). A scene file that cannot be
// read is shown as such, not thrown: the report is about what is there. Throws sistr::Error
// when recording.json itself cannot be read.
RunConditions ReadRunConditions(const std::filesystem::path& recording_dir);

}  // namespace sistr::reports
