#include "sistr/recording/carmen_clock.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <map>

#include "sistr/core/error.hpp"

namespace sistr::recording {
namespace {

// The logs print ranges to 1 cm ("1.4" in one, "1.40" in the other): compared in cm.
std::vector<std::int32_t> RangesCm(const CarmenLaser& laser) {
    std::vector<std::int32_t> cm(laser.ranges_m.size());
    std::transform(laser.ranges_m.begin(), laser.ranges_m.end(), cm.begin(),
                   [](double r) { return static_cast<std::int32_t>(std::lround(r * 100.0)); });
    return cm;
}

std::string FileName(const std::string& path) {
    return std::filesystem::path(path).filename().string();
}

}  // namespace

double ClockAnchors::SecondsPerRecord() const {
    const ClockAnchor& a = anchors.front();
    const ClockAnchor& b = anchors.back();
    return (b.ipc_timestamp_s - a.ipc_timestamp_s) / static_cast<double>(b.record - a.record);
}

double ClockAnchors::IpcTime(std::size_t record) const {
    const auto after = std::lower_bound(
        anchors.begin(), anchors.end(), record,
        [](const ClockAnchor& anchor, std::size_t r) { return anchor.record < r; });
    if (after != anchors.end() && after->record == record) return after->ipc_timestamp_s;
    const double r = static_cast<double>(record);
    if (after == anchors.begin()) {
        return after->ipc_timestamp_s -
               (static_cast<double>(after->record) - r) * SecondsPerRecord();
    }
    const ClockAnchor& before = *(after - 1);
    if (after == anchors.end()) {
        return before.ipc_timestamp_s +
               (r - static_cast<double>(before.record)) * SecondsPerRecord();
    }
    const double share = (r - static_cast<double>(before.record)) /
                         static_cast<double>(after->record - before.record);
    return before.ipc_timestamp_s + share * (after->ipc_timestamp_s - before.ipc_timestamp_s);
}

ClockAnchors MatchClockAnchors(const CarmenLog& log, const CarmenLog& timed) {
    struct Seen {
        std::size_t count = 0;
        const CarmenLaser* laser = nullptr;
    };
    std::map<std::vector<std::int32_t>, Seen> in_timed, in_log;
    for (const CarmenLaser& l : timed.lasers) {
        Seen& seen = in_timed[RangesCm(l)];
        ++seen.count;
        seen.laser = &l;
    }
    std::vector<std::vector<std::int32_t>> keys;
    for (const CarmenLaser& l : log.lasers) {
        keys.push_back(RangesCm(l));
        ++in_log[keys.back()].count;
    }
    ClockAnchors out;
    out.source = FileName(timed.file);
    for (std::size_t i = 0; i < log.lasers.size(); ++i) {
        const auto match = in_timed.find(keys[i]);
        if (match == in_timed.end()) continue;
        if (match->second.count > 1 || in_log[keys[i]].count > 1) {
            ++out.ambiguous;
            continue;
        }
        const CarmenLaser& l = log.lasers[i];
        out.anchors.push_back(
            {l.record, l.line, match->second.laser->ipc_timestamp_s, match->second.laser->line});
    }
    if (out.anchors.size() < 2) {
        throw Error(log.file + ": " + std::to_string(out.anchors.size()) + " of its " +
                    std::to_string(log.lasers.size()) + " scans are identical to one scan of " +
                    timed.file + " (" + std::to_string(out.ambiguous) +
                    " to several); nothing to set the clock by (need 2 or more)");
    }
    std::sort(out.anchors.begin(), out.anchors.end(),
              [](const ClockAnchor& a, const ClockAnchor& b) { return a.record < b.record; });
    for (std::size_t i = 1; i < out.anchors.size(); ++i) {
        const ClockAnchor& a = out.anchors[i - 1];
        const ClockAnchor& b = out.anchors[i];
        if (!(b.ipc_timestamp_s > a.ipc_timestamp_s)) {
            throw Error(log.file + " line " + std::to_string(b.line) + " is the scan of " +
                        timed.file + " line " + std::to_string(b.timed_line) +
                        " (t = " + std::to_string(b.ipc_timestamp_s) + " s), not later than line " +
                        std::to_string(a.line) + "'s (line " + std::to_string(a.timed_line) +
                        ", t = " + std::to_string(a.ipc_timestamp_s) +
                        " s): the logs' scans are not in one order, not one run's");
        }
    }
    return out;
}

}  // namespace sistr::recording
