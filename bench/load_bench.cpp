// sistr_bench_load [SECONDS [CLIENTS [POLL_HZ]]]: the drive emulator under load. CLIENTS
// (default 8) stock-style Modbus TCP clients each poll the status block (function 3, 29
// registers) at POLL_HZ (default 1000) on the wall clock for SECONDS (default 60) while the
// gantry controller runs its 1 kHz wall-clock loop against the same emulator; then the
// controller's loop as fast as it goes (accelerated clock) under the same load. The same two
// controller loops run unloaded first. Prints every figure and the loaded/unloaded ratios;
// exits 2 when the 1 kHz loop's rate under load falls more than 10 % below its unloaded rate.
#include <modbus.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "sistr/core/statistics.hpp"
#include "sistr/rig/drive_emulator_server.hpp"
#include "sistr/rig/gantry_controller.hpp"
#include "sistr/rig/register_map.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using sistr::rig::ClockMode;
using sistr::rig::ControllerConfig;
using sistr::rig::DriveEmulatorConfig;
using sistr::rig::DriveEmulatorServer;
using sistr::rig::GantryController;
using sistr::rig::GantrySample;
using sistr::rig::RigEndpoint;
using sistr::rig::RunStatus;

double Percentile(std::vector<double> values, double q) {
    return values.empty() ? 0.0 : sistr::LowerQuantile(std::move(values), q);
}

struct LoopFigures {
    std::size_t cycles = 0;
    double seconds = 0.0;
    double rate_hz = 0.0;
    double p50_us = 0.0;  // interval between consecutive cycles
    double p99_us = 0.0;
    double max_us = 0.0;
    std::size_t late = 0;  // intervals longer than two periods (wall clock only)
};

// The controller holding the home pose for `seconds` at `rate_hz` on `clock`.
LoopFigures RunController(int port, ClockMode clock, double rate_hz, double seconds) {
    RigEndpoint endpoint;
    endpoint.port = port;
    ControllerConfig config;
    config.rate_hz = rate_hz;
    config.clock = clock;
    config.watchdog_s = 0.2;
    GantryController controller(endpoint, config);
    const sistr::Pose home = DriveEmulatorConfig{}.home;
    std::vector<Clock::time_point> stamps;
    stamps.reserve(static_cast<std::size_t>(rate_hz * seconds) + 2);
    const auto outcome = controller.Run({{0.0, home}, {seconds, home}}, [&](const GantrySample&) {
        stamps.push_back(Clock::now());
    });
    if (outcome.status != RunStatus::kCompleted) {
        throw std::runtime_error("controller run failed: " + outcome.message);
    }
    LoopFigures f;
    f.cycles = stamps.size();
    f.seconds = std::chrono::duration<double>(stamps.back() - stamps.front()).count();
    f.rate_hz = static_cast<double>(f.cycles - 1) / f.seconds;
    std::vector<double> intervals;
    for (std::size_t k = 1; k < stamps.size(); ++k) {
        intervals.push_back(
            std::chrono::duration<double, std::micro>(stamps[k] - stamps[k - 1]).count());
    }
    f.p50_us = Percentile(intervals, 0.5);
    f.p99_us = Percentile(intervals, 0.99);
    f.max_us = *std::max_element(intervals.begin(), intervals.end());
    if (clock == ClockMode::kWall) {
        const double two_periods_us = 2e6 / rate_hz;
        f.late = static_cast<std::size_t>(std::count_if(
            intervals.begin(), intervals.end(), [&](double us) { return us > two_periods_us; }));
    }
    return f;
}

struct PollerFigures {
    std::size_t polls = 0;
    std::size_t errors = 0;
    std::vector<double> latency_us;
};

// One client polling the status block at `hz` until `stop`.
void Poll(int port, double hz, const std::atomic<bool>& stop, PollerFigures& figures) {
    modbus_t* ctx = modbus_new_tcp("127.0.0.1", port);
    if (ctx == nullptr || modbus_connect(ctx) != 0) {
        ++figures.errors;
        if (ctx != nullptr) modbus_free(ctx);
        return;
    }
    modbus_set_response_timeout(ctx, 1, 0);
    const sistr::rig::RegisterLayout offsets;
    std::uint16_t status[sistr::rig::regs::kStatusCount];
    const auto period =
        std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / hz));
    auto next = Clock::now();
    while (!stop.load()) {
        const auto start = Clock::now();
        if (modbus_read_registers(ctx, offsets.status_base, sistr::rig::regs::kStatusCount,
                                  status) == sistr::rig::regs::kStatusCount) {
            ++figures.polls;
            figures.latency_us.push_back(
                std::chrono::duration<double, std::micro>(Clock::now() - start).count());
        } else {
            ++figures.errors;
        }
        next += period;
        std::this_thread::sleep_until(next);
    }
    modbus_close(ctx);
    modbus_free(ctx);
}

void PrintLoop(const char* what, const LoopFigures& f) {
    std::printf(
        "  %-34s %8zu cycles %7.2f s %9.1f Hz  interval p50 %7.1f us p99 %7.1f us max %8.1f us",
        what, f.cycles, f.seconds, f.rate_hz, f.p50_us, f.p99_us, f.max_us);
    if (f.late > 0 || std::string(what).find("1 kHz") != std::string::npos) {
        std::printf("  late %zu", f.late);
    }
    std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
    const double seconds = argc > 1 ? std::atof(argv[1]) : 60.0;
    const int clients = argc > 2 ? std::atoi(argv[2]) : 8;
    const double poll_hz = argc > 3 ? std::atof(argv[3]) : 1000.0;
    constexpr double kLoopHz = 1000.0;
    constexpr int kFastCycles = 20000;
    try {
        DriveEmulatorConfig config;
        // The pollers, the controller, and room for a closed connection the server has not yet
        // noticed.
        config.max_connections = clients + 4;
        DriveEmulatorServer server(config);
        server.Start();
        const int port = server.Port();
        std::printf(
            "drive emulator on 127.0.0.1:%d; %d clients polling the status block at %.0f Hz "
            "for %.0f s\n",
            port, clients, poll_hz, seconds);
        std::fflush(stdout);

        const double unloaded_s = std::min(seconds, 10.0);
        const LoopFigures wall_alone = RunController(port, ClockMode::kWall, kLoopHz, unloaded_s);
        const LoopFigures fast_alone =
            RunController(port, ClockMode::kAccelerated, kLoopHz, kFastCycles / kLoopHz);

        std::atomic<bool> stop{false};
        std::vector<PollerFigures> pollers(static_cast<std::size_t>(clients));
        std::vector<std::thread> threads;
        const auto load_start = Clock::now();
        for (auto& p : pollers) threads.emplace_back([&, &p = p] { Poll(port, poll_hz, stop, p); });
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // every client connected
        LoopFigures wall_loaded, fast_loaded;
        try {
            wall_loaded = RunController(port, ClockMode::kWall, kLoopHz, seconds);
            fast_loaded =
                RunController(port, ClockMode::kAccelerated, kLoopHz, kFastCycles / kLoopHz);
        } catch (...) {
            stop.store(true);
            for (auto& t : threads) t.join();
            throw;
        }
        stop.store(true);
        for (auto& t : threads) t.join();
        const double load_s = std::chrono::duration<double>(Clock::now() - load_start).count();

        std::printf(
            "\ncontroller loop (one transaction per cycle: function 23, 15 written, 29 read)\n");
        PrintLoop("unloaded, wall clock 1 kHz", wall_alone);
        PrintLoop("loaded, wall clock 1 kHz", wall_loaded);
        PrintLoop("unloaded, accelerated", fast_alone);
        PrintLoop("loaded, accelerated", fast_loaded);

        std::size_t polls = 0, errors = 0;
        std::vector<double> latency;
        std::printf("\npolling clients over %.1f s\n", load_s);
        for (std::size_t i = 0; i < pollers.size(); ++i) {
            const PollerFigures& p = pollers[i];
            polls += p.polls;
            errors += p.errors;
            latency.insert(latency.end(), p.latency_us.begin(), p.latency_us.end());
            std::printf(
                "  client %zu: %8zu polls = %7.1f Hz, %zu errors, latency p50 %6.1f us p99 %7.1f "
                "us\n",
                i + 1, p.polls, static_cast<double>(p.polls) / load_s, p.errors,
                Percentile(p.latency_us, 0.5), Percentile(p.latency_us, 0.99));
        }
        std::printf(
            "  all: %zu polls = %.0f requests/s, %zu errors, latency p50 %.1f us p99 %.1f us\n",
            polls, static_cast<double>(polls) / load_s, errors, Percentile(latency, 0.5),
            Percentile(latency, 0.99));

        const double wall_ratio = wall_loaded.rate_hz / wall_alone.rate_hz;
        const double fast_ratio = fast_loaded.rate_hz / fast_alone.rate_hz;
        std::printf(
            "\nloaded / unloaded loop rate: 1 kHz wall clock %.3f (goal >= 0.9), "
            "accelerated %.3f\n",
            wall_ratio, fast_ratio);
        return wall_ratio >= 0.9 && errors == 0 ? 0 : 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "sistr_bench_load: %s\n", error.what());
        return 1;
    }
}
