#pragma once
// `sistr run FILE --console [PORT]`: the operator's console for one run, or for every run of a
// campaign, joined to each run's options. The console's Stop is Ctrl-C's controlled stop and its
// E-stop asserts the drives' e-stop; either is recorded as stopped by the operator, and either
// ends a campaign.
#include <atomic>
#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "sistr/console/console_server.hpp"
#include "sistr/experiments/campaign.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/run_experiment.hpp"

namespace sistr::cli {

struct ConsoleOptions {
    int port = 0;                            // 0: a free one
    std::string bind_address = "127.0.0.1";  // --console-bind
    double linger_s = 0.0;                   // --console-linger: serve on after the end, s
};

class ConsoleSession {
  public:
    // Serves on bind_address:port and prints the line `console: URL`. Throws sistr::Error when
    // it cannot listen.
    ConsoleSession(const ConsoleOptions& options, const experiments::Experiment& experiment);
    // A campaign's console: lists the runs `shard` owns, all pending, and serves their reports
    // (and the campaign's page) from `out`, the campaign's --out directory.
    ConsoleSession(const ConsoleOptions& options, const experiments::Campaign& campaign,
                   const experiments::Shard& shard, const std::filesystem::path& out);
    ConsoleSession(const ConsoleSession&) = delete;
    ConsoleSession& operator=(const ConsoleSession&) = delete;

    // Hands the console each cycle, scan, log line and the plan, and tells the run who stopped
    // it. Call after options.log is set; this session must outlive the run.
    void Attach(experiments::RunOptions& options);
    // The run's final status, for clients still watching while the report is written.
    void Finished(const experiments::RunResult& result);

    // A campaign: its run `index` (into campaign.runs) begins; the live view shows it.
    void BeginCampaignRun(std::size_t index, const experiments::Experiment& experiment);
    // The run begun last has its report written (its link is shown).
    void ReportWritten();
    // No run is left to start; `has_page`: the campaign's own page is written.
    void EndCampaign(bool has_page);
    // True once the operator pressed Stop or E-stop: a campaign starts no further run.
    bool OperatorStopped() const { return operator_stop_; }
    // Serves on for options.linger_s once the command is done, so that the reports the page links
    // to can still be opened; a Ctrl-C (SIGINT or SIGTERM) since the end (the run's Finished, or
    // EndCampaign) ends it sooner: a client that saw the end may signal before the wait begins.
    void Linger() const;

  private:
    ConsoleOptions options_;
    std::vector<std::size_t> listed_runs_;       // campaign.runs indices, in the console's order
    std::optional<std::size_t> current_listed_;  // the run shown now, into listed_runs_
    std::string finished_status_;                // its final status, once Finished
    int signals_at_end_ = 0;                     // StopSignalCount() when the end was shown
    std::atomic<bool> operator_stop_{false};
    std::atomic<bool> estop_requested_{false};
    console::ConsoleServer server_;
};

}  // namespace sistr::cli
