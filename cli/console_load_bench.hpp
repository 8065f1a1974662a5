#pragma once
// sistr bench console: the gantry loop's rate with the operator's console fed every cycle and
// four browsers reading its event stream, against the same loop with no console at all (issue
// 24: at least 0.95 x).
#include <string>

namespace sistr::cli {

struct ConsoleLoadBenchConfig {
    int transactions = 20000;  // per loop
    int clients = 4;           // /events streams attached in the loaded loops
    int rounds = 5;            // pairs of loops, alone then watched, back to back
};

// Runs the loops and returns the table, with the ratio of the medians and the goal.
std::string RunConsoleLoadBench(const ConsoleLoadBenchConfig& config);

}  // namespace sistr::cli
