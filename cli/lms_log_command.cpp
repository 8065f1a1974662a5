// sistr lms-log (--tcp HOST:PORT | --device PATH) [--scans N] [--out scans.csv]: log a real or
// emulated LMS200 to the recording format's scans.csv layout and print the link's counters.
#include <chrono>
#include <cmath>
#include <fstream>
#include <iostream>
#include <optional>
#include <thread>

#include "commands.hpp"
#include "lms_cli_options.hpp"
#include "signals.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/sensor/lms_logger.hpp"

namespace sistr::cli {

sensor::LmsVariant ParseLmsVariant(const std::string& fov_res, const std::string& units) {
    const auto slash = fov_res.find('/');
    sensor::LmsVariant v;
    try {
        if (slash == std::string::npos) throw std::invalid_argument("no slash");
        v.fov_deg = std::stoi(fov_res.substr(0, slash));
        v.resolution_cdeg =
            static_cast<int>(std::lround(std::stod(fov_res.substr(slash + 1)) * 100.0));
    } catch (const std::exception&) {
        throw Error("--variant: expected FOV/RESOLUTION such as 180/0.5, got '" + fov_res + "'");
    }
    v.millimetres = units == "mm";
    if (!v.Valid())
        throw Error("--variant " + fov_res +
                    ": the LMS200 has 180/0.5, 180/1, 100/0.25, 100/0.5, 100/1");
    return v;
}

void WaitForStopRequest() {
    while (!StopRequested()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
}

Command AddLmsLogCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("lms-log", "Log scans from a SICK LMS200 (serial device or TCP)");
    struct Arguments {
        std::string tcp;
        std::string device;
        std::uint64_t scans = 100;
        std::string out;
        int baud = 500000;
        std::string variant = "180/0.5";
        std::string units = "mm";
    };
    auto args = std::make_shared<Arguments>();
    auto* tcp = command->add_option("--tcp", args->tcp,
                                    "HOST:PORT of a serial-to-Ethernet converter or emulator");
    command->add_option("--device", args->device, "Serial device path, e.g. /dev/ttyUSB0")
        ->excludes(tcp);
    command->add_option("--scans", args->scans, "Number of scans to log (0: until Ctrl-C)");
    command->add_option("--out", args->out, "scans.csv to write (header t,r0,...)");
    command->add_option("--baud", args->baud, "Session baud rate")
        ->check(CLI::IsMember({9600, 19200, 38400, 500000}));
    command->add_option("--variant", args->variant, "FOV/RESOLUTION, e.g. 180/0.5");
    command->add_option("--units", args->units, "mm or cm")->check(CLI::IsMember({"mm", "cm"}));
    return {command, [args]() {
                if (args->tcp.empty() == args->device.empty())
                    throw Error("lms-log: give one of --tcp HOST:PORT or --device PATH");
                sensor::LmsLoggerConfig config;
                config.endpoint = args->tcp.empty() ? sensor::LmsEndpoint::Serial(args->device)
                                                    : sensor::LmsEndpoint::Tcp(args->tcp);
                config.baud = args->baud;
                config.variant = ParseLmsVariant(args->variant, args->units);
                config.anchor = sensor::LmsAnchor::AtFirstArrival();
                std::optional<recording::CsvWriter> csv;
                if (!args->out.empty()) {
                    std::string header = "t";
                    for (int i = 0; i < config.variant.BeamCount(); ++i)
                        header += ",r" + std::to_string(i);
                    csv.emplace(args->out, header);
                }
                sensor::LmsLogger logger(config);
                static sensor::LmsLogger* g_logger = nullptr;
                g_logger = &logger;
                InstallStopHandlers([] {
                    if (g_logger != nullptr) g_logger->Stop();
                });
                try {
                    const auto& handshake = logger.Handshake();
                    std::cout << "lms-log: " << handshake.type << " at " << handshake.baud
                              << " baud on " << config.endpoint.Name()
                              << (handshake.real_time_indices ? ", real-time indices on" : "")
                              << std::endl;
                    const auto end = logger.Run(
                        [&](const sensor::MeasuredScan& scan, const sensor::LmsScanInfo&) {
                            if (!csv) return;
                            recording::CsvRow row;
                            row.Number(scan.t_s);
                            for (const std::uint16_t v : scan.values)
                                row.Integer(sensor::RecordedRange(v));
                            csv->Write(row);
                        },
                        args->scans, 5.0);
                    if (end == sensor::LmsRunEnd::kSilent)
                        std::cerr << "lms-log: the unit went silent\n";
                } catch (const sensor::LmsError& e) {
                    g_logger = nullptr;
                    std::cerr << "sistr lms-log: " << e.what() << '\n';
                    return kExitIncomplete;
                }
                g_logger = nullptr;
                if (csv) csv->Close();
                const auto c = logger.Counters();
                std::cout << "lms-log: " << c.scans << " scans, " << c.dropped_scans << " dropped, "
                          << c.stream.crc_failures << " CRC failures, " << c.stream.bad_lengths
                          << " bad lengths, " << c.stream.garbage_bytes << " garbage bytes, "
                          << c.malformed_scans << " malformed" << std::endl;
                return kExitOk;
            }};
}

}  // namespace sistr::cli
