#pragma once
// How fast the gantry loop runs over loopback Modbus TCP, against what libmodbus alone allows:
// (a) a bare libmodbus function 23 loop (a minimal server answering with modbus_reply on a
//     plain mapping, a client calling modbus_write_and_read_registers back to back) with the
//     controller's transaction sizes, with TCP_NODELAY (libmodbus's default) and without;
// (b) GantryController on the accelerated clock against DriveEmulatorServer, same count;
// (c) GantryController on the wall clock at a fixed rate for a fixed time.
// Used by `sistr_bench_loop` and `sistr bench loop`.
#include <cstddef>
#include <functional>
#include <string>

#include "sistr/core/gantry_sample.hpp"

namespace sistr::rig {

struct LatencyStats {
    std::size_t count = 0;
    double rate_hz = 0.0;  // transactions (cycles) per second over the whole loop
    double p50_us = 0.0;
    double p99_us = 0.0;
    double max_us = 0.0;
};

struct WallLoopStats {
    double target_hz = 0.0;
    double duration_s = 0.0;
    std::size_t cycles = 0;
    double achieved_hz = 0.0;
    double p99_jitter_us = 0.0;  // |interval between consecutive cycles - period|
    double max_jitter_us = 0.0;
    // Cycles that finished after the start of the next period (counted from cycle 0's timing).
    std::size_t missed_deadlines = 0;
};

struct LoopBenchmarkReport {
    LatencyStats bare;                  // (a), TCP_NODELAY on
    LatencyStats bare_nagle;            // (a), TCP_NODELAY off on both ends
    LatencyStats controller;            // (b), per-cycle time between consecutive samples
    double controller_over_bare = 0.0;  // (b) rate / (a) rate; the goal is >= 0.9
    WallLoopStats wall;                 // (c)
};

// Runs (a), (b) with `transactions` each, and (c) for `wall_seconds` at `wall_rate_hz`.
// Throws sistr::Error when a loopback server cannot be set up or a loop fails.
LoopBenchmarkReport RunLoopBenchmark(int transactions = 20000, double wall_seconds = 5.0,
                                     double wall_rate_hz = 1000.0);

// (b) alone, every sample also handed to `observer` (what a watcher of the loop costs it: the
// console's bench, `sistr bench console`).
LatencyStats RunControllerLoop(int transactions,
                               const std::function<void(const GantrySample&)>& observer = {});

// The report as a text table.
std::string FormatLoopBenchmark(const LoopBenchmarkReport& report);

}  // namespace sistr::rig
