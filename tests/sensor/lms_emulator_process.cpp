// lms_emulator_process (--pty | --tcp PORT) [--baud B] [--variant FOV/RES_DEG] [--cm]: the LMS200
// emulator with the demo scan source in a process of its own, for the tests that drive it
// from another process. Prints "lms emulator: pty PATH" or "lms emulator: tcp 127.0.0.1:PORT"
// and serves until SIGTERM / SIGINT.
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include "sistr/sensor/lms_demo_source.hpp"
#include "sistr/sensor/lms_emulator.hpp"

namespace {
volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }
}  // namespace

int main(int argc, char** argv) {
    using namespace sistr::sensor;
    bool pty = false;
    int port = 0;
    LmsEmulatorConfig config;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        const auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (arg == "--pty")
            pty = true;
        else if (arg == "--tcp")
            port = std::atoi(next().c_str());
        else if (arg == "--baud")
            config.device.power_on_baud = std::atoi(next().c_str());
        else if (arg == "--cm")
            config.device.variant.millimetres = false;
        else if (arg == "--variant") {
            const std::string v = next();
            const auto slash = v.find('/');
            config.device.variant.fov_deg = std::atoi(v.substr(0, slash).c_str());
            config.device.variant.resolution_cdeg =
                static_cast<int>(std::atof(v.substr(slash + 1).c_str()) * 100.0 + 0.5);
        } else {
            std::cerr << "unknown argument " << arg << '\n';
            return 1;
        }
    }
    std::signal(SIGTERM, OnSignal);
    std::signal(SIGINT, OnSignal);
    LmsDemoSource source;
    LmsEmulator emulator(source, config);
    if (pty) {
        std::cout << "lms emulator: pty " << emulator.StartPty() << std::endl;
    } else {
        std::cout << "lms emulator: tcp 127.0.0.1:" << emulator.StartTcp(port) << std::endl;
    }
    while (g_stop == 0) ::pause();
    emulator.Stop();
    const LmsEmulatorCounters c = emulator.Counters();
    std::cout << "lms emulator: measured " << c.scans_measured << " sent " << c.scans_sent
              << " skipped " << c.scans_skipped << " naks " << c.naks << std::endl;
    return 0;
}
