#pragma once
// A child process for integration tests: started with posix_spawn, stdout and stderr piped to
// the test, stopped by the test (never killall).
#include <sys/types.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace sistr::testing {

class ChildProcess {
  public:
    // Starts `argv[0]` with its arguments. Throws std::runtime_error if it cannot be started.
    explicit ChildProcess(const std::vector<std::string>& argv);
    ~ChildProcess();  // kills (SIGKILL) and reaps a child still running
    ChildProcess(const ChildProcess&) = delete;
    ChildProcess& operator=(const ChildProcess&) = delete;

    // The next line of stdout, waiting at most `timeout`; nullopt at EOF or timeout.
    std::optional<std::string> ReadLine(std::chrono::milliseconds timeout);
    void Signal(int signal);
    // Waits for the child to end (at most `timeout`) and returns its exit status, or the
    // negative signal number that killed it; nullopt on timeout.
    std::optional<int> Wait(std::chrono::milliseconds timeout);
    // Everything left on stdout / stderr after the child has ended.
    std::string DrainStdout();
    std::string DrainStderr();
    pid_t Pid() const { return pid_; }

  private:
    pid_t pid_ = -1;
    int stdout_fd_ = -1;
    int stderr_fd_ = -1;
    std::string buffer_;
    std::optional<int> status_;
};

// Runs a command to completion (at most `timeout`), returning exit status and output.
struct CommandResult {
    int status = -1;
    std::string out;
    std::string err;
};
CommandResult RunCommand(const std::vector<std::string>& argv,
                         std::chrono::milliseconds timeout = std::chrono::seconds(120));

}  // namespace sistr::testing
