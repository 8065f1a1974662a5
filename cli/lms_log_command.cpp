// sistr lms-log (--tcp HOST:PORT | --device PATH) [--scans N] [--out scans.csv] [--mean N]
// [--subrange FIRST-LAST] [--partial-scans]: log a real or emulated LMS200 in one of its
// measured-value modes to the recording format's scans.csv layout (every row the variant's full
// width) and print the link's counters.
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
#include "sistr/sensor/lms_measuring_mode.hpp"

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

std::pair<int, int> ParseSubRange(const std::string& first_last) {
    const auto dash = first_last.find('-');
    try {
        if (dash == std::string::npos) throw std::invalid_argument("no dash");
        std::size_t used = 0;
        const int first = std::stoi(first_last.substr(0, dash), &used);
        if (used != dash) throw std::invalid_argument("trailing");
        const int last = std::stoi(first_last.substr(dash + 1), &used);
        if (used != first_last.size() - dash - 1) throw std::invalid_argument("trailing");
        return {first, last};
    } catch (const std::exception&) {
        throw Error("--subrange: expected FIRST-LAST (values counted from 1) such as 1-10, got '" +
                    first_last + "'");
    }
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
        int mean = 0;
        std::string subrange;
        bool partial_scans = false;
        std::string measuring_mode;  // "": keep the unit's
        bool request = false;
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
    command->add_option("--mean", args->mean,
                        "Stream the mean of N consecutive scans (2-250; mode 0x26, or 0x28 "
                        "with --subrange)");
    command->add_option("--subrange", args->subrange,
                        "Stream values FIRST-LAST only (counted from 1; mode 0x27); the other "
                        "beams are recorded as 0");
    command->add_flag("--partial-scans", args->partial_scans,
                      "Stream every mirror sweep's partial scan (mode 0x2A) and merge them");
    command->add_flag("--request", args->request,
                      "Poll the unit scan by scan (30 01, or 36 / 37 / 3F with --mean / "
                      "--subrange) instead of streaming; not with --partial-scans");
    command
        ->add_option("--measuring-mode", args->measuring_mode,
                     "Set the unit's measuring mode: 8m (0x00, to 8.182 m in mm), 16m (0x04, to "
                     "16.374 m), 32m (0x06, to 32.758 m); default: keep the unit's")
        ->check(CLI::IsMember({"8m", "16m", "32m"}));
    return {command, [args]() {
                if (args->tcp.empty() == args->device.empty())
                    throw Error("lms-log: give one of --tcp HOST:PORT or --device PATH");
                sensor::LmsLoggerConfig config;
                config.endpoint = args->tcp.empty() ? sensor::LmsEndpoint::Serial(args->device)
                                                    : sensor::LmsEndpoint::Tcp(args->tcp);
                config.baud = args->baud;
                config.variant = ParseLmsVariant(args->variant, args->units);
                config.anchor = sensor::LmsAnchor::AtFirstArrival();
                const auto [first, last] = args->subrange.empty() ? std::pair<int, int>{0, 0}
                                                                  : ParseSubRange(args->subrange);
                config.output = sensor::MakeOutput(args->mean, first, last, args->partial_scans);
                config.on_request = args->request;
                if (!args->measuring_mode.empty()) {
                    config.measuring_mode = args->measuring_mode == "8m"    ? 0x00
                                            : args->measuring_mode == "16m" ? 0x04
                                                                            : 0x06;
                }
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
                              << ", " << sensor::DescribeOutput(config.output)
                              << (config.on_request ? " on request" : "") << ", measuring mode "
                              << sensor::DescribeMeasuringMode(handshake.config.measuring_mode)
                              << std::endl;
                    const auto end = logger.Run(
                        [&](const sensor::MeasuredScan& scan, const sensor::LmsScanInfo& info) {
                            if (!csv) return;
                            recording::CsvRow row;
                            row.Number(scan.t_s);
                            for (const std::uint16_t v : scan.values)
                                row.Integer(sensor::RecordedRange(v, info.measuring_mode));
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
