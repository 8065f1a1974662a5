// sistr report RUN... --out DIR: one HTML page with every figure embedded (report.html), the
// figures as PNG and the numbers as CSV and JSON: the seed paper's Fig. 6 range histograms and
// statistics, each run's gantry tracking, scans and conditions (reports/report.hpp).
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "run_source.hpp"
#include "sistr/reports/report.hpp"

namespace sistr::cli {

Command AddReportCommand(CLI::App& app) {
    auto* command =
        app.add_subcommand("report", "HTML report of recordings: ranges, tracking, conditions");
    struct Arguments {
        std::vector<std::string> runs;
        std::string out;
        std::string beams;
        std::string store;
    };
    auto args = std::make_shared<Arguments>();
    command
        ->add_option("RUN", args->runs,
                     "Recording directories, or runs of the native store (id or name)")
        ->required();
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    command->add_option("--out", args->out, "Report directory to write")->required();
    command->add_option("--beams", args->beams,
                        "Beams to gather, FIRST-LAST (default: within 1 deg of the middle beam)");
    return {
        command, [args]() {
            reports::ReportOptions options;
            if (!args->beams.empty()) options.beams = reports::ParseBeamSpan(args->beams);
            std::vector<RunSource> sources;
            std::vector<std::filesystem::path> runs;
            for (const std::string& run : args->runs) {
                sources.emplace_back(run, args->store);
                runs.push_back(sources.back().Dir());
            }
            const std::filesystem::path out = args->out;
            const reports::Report report = reports::WriteReport(runs, out, options);
            for (const reports::RunReport& run : report.runs) {
                if (run.ranges) {
                    const reports::RangeStatistics& r = *run.ranges;
                    std::printf(
                        "%-32s beams %d-%d: n %zu, mean %.2f cm, sd %.2f cm, no return %.1f %%\n",
                        r.name.c_str(), r.beam_first, r.beam_last, r.ranges_m.size(),
                        r.mean_m * 100.0, r.sd_m * 100.0, 100.0 * r.NoReturnFraction());
                }
                for (const std::string& note : run.notes) {
                    std::printf("%-32s %s\n", run.conditions.name.c_str(), note.c_str());
                }
            }
            std::cout << "report: " << (out / report.html).string() << " (" << report.files.size()
                      << " files in " << out.string() << ")\n";
            return kExitOk;
        }};
}

}  // namespace sistr::cli
