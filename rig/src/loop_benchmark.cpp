#include "sistr/rig/loop_benchmark.hpp"

#include <modbus.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <thread>
#include <vector>

#include "sistr/core/error.hpp"
#include "sistr/rig/drive_emulator_server.hpp"
#include "sistr/rig/gantry_controller.hpp"
#include "sistr/rig/register_map.hpp"

namespace sistr::rig {
namespace {

using Clock = std::chrono::steady_clock;

double Microseconds(Clock::duration d) {
    return std::chrono::duration<double, std::micro>(d).count();
}

LatencyStats Summarise(std::vector<double> latencies_us, double total_s) {
    LatencyStats stats;
    stats.count = latencies_us.size();
    if (latencies_us.empty()) return stats;
    std::sort(latencies_us.begin(), latencies_us.end());
    const auto at = [&](double q) {
        const auto i =
            static_cast<std::size_t>(std::ceil(q * static_cast<double>(latencies_us.size()))) - 1;
        return latencies_us[std::min(i, latencies_us.size() - 1)];
    };
    stats.rate_hz = static_cast<double>(latencies_us.size()) / total_s;
    stats.p50_us = at(0.50);
    stats.p99_us = at(0.99);
    stats.max_us = latencies_us.back();
    return stats;
}

void SetNoDelay(int fd, bool on) {
    const int flag = on ? 1 : 0;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &flag, sizeof(flag));
}

// (a): one libmodbus server thread on a plain mapping, one client, back-to-back function 23.
LatencyStats BareLibmodbusLoop(int transactions, bool no_delay) {
    modbus_t* server = modbus_new_tcp("127.0.0.1", 0);
    int listen_fd = server != nullptr ? modbus_tcp_listen(server, 1) : -1;
    const RegisterLayout layout;  // the default map, as the controller loop uses it
    modbus_mapping_t* mapping = modbus_mapping_new(0, 0, layout.MapEnd(), 0);
    if (listen_fd < 0 || mapping == nullptr) {
        throw Error(std::string("loop benchmark: cannot set up the bare server: ") +
                    modbus_strerror(errno));
    }
    sockaddr_in address{};
    socklen_t length = sizeof(address);
    getsockname(listen_fd, reinterpret_cast<sockaddr*>(&address), &length);
    const int port = ntohs(address.sin_port);
    std::thread serving([&] {
        if (modbus_tcp_accept(server, &listen_fd) < 0) return;
        SetNoDelay(modbus_get_socket(server), no_delay);
        std::uint8_t query[MODBUS_TCP_MAX_ADU_LENGTH];
        for (;;) {
            const int rc = modbus_receive(server, query);
            if (rc > 0) {
                if (modbus_reply(server, query, rc, mapping) < 0) break;
            } else if (rc < 0) {
                break;  // the client closed
            }
        }
    });
    modbus_t* client = modbus_new_tcp("127.0.0.1", port);
    const bool connected = client != nullptr && modbus_connect(client) == 0;
    std::vector<double> latencies;
    double total_s = 0.0;
    int failures = 0;
    if (connected) {
        SetNoDelay(modbus_get_socket(client), no_delay);
        std::array<std::uint16_t, regs::kCyclicCount> command{};
        std::array<std::uint16_t, regs::kStatusCount> status{};
        latencies.reserve(static_cast<std::size_t>(transactions));
        const auto start = Clock::now();
        for (int k = 0; k < transactions; ++k) {
            command[0] = static_cast<std::uint16_t>(k);
            const auto t0 = Clock::now();
            const int rc = modbus_write_and_read_registers(
                client, layout.CommandAddress(regs::kCyclicOffset), regs::kCyclicCount,
                command.data(), layout.status_base, regs::kStatusCount, status.data());
            latencies.push_back(Microseconds(Clock::now() - t0));
            if (rc != regs::kStatusCount) ++failures;
        }
        total_s = std::chrono::duration<double>(Clock::now() - start).count();
    }
    const std::string reason = modbus_strerror(errno);
    if (client != nullptr) {
        modbus_close(client);
        modbus_free(client);
    }
    if (!connected) shutdown(listen_fd, SHUT_RDWR);  // lets the accept return
    serving.join();
    close(listen_fd);
    modbus_close(server);
    modbus_free(server);
    modbus_mapping_free(mapping);
    if (!connected || failures > 0) {
        throw Error("loop benchmark: the bare libmodbus loop failed (" + std::to_string(failures) +
                    " failed transactions): " + reason);
    }
    return Summarise(std::move(latencies), total_s);
}

// Swings x by 0.1 m and yaw by 0.1 rad around home: the drives really move.
Trajectory BenchTrajectory(double duration_s, double rate_hz) {
    const Pose home = DriveEmulatorConfig{}.home;
    Trajectory trajectory;
    const auto samples = static_cast<int>(std::lround(duration_s * rate_hz));
    for (int k = 0; k <= samples; ++k) {
        const double t = k / rate_hz;
        Pose pose = home;
        pose[Axis::kX] += 0.1 * std::sin(0.5 * t);
        pose[Axis::kYaw] += 0.1 * std::sin(0.5 * t);
        trajectory.push_back({t, pose});
    }
    return trajectory;
}

// Runs the controller against a fresh in-process emulator; the sink stamps every sample.
std::vector<Clock::time_point> TimedRun(
    const ControllerConfig& config, int cycles,
    const std::function<void(const GantrySample&)>& observer = {}) {
    DriveEmulatorServer server(DriveEmulatorConfig{});
    server.Start();
    RigEndpoint endpoint;
    endpoint.port = server.Port();
    GantryController controller(endpoint, config);
    std::vector<Clock::time_point> stamps;
    stamps.reserve(static_cast<std::size_t>(cycles));
    const RunOutcome outcome =
        controller.Run(BenchTrajectory((cycles - 1) / config.rate_hz, config.rate_hz),
                       [&](const GantrySample& sample) {
                           stamps.push_back(Clock::now());
                           if (observer) observer(sample);
                       });
    if (outcome.status != RunStatus::kCompleted) {
        throw Error("loop benchmark: controller run failed: " + outcome.message);
    }
    return stamps;
}

LatencyStats ControllerLoop(int transactions,
                            const std::function<void(const GantrySample&)>& observer = {}) {
    ControllerConfig config;
    config.clock = ClockMode::kAccelerated;
    const std::vector<Clock::time_point> stamps = TimedRun(config, transactions + 1, observer);
    std::vector<double> cycle_us;
    for (std::size_t k = 1; k < stamps.size(); ++k)
        cycle_us.push_back(Microseconds(stamps[k] - stamps[k - 1]));
    return Summarise(std::move(cycle_us),
                     std::chrono::duration<double>(stamps.back() - stamps.front()).count());
}

WallLoopStats WallLoop(double seconds, double rate_hz) {
    ControllerConfig config;
    config.clock = ClockMode::kWall;
    config.rate_hz = rate_hz;
    const int cycles = static_cast<int>(std::lround(seconds * rate_hz)) + 1;
    const std::vector<Clock::time_point> stamps = TimedRun(config, cycles);
    WallLoopStats stats;
    stats.target_hz = rate_hz;
    stats.cycles = stamps.size();
    stats.duration_s = std::chrono::duration<double>(stamps.back() - stamps.front()).count();
    stats.achieved_hz = static_cast<double>(stamps.size() - 1) / stats.duration_s;
    const double period_us = 1e6 / rate_hz;
    std::vector<double> jitter_us;
    for (std::size_t k = 1; k < stamps.size(); ++k) {
        jitter_us.push_back(std::abs(Microseconds(stamps[k] - stamps[k - 1]) - period_us));
        if (Microseconds(stamps[k] - stamps[0]) > (static_cast<double>(k) + 1.0) * period_us) {
            ++stats.missed_deadlines;
        }
    }
    const LatencyStats summary = Summarise(std::move(jitter_us), stats.duration_s);
    stats.p99_jitter_us = summary.p99_us;
    stats.max_jitter_us = summary.max_us;
    return stats;
}

}  // namespace

LoopBenchmarkReport RunLoopBenchmark(int transactions, double wall_seconds, double wall_rate_hz) {
    if (transactions < 2) throw Error("loop benchmark: transactions must be >= 2");
    LoopBenchmarkReport report;
    report.bare = BareLibmodbusLoop(transactions, true);
    report.bare_nagle = BareLibmodbusLoop(transactions, false);
    report.controller = ControllerLoop(transactions);
    report.controller_over_bare = report.controller.rate_hz / report.bare.rate_hz;
    report.wall = WallLoop(wall_seconds, wall_rate_hz);
    return report;
}

LatencyStats RunControllerLoop(int transactions,
                               const std::function<void(const GantrySample&)>& observer) {
    if (transactions < 2) throw Error("loop benchmark: transactions must be >= 2");
    return ControllerLoop(transactions, observer);
}

std::string FormatLoopBenchmark(const LoopBenchmarkReport& report) {
    std::string text;
    char line[256];
    const auto row = [&](const char* name, const LatencyStats& s) {
        std::snprintf(line, sizeof(line), "%-44s %8zu %10.0f %8.1f %8.1f %8.1f\n", name, s.count,
                      s.rate_hz, s.p50_us, s.p99_us, s.max_us);
        text += line;
    };
    std::snprintf(line, sizeof(line), "%-44s %8s %10s %8s %8s %8s\n",
                  "loop (loopback TCP, fc 23 15w/29r)", "n", "per s", "p50 us", "p99 us", "max us");
    text += line;
    row("(a) bare libmodbus, TCP_NODELAY", report.bare);
    row("(a') bare libmodbus, Nagle on", report.bare_nagle);
    row("(b) GantryController kAccelerated + emulator", report.controller);
    std::snprintf(line, sizeof(line), "(b)/(a) rate ratio: %.3f (goal >= 0.9)\n",
                  report.controller_over_bare);
    text += line;
    const WallLoopStats& w = report.wall;
    std::snprintf(
        line, sizeof(line),
        "(c) kWall at %.0f Hz for %.2f s: %zu cycles, %.1f Hz achieved, jitter p99 %.1f us "
        "max %.1f us, %zu missed deadlines\n",
        w.target_hz, w.duration_s, w.cycles, w.achieved_hz, w.p99_jitter_us, w.max_jitter_us,
        w.missed_deadlines);
    text += line;
    return text;
}

}  // namespace sistr::rig
