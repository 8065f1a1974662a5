#pragma once
// `sistr run FILE --console [PORT]`: the operator's console for one run, joined to the run's
// options. The console's Stop is Ctrl-C's controlled stop, recorded as stopped by the operator.
#include <atomic>
#include <string>

#include "sistr/console/console_server.hpp"
#include "sistr/experiments/run_experiment.hpp"

namespace sistr::cli {

class ConsoleSession {
  public:
    // Serves on 127.0.0.1:`port` (0: a free one) and prints the line `console: URL`. Throws
    // sistr::Error when it cannot listen.
    ConsoleSession(int port, const std::string& run_name);
    ConsoleSession(const ConsoleSession&) = delete;
    ConsoleSession& operator=(const ConsoleSession&) = delete;

    // Hands the console each cycle and log line, and tells the run who stopped it. Call after
    // options.log is set; this session must outlive the run.
    void Attach(experiments::RunOptions& options);
    // The run's final status, for clients still watching while the report is written.
    void Finished(const experiments::RunResult& result);

  private:
    std::atomic<bool> operator_stop_{false};
    console::ConsoleServer server_;
};

}  // namespace sistr::cli
