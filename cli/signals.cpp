#include "signals.hpp"

#include <csignal>

namespace sistr::cli {
namespace {
std::atomic<bool> g_stop{false};
std::atomic<int> g_stop_signals{0};  // lock-free, so safe in the handler
void (*g_on_signal)() = nullptr;

extern "C" void HandleStop(int) {
    g_stop.store(true);
    g_stop_signals.fetch_add(1);
    if (g_on_signal != nullptr) g_on_signal();
}
}  // namespace

const std::atomic<bool>& StopRequested() { return g_stop; }

int StopSignalCount() { return g_stop_signals.load(); }

void RequestStop() { g_stop.store(true); }

void InstallStopHandlers(void (*on_signal)()) {
    g_on_signal = on_signal;
    struct sigaction action {};
    action.sa_handler = HandleStop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, nullptr);
    sigaction(SIGTERM, &action, nullptr);
}

}  // namespace sistr::cli
