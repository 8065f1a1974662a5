// sistr import-carmen FILE --out DIR [--clock-from TIMED]: a CARMEN log (FLASER, ROBOTLASER1,
// ODOM; plain or .gz) as a recording directory (docs/carmen.md), its clock borrowed from a timed
// log of the same run when it has none. The logs are read and converted in full before anything
// is written, so bad input leaves DIR as it was.
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "sistr/recording/carmen_import.hpp"
#include "sistr/recording/carmen_log.hpp"

namespace sistr::cli {

Command AddImportCarmenCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("import-carmen", "Convert a CARMEN laser log to a recording");
    auto file = std::make_shared<std::string>();
    auto out = std::make_shared<std::string>();
    auto clock_from = std::make_shared<std::string>();
    command->add_option("FILE", *file, "CARMEN log (.log or .log.gz)")
        ->required()
        ->check(CLI::ExistingFile);
    command->add_option("--out", *out, "Recording directory to create (absent or empty)")
        ->required();
    command
        ->add_option(
            "--clock-from", *clock_from,
            "A timed log of the same run (ROBOTLASER1 or FLASER) for a log whose clock is "
            "unusable (csail-corrected: mit-cscail.log): its identical scans set the times")
        ->check(CLI::ExistingFile);
    return {command, [file, out, clock_from]() {
                const recording::CarmenLog log = recording::ReadCarmenLog(*file);
                std::optional<recording::CarmenLog> timed;
                recording::CarmenImportOptions options;
                if (!clock_from->empty())
                    options.clock_from = &timed.emplace(recording::ReadCarmenLog(*clock_from));
                const recording::CarmenRecording converted =
                    recording::ConvertCarmenLog(log, options);
                if (converted.clock) {
                    std::cout << "clock: " << converted.clock->anchors.size() << " of "
                              << log.lasers.size() << " scans found in " << converted.clock->source
                              << " (" << converted.clock->ambiguous << " ambiguous), "
                              << converted.clock->SecondsPerRecord() << " s a record\n";
                }
                recording::WriteCarmenRecording(converted, *out);
                std::cout << *out << ": " << converted.scans.Scans() << " scans of "
                          << converted.scans.beams << " beams (" << converted.no_return_beams
                          << " no return), " << converted.gantry.size() << " gantry samples\n";
                return kExitOk;
            }};
}

}  // namespace sistr::cli
