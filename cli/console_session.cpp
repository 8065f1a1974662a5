#include "console_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "console_scan_view.hpp"
#include "signals.hpp"
#include "sistr/core/error.hpp"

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

console::ConsoleConfig MakeConfig(const ConsoleOptions& options, const std::string& title,
                                  std::atomic<bool>& operator_stop,
                                  std::atomic<bool>& estop_requested) {
    console::ConsoleConfig config;
    config.bind_address = options.bind_address;
    config.port = options.port;
    config.run_name = title;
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

console::ConsoleConfig ExperimentConfig(const ConsoleOptions& options,
                                        const experiments::Experiment& experiment,
                                        std::atomic<bool>& operator_stop,
                                        std::atomic<bool>& estop_requested) {
    console::ConsoleConfig config =
        MakeConfig(options, experiment.name, operator_stop, estop_requested);
    config.describe_scan = MakeScanDescriber(experiment.sensor);
    return config;
}

console::CampaignProgress Listing(const experiments::Campaign& campaign,
                                  const std::vector<std::size_t>& listed) {
    console::CampaignProgress progress;
    progress.name = campaign.name;
    for (const std::size_t i : listed) {
        const experiments::CampaignRun& run = campaign.runs[i];
        progress.runs.push_back({run.name, run.swept, run.seed, "pending", false});
    }
    return progress;
}

std::vector<std::size_t> OwnedRuns(const experiments::Campaign& campaign,
                                   const experiments::Shard& shard) {
    std::vector<std::size_t> owned;
    for (std::size_t i = 0; i < campaign.runs.size(); ++i)
        if (shard.Owns(i)) owned.push_back(i);
    return owned;
}

}  // namespace

ConsoleSession::ConsoleSession(const ConsoleOptions& options,
                               const experiments::Experiment& experiment)
    : options_(options),
      server_(ExperimentConfig(options, experiment, operator_stop_, estop_requested_)) {
    server_.Start();
    std::cout << "console: " << server_.Url() << '\n' << std::flush;
}

// The server is told the campaign before it listens: the first status a client reads lists it.
ConsoleSession::ConsoleSession(const ConsoleOptions& options, const experiments::Campaign& campaign,
                               const experiments::Shard& shard, const std::filesystem::path& out)
    : options_(options), listed_runs_(OwnedRuns(campaign, shard)), server_([&] {
          console::ConsoleConfig config =
              MakeConfig(options, campaign.name, operator_stop_, estop_requested_);
          config.reports_root = out;
          return config;
      }()) {
    server_.SetCampaign(Listing(campaign, listed_runs_));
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
    const std::string status(rig::RunStatusName(result.outcome.status));
    finished_status_ = status;
    signals_at_end_ = StopSignalCount();  // before a client can see the end
    server_.SetState(status);
    if (current_listed_) server_.SetCampaignRun(*current_listed_, status, false);
}

void ConsoleSession::BeginCampaignRun(std::size_t index,
                                      const experiments::Experiment& experiment) {
    const auto listed = std::find(listed_runs_.begin(), listed_runs_.end(), index);
    if (listed == listed_runs_.end()) {
        throw Error("console: campaign run " + std::to_string(index) +
                    " is not one the console lists (not of this shard?)");
    }
    current_listed_ = static_cast<std::size_t>(listed - listed_runs_.begin());
    server_.BeginRun(experiment.name, MakeScanDescriber(experiment.sensor));
    server_.SetCampaignRun(*current_listed_, "running", false);
    server_.PostEvent("campaign: " + experiment.name + " begins (" +
                      std::to_string(*current_listed_ + 1) + " of " +
                      std::to_string(listed_runs_.size()) + ")");
}

void ConsoleSession::ReportWritten() {
    if (!current_listed_) return;  // one experiment: its report is beside it, not served
    server_.SetCampaignRun(*current_listed_, finished_status_, true);
}

void ConsoleSession::EndCampaign(bool has_page) {
    signals_at_end_ = StopSignalCount();
    server_.EndCampaign(has_page);
}

void ConsoleSession::Linger() const {
    const auto until = std::chrono::steady_clock::now() +
                       std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                           std::chrono::duration<double>(options_.linger_s));
    while (std::chrono::steady_clock::now() < until && StopSignalCount() == signals_at_end_)
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
}

}  // namespace sistr::cli
