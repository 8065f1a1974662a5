// sistr rig-emulator --port P: the gantry drive emulator as a standalone Modbus TCP server, for
// stock Modbus clients and for testing a controller against it; --command-base, --status-base
// and --position-unit-m serve another rig's register map (docs/register-map.md).
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "signals.hpp"
#include "sistr/rig/drive_emulator_server.hpp"

namespace sistr::cli {
namespace {
rig::DriveEmulatorServer* g_server = nullptr;
void StopServer() {
    if (g_server != nullptr) g_server->RequestStop();
}
}  // namespace

Command AddRigEmulatorCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("rig-emulator", "Serve the emulated gantry drives over Modbus TCP");
    struct Arguments {
        std::string host = "127.0.0.1";
        int port = 5020;
        std::uint64_t seed = 1;
        double watchdog_ms = 200.0;
        std::vector<double> home;
        rig::RegisterLayout layout;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("--port", args->port, "TCP port (0 picks a free one)")
        ->check(CLI::Range(0, 65535));
    command->add_option("--host", args->host,
                        "Address to listen on (default 127.0.0.1: this machine only)");
    command->add_option("--seed", args->seed, "Seed of the encoder noise");
    command->add_option("--watchdog-ms", args->watchdog_ms, "Heartbeat timeout, ms")
        ->check(CLI::PositiveNumber);
    command
        ->add_option("--home", args->home, "Power-on carriage pose x y z roll pitch yaw (m, rad)")
        ->expected(6);
    command
        ->add_option("--command-base", args->layout.command_base,
                     "Address of the command block (default 0)")
        ->check(CLI::Range(0, 65535));
    command
        ->add_option("--status-base", args->layout.status_base,
                     "Address of the status block (default 256 = 0x0100)")
        ->check(CLI::Range(0, 65535));
    command
        ->add_option("--position-unit-m", args->layout.position_unit,
                     "Metres (or radians) per position count (default 1e-6)")
        ->check(CLI::PositiveNumber);
    return {command, [args]() {
                rig::DriveEmulatorConfig config;
                config.seed = args->seed;
                config.layout = args->layout;  // validated by the server
                config.watchdog_s = args->watchdog_ms / 1000.0;
                if (!args->home.empty()) {
                    for (int i = 0; i < kAxisCount; ++i) config.home.values[i] = args->home[i];
                } else {
                    config.home = Pose::FromXyzRpy(2.9, 2.7, 2.0, 0.0, 0.0, 0.0);
                }
                rig::DriveEmulatorServer server(config, args->host, args->port);
                g_server = &server;
                InstallStopHandlers(&StopServer);
                char map[128];
                std::snprintf(map, sizeof(map),
                              "command block at %d, status block at %d, %g m per count",
                              config.layout.command_base, config.layout.status_base,
                              config.layout.position_unit);
                std::cout << "rig emulator listening on " << args->host << ":" << server.Port()
                          << " (Modbus TCP; register map in docs/register-map.md: " << map << ")"
                          << std::endl;
                server.Serve();
                g_server = nullptr;
                std::cout << "rig emulator stopped" << std::endl;
                return kExitOk;
            }};
}

}  // namespace sistr::cli
