// sistr map RECORDING --out DIR: the scan alignment of the seed paper's eqs. 1-5 on a
// recording's encoder poses and scans (mapping/include/sistr/mapping/map_and_write.hpp);
// writes DIR/poses.csv, map.ply, elevation.png, elevation.tiff, map.json and the page map.html
// with its two figures (docs/mapping.md).
#include <algorithm>
#include <cstdio>
#include <iostream>

#include "commands.hpp"
#include "map_options.hpp"
#include "run_source.hpp"
#include "sistr/mapping/map_and_write.hpp"
#include "sistr/reports/map_report.hpp"

namespace sistr::cli {
namespace {

void PrintSummary(const mapping::MapResult& r, const std::filesystem::path& out) {
    const mapping::AlignmentSummary& a = r.alignment;
    for (const std::string& warning : a.warnings) std::cerr << "warning: " << warning << "\n";
    std::printf(
        "%zu scans aligned in %.2f s (%.0f scans/s; pair search %.2f s, association %.2f s, "
        "optimisation %.2f s), %zu iterations, %s\n",
        a.scans, a.timing.total_s, static_cast<double>(a.scans) / std::max(a.timing.total_s, 1e-9),
        a.timing.pair_search_s, a.timing.association_s, a.timing.optimisation_s,
        a.iterations.size(), a.converged ? "converged" : "not converged (max iterations)");
    if (const auto& e = r.evaluation.pose_error_vs_encoders) {
        std::printf("pose RMS error: before %.4f m, after %.4f m\n", e->before.rms_translation_m,
                    e->after.rms_translation_m);
    }
    if (const auto& e = r.evaluation.map_error_vs_scene) {
        std::printf("map error (RMS / p95): before %.4f / %.4f m, after %.4f / %.4f m\n",
                    e->before.rms_m, e->before.p95_m, e->after.rms_m, e->after.p95_m);
    }
    std::cout << "map: " << out.string() << " (report: " << (out / r.files.report).string()
              << ")\n";
}

}  // namespace

Command AddMapCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "map", "Align a recording's scans (seed paper eqs. 1-5): poses, point cloud, elevation");
    struct Arguments {
        std::string run, store, out;
        MapOptions map;
        double cell_m = 0.0;
    };
    auto args = std::make_shared<Arguments>();
    command->add_option("RECORDING", args->run, "Recording directory, or a run of the native store")
        ->required();
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    command
        ->add_option("--out", args->out, "Directory to write (created; files in it are replaced)")
        ->required();
    command
        ->add_option("--cell", args->cell_m,
                     "Elevation image cell, m (default 0.02 for 6-DOF, 0.05 planar)")
        ->check(CLI::PositiveNumber);
    AddMapOptions(*command, args->map);
    return {command, [args]() {
                const RunSource source(args->run, args->store);
                const mapping::MapJobOptions options{args->map.Overrides(), args->map.Noise(),
                                                     args->cell_m};
                const mapping::WrittenMap written =
                    mapping::MapAndWrite(source.Dir(), options, args->out);
                reports::WriteMapReport(args->out, written.result, written.elevation_before,
                                        written.elevation_after);
                PrintSummary(written.result, args->out);
                return kExitOk;
            }};
}

}  // namespace sistr::cli
