// sistr lms-emulator [--tcp PORT | --pty]: a simulated LMS200 (demo scene: a floor 2 m below a
// downward-looking sensor) for the logger and for stock LMS2xx drivers (docs/lms200.md).
#include <iostream>

#include "commands.hpp"
#include "lms_cli_options.hpp"
#include "signals.hpp"
#include "sistr/sensor/lms_demo_source.hpp"
#include "sistr/sensor/lms_emulator.hpp"

namespace sistr::cli {

Command AddLmsEmulatorCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "lms-emulator", "Serve a simulated SICK LMS200 over TCP or a pseudo-terminal");
    struct Arguments {
        int port = -1;
        bool pty = false;
        std::string variant = "180/0.5";
        std::string units = "mm";
        int baud = 9600;
        std::string clock = "wall";
        std::uint64_t seed = 1;
    };
    auto args = std::make_shared<Arguments>();
    auto* tcp =
        command->add_option("--tcp", args->port, "TCP port on 127.0.0.1 (0 picks a free one)")
            ->check(CLI::Range(0, 65535));
    command->add_flag("--pty", args->pty, "Serve on a pseudo-terminal and print its path")
        ->excludes(tcp);
    command->add_option("--variant", args->variant,
                        "FOV/RESOLUTION: 180/0.5, 180/1, 100/0.25, 100/0.5, 100/1");
    command->add_option("--units", args->units, "mm or cm")->check(CLI::IsMember({"mm", "cm"}));
    command->add_option("--baud", args->baud, "Power-on baud rate")
        ->check(CLI::IsMember({9600, 19200, 38400, 500000}));
    command->add_option("--clock", args->clock, "wall or accelerated")
        ->check(CLI::IsMember({"wall", "accelerated"}));
    command->add_option("--seed", args->seed, "Seed of the range noise");
    return {command, [args]() {
                sensor::LmsEmulatorConfig config;
                config.device.variant = ParseLmsVariant(args->variant, args->units);
                config.device.power_on_baud = args->baud;
                config.clock = args->clock == "wall" ? sensor::LmsClockMode::kWall
                                                     : sensor::LmsClockMode::kAccelerated;
                sensor::LmsDemoSource source(2.0, args->seed);
                sensor::LmsEmulator emulator(source, config);
                InstallStopHandlers();
                if (args->pty || args->port < 0) {
                    std::cout << "lms emulator: pty " << emulator.StartPty() << std::endl;
                } else {
                    std::cout << "lms emulator: tcp 127.0.0.1:" << emulator.StartTcp(args->port)
                              << std::endl;
                }
                WaitForStopRequest();
                emulator.Stop();
                const auto c = emulator.Counters();
                std::cout << "lms emulator stopped: " << c.scans_measured << " scans measured, "
                          << c.scans_sent << " sent, " << c.scans_skipped
                          << " skipped (line busy), " << c.naks << " NAKs" << std::endl;
                return kExitOk;
            }};
}

}  // namespace sistr::cli
