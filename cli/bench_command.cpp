// sistr bench loop: the gantry loop's rate and latency against a bare libmodbus loop of the same
// transaction, and a sustained wall-clock loop, measured in one run; sistr bench console: the
// same loop watched by the operator's console and its clients against it alone.
#include <iostream>

#include "commands.hpp"
#include "console_load_bench.hpp"
#include "sistr/rig/loop_benchmark.hpp"

namespace sistr::cli {

Command AddBenchCommand(CLI::App& app) {
    auto* command = app.add_subcommand("bench", "Benchmarks (printed as tables with ratios)");
    auto* loop = command->add_subcommand("loop", "Controller loop vs bare libmodbus over loopback");
    auto* watched = command->add_subcommand(
        "console", "Controller loop with the operator's console and its clients vs alone");
    command->require_subcommand(1);
    struct Arguments {
        int transactions = 20000;
        double wall_seconds = 5.0;
        double wall_rate_hz = 1000.0;
    };
    auto args = std::make_shared<Arguments>();
    auto console_args = std::make_shared<ConsoleLoadBenchConfig>();
    watched->add_option("--transactions", console_args->transactions, "Transactions per loop")
        ->check(CLI::Range(100, 10000000));
    watched->add_option("--clients", console_args->clients, "Event streams attached")
        ->check(CLI::Range(1, 64));
    watched->add_option("--rounds", console_args->rounds, "Alone / watched pairs")
        ->check(CLI::Range(1, 100));
    loop->add_option("--transactions", args->transactions, "Transactions per accelerated loop")
        ->check(CLI::Range(100, 10000000));
    loop->add_option("--wall-seconds", args->wall_seconds, "Length of the wall-clock loop, s")
        ->check(CLI::Range(0.1, 600.0));
    loop->add_option("--wall-rate", args->wall_rate_hz, "Rate of the wall-clock loop, Hz")
        ->check(CLI::Range(1.0, 10000.0));
    return {command, [args, console_args, watched]() {
                if (watched->parsed()) {
                    std::cout << RunConsoleLoadBench(*console_args);
                    return kExitOk;
                }
                const rig::LoopBenchmarkReport report = rig::RunLoopBenchmark(
                    args->transactions, args->wall_seconds, args->wall_rate_hz);
                std::cout << rig::FormatLoopBenchmark(report);
                return kExitOk;
            }};
}

}  // namespace sistr::cli
