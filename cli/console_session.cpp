#include "console_session.hpp"

#include <iostream>

#include "signals.hpp"

namespace sistr::cli {
namespace {

console::ConsoleConfig MakeConfig(int port, const std::string& run_name,
                                  std::atomic<bool>& operator_stop) {
    console::ConsoleConfig config;
    config.port = port;
    config.run_name = run_name;
    config.on_stop = [&operator_stop] {
        // Marked before the stop is asked for, so the run reads it when it sees the stop.
        operator_stop = true;
        RequestStop();
    };
    // on_estop stays empty: the drives' e-stop is not reachable from the controller yet, and
    // the console says so (501) rather than pretend.
    return config;
}

}  // namespace

ConsoleSession::ConsoleSession(int port, const std::string& run_name)
    : server_(MakeConfig(port, run_name, operator_stop_)) {
    server_.Start();
    std::cout << "console: " << server_.Url() << '\n' << std::flush;
}

void ConsoleSession::Attach(experiments::RunOptions& options) {
    options.observe = [this](const GantrySample& sample, double total_s) {
        server_.Publish({sample, total_s});
    };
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
