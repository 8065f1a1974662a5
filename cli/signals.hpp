#pragma once
// SIGINT/SIGTERM handling: a flag the long-running commands poll, and a hook for a server that
// must be told to stop (async-signal-safe).
#include <atomic>

namespace sistr::cli {

const std::atomic<bool>& StopRequested();
// How many SIGINT/SIGTERM arrived: a wait after a stop can still be ended by the next Ctrl-C.
int StopSignalCount();
// The same stop from inside the program (the console's Stop): the run ends as for Ctrl-C.
void RequestStop();
// Installs the handlers; `on_signal` (may be null) is called from the handler and must be
// async-signal-safe.
void InstallStopHandlers(void (*on_signal)() = nullptr);

}  // namespace sistr::cli
