#pragma once
// A clock for a CARMEN log that has none, borrowed from a timed log of the same run.
// csail-corrected.log.gz prints every timestamp as 1.13486e+09; FLIRTLib's mit-cscail.log is the
// same B21 run with full-precision timestamps, and 234 of the corrected log's 406 scans are range
// for range identical to one of its scans. Those scans take the timed scan's ipc_timestamp; every
// other record (scan or odometry line) is placed linearly in record index between the two anchors
// around it: the raw log wrote one odometry line per raw scan, at a steady rate (docs/carmen.md).
#include <cstddef>
#include <string>
#include <vector>

#include "sistr/recording/carmen_log.hpp"

namespace sistr::recording {

struct ClockAnchor {
    std::size_t record = 0;        // CarmenLaser::record of the untimed log's scan
    std::size_t line = 0;          // its line in the untimed log
    double ipc_timestamp_s = 0.0;  // of the identical scan in the timed log
    std::size_t timed_line = 0;    // its line there
};

struct ClockAnchors {
    std::string source;                // the timed log's file name
    std::vector<ClockAnchor> anchors;  // record order; times strictly increase
    // Scans identical to more than one scan (of either log): a robot standing still repeats its
    // scan, and which of the copies is which is unknown. Left out.
    std::size_t ambiguous = 0;

    // Mean seconds per record from the first anchor to the last.
    double SecondsPerRecord() const;
    // The ipc time of a record: linear in record index between the anchors around it, at
    // SecondsPerRecord() before the first and after the last.
    double IpcTime(std::size_t record) const;
};

// The scans of `log` whose ranges equal, to the printed centimetre, those of exactly one scan of
// `timed` (and no other scan of `log`). Throws sistr::Error when fewer than two match ("nothing to
// set the clock by"), or when the matched times do not increase with `log`'s record order,
// naming both files' lines.
ClockAnchors MatchClockAnchors(const CarmenLog& log, const CarmenLog& timed);

}  // namespace sistr::recording
