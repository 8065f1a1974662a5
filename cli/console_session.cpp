#include "console_session.hpp"

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <vector>

#include "console_scan_view.hpp"
#include "signals.hpp"

namespace sistr::cli {
namespace {

// "12.0"
std::string OneDecimal(double value) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.1f", value);
    return text;
}

// The plan's obscurant changes as the page words them; a candle's phase begins when it is lit.
std::vector<console::ObscurantPhase> ObscurantPhases(
    const std::vector<experiments::ObscurantChange>& changes) {
    std::vector<console::ObscurantPhase> phases;
    for (const experiments::ObscurantChange& change : changes) {
        const experiments::ObscurantConfig& o = change.obscurant;
        switch (o.type) {
            case experiments::ObscurantType::kNone:
                phases.push_back({change.t_s, "none", "clear air"});
                break;
            case experiments::ObscurantType::kUniform:
                phases.push_back({change.t_s, "uniform",
                                  "smoke, visibility " + OneDecimal(o.visibility_m) + " m" +
                                      (o.region ? " (in a box)" : "")});
                break;
            case experiments::ObscurantType::kCandle:
                phases.push_back({std::max(change.t_s, o.ignite_s), "candle",
                                  "candle lit at " + OneDecimal(o.ignite_s) + " s"});
                break;
        }
    }
    return phases;
}

console::ConsoleConfig MakeConfig(const ConsoleOptions& options,
                                  const experiments::Experiment& experiment,
                                  std::atomic<bool>& operator_stop,
                                  std::atomic<bool>& estop_requested) {
    console::ConsoleConfig config;
    config.bind_address = options.bind_address;
    config.port = options.port;
    config.run_name = experiment.name;
    config.describe_scan = MakeScanDescriber(experiment.sensor);
    // Marked before the stop is asked for, so the run reads it when it sees the stop.
    config.on_stop = [&operator_stop] {
        operator_stop = true;
        RequestStop();
    };
    config.on_estop = [&operator_stop, &estop_requested] {
        operator_stop = true;
        estop_requested = true;
    };
    return config;
}

// The fixed-size copy the console's queue takes; beams beyond its capacity are not shown.
console::ConsoleScan ToConsoleScan(const experiments::LiveScan& scan) {
    console::ConsoleScan copy;
    copy.t_s = scan.t_s;
    copy.beams = std::min(scan.ranges.size(), console::kMaxScanBeams);
    std::copy_n(scan.ranges.begin(), copy.beams, copy.ranges.begin());
    copy.link = {scan.scans, scan.crc_failures, scan.dropped_scans, scan.garbage_bytes};
    return copy;
}

}  // namespace

ConsoleSession::ConsoleSession(const ConsoleOptions& options,
                               const experiments::Experiment& experiment)
    : server_(MakeConfig(options, experiment, operator_stop_, estop_requested_)) {
    server_.Start();
    std::cout << "console: " << server_.Url() << '\n' << std::flush;
}

void ConsoleSession::Attach(experiments::RunOptions& options) {
    options.observe = [this](const GantrySample& sample, double total_s) {
        server_.Publish(console::ConsoleFrame{sample, total_s});
    };
    options.observe_scan = [this](const experiments::LiveScan& scan) {
        server_.Publish(ToConsoleScan(scan));
    };
    options.planned = [this](const experiments::PlannedRun& plan) {
        server_.SetObscurantPlan(ObscurantPhases(plan.obscurants));
    };
    options.estop_requested = &estop_requested_;
    options.stopped_by = [this]() -> std::string { return operator_stop_ ? "operator" : ""; };
    options.log = [this, log = options.log](const std::string& line) {
        if (log) log(line);
        server_.PostEvent(line);
    };
    server_.SetState("running");
}

void ConsoleSession::Finished(const experiments::RunResult& result) {
    server_.SetState(std::string(rig::RunStatusName(result.outcome.status)));
}

}  // namespace sistr::cli
