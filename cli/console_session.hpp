#pragma once
// `sistr run FILE --console [PORT]`: the operator's console for one run, joined to the run's
// options. The console's Stop is Ctrl-C's controlled stop and its E-stop asserts the drives'
// e-stop; either is recorded as stopped by the operator.
#include <atomic>
#include <string>

#include "sistr/console/console_server.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/experiments/run_experiment.hpp"

namespace sistr::cli {

struct ConsoleOptions {
    int port = 0;                            // 0: a free one
    std::string bind_address = "127.0.0.1";  // --console-bind
};

class ConsoleSession {
  public:
    // Serves on bind_address:port and prints the line `console: URL`. Throws sistr::Error when
    // it cannot listen.
    ConsoleSession(const ConsoleOptions& options, const experiments::Experiment& experiment);
    ConsoleSession(const ConsoleSession&) = delete;
    ConsoleSession& operator=(const ConsoleSession&) = delete;

    // Hands the console each cycle, scan, log line and the plan, and tells the run who stopped
    // it. Call after options.log is set; this session must outlive the run.
    void Attach(experiments::RunOptions& options);
    // The run's final status, for clients still watching while the report is written.
    void Finished(const experiments::RunResult& result);

  private:
    std::atomic<bool> operator_stop_{false};
    std::atomic<bool> estop_requested_{false};
    console::ConsoleServer server_;
};

}  // namespace sistr::cli
