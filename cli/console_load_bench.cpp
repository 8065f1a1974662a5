// The console's cost to the control loop, measured in one run (console_load_bench.hpp).
#include "console_load_bench.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string_view>
#include <thread>
#include <vector>

#include "sistr/console/console_server.hpp"
#include "sistr/core/error.hpp"
#include "sistr/rig/loop_benchmark.hpp"

namespace sistr::cli {
namespace {

using BenchClock = std::chrono::steady_clock;

// One browser's stream: GET /events over a real loopback socket, read as fast as it comes,
// counting the events.
class EventsReader {
  public:
    explicit EventsReader(int port) {
        fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<std::uint16_t>(port));
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (fd_ < 0 ||
            ::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof(address)) != 0) {
            if (fd_ >= 0) ::close(fd_);
            throw Error("bench console: cannot connect to the console on port " +
                        std::to_string(port));
        }
        const std::string_view request =
            "GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept: text/event-stream\r\n\r\n";
        if (::send(fd_, request.data(), request.size(), MSG_NOSIGNAL) !=
            static_cast<ssize_t>(request.size())) {
            ::close(fd_);
            throw Error("bench console: cannot send the events request");
        }
        thread_ = std::thread([this] { Read(); });
    }
    ~EventsReader() {
        stop_ = true;
        thread_.join();
        ::close(fd_);
    }
    EventsReader(const EventsReader&) = delete;
    EventsReader& operator=(const EventsReader&) = delete;

    std::size_t Events() const { return events_; }

  private:
    void Read() {
        std::string tail;  // an event's "data:" may straddle two reads
        char buffer[8192];
        while (!stop_) {
            pollfd p{fd_, POLLIN, 0};
            if (::poll(&p, 1, 50) <= 0) continue;
            const ssize_t got = ::recv(fd_, buffer, sizeof buffer, 0);
            if (got <= 0) return;
            tail.append(buffer, static_cast<std::size_t>(got));
            for (std::size_t at = tail.find("data:"); at != std::string::npos;
                 at = tail.find("data:", at + 5))
                ++events_;
            tail.erase(0, tail.size() > 4 ? tail.size() - 4 : 0);
        }
    }

    int fd_ = -1;
    std::atomic<bool> stop_{false};
    std::atomic<std::size_t> events_{0};
    std::thread thread_;
};

struct Loaded {
    double rate_hz = 0.0;
    double events_per_client_s = 0.0;  // the slowest client's
};

Loaded LoopWithClients(console::ConsoleServer& server, int transactions, int clients) {
    std::vector<std::unique_ptr<EventsReader>> readers;
    for (int k = 0; k < clients; ++k)
        readers.push_back(std::make_unique<EventsReader>(server.Port()));
    // Attached: every stream has had its first event before the loop starts.
    const auto deadline = BenchClock::now() + std::chrono::seconds(5);
    while (std::any_of(readers.begin(), readers.end(),
                       [](const auto& r) { return r->Events() == 0; })) {
        if (BenchClock::now() > deadline)
            throw Error("bench console: a client got no event in 5 s");
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    std::vector<std::size_t> before;
    for (const auto& r : readers) before.push_back(r->Events());
    const auto start = BenchClock::now();
    const rig::LatencyStats loop =
        rig::RunControllerLoop(transactions, [&](const GantrySample& sample) {
            server.Publish({sample, 1.0});
        });
    const double seconds = std::chrono::duration<double>(BenchClock::now() - start).count();
    Loaded loaded{loop.rate_hz, 1e300};
    for (std::size_t k = 0; k < readers.size(); ++k) {
        loaded.events_per_client_s =
            std::min(loaded.events_per_client_s,
                     static_cast<double>(readers[k]->Events() - before[k]) / seconds);
    }
    return loaded;
}

}  // namespace

std::string RunConsoleLoadBench(const ConsoleLoadBenchConfig& config) {
    console::ConsoleConfig console_config;
    console_config.run_name = "bench";
    console::ConsoleServer server(console_config);
    server.Start();
    server.SetState("running");
    std::string text;
    char line[256];
    std::snprintf(line, sizeof line, "%-6s %14s %14s %8s %18s\n", "round", "alone per s",
                  "watched per s", "ratio", "events/s/client");
    text += line;
    std::vector<double> ratios;  // per round: a pair run back to back shares the machine's state
    double slowest_events = 1e300;
    for (int round = 1; round <= config.rounds; ++round) {
        // Alone: no console at all; watched: the console fed every cycle, the clients reading.
        // The order alternates, so that whichever loop of a pair a drifting machine favours,
        // it favours each side in half of the rounds.
        rig::LatencyStats a;
        Loaded w;
        if (round % 2 == 1) {
            a = rig::RunControllerLoop(config.transactions);
            w = LoopWithClients(server, config.transactions, config.clients);
        } else {
            w = LoopWithClients(server, config.transactions, config.clients);
            a = rig::RunControllerLoop(config.transactions);
        }
        ratios.push_back(w.rate_hz / a.rate_hz);
        slowest_events = std::min(slowest_events, w.events_per_client_s);
        std::snprintf(line, sizeof line, "%-6d %14.0f %14.0f %8.3f %18.1f\n", round, a.rate_hz,
                      w.rate_hz, w.rate_hz / a.rate_hz, w.events_per_client_s);
        text += line;
    }
    server.Stop();
    const auto median = [](std::vector<double> v) {
        std::sort(v.begin(), v.end());
        return v[v.size() / 2];
    };
    std::snprintf(line, sizeof line,
                  "gantry loop (kAccelerated, %d transactions) with %d /events clients over the "
                  "loop alone: %.3f (the median round's; goal >= 0.95); slowest client %.1f "
                  "events/s (goal >= 10)\n",
                  config.transactions, config.clients, median(ratios), slowest_events);
    text += line;
    return text;
}

}  // namespace sistr::cli
