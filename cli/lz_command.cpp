// sistr lz MAP_OR_RECORDING --rotor-diameter 2.0 --out DIR: the seed paper's safe landing zone
// (section 2.2, Fig. 3): the six panels as PNG, DIR/landing_zone.json and landing_zone.html.
// A map is a PLY file or a directory holding map.ply; a recording (directory or store run) is
// projected into a point cloud first (its scene is never read) and also gets the per-scan
// flatness check of the field test (section 5, Fig. 8); --split-at-events / --split-at T makes
// one pass per stretch of the recording (clear air, then smoke), each in DIR/pass-N/. The
// analysis is landing/landing_zone_run.hpp, the page reports/landing_zone_page.hpp.
#include <iostream>
#include <map>
#include <optional>

#include "commands.hpp"
#include "run_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/landing/landing_zone_run.hpp"
#include "sistr/reports/landing_zone_page.hpp"

namespace sistr::cli {
namespace {

namespace fs = std::filesystem;

// The console line of one map or pass.
std::string Summary(const landing::LandingZoneEntry& entry) {
    const landing::LandingSite& s = entry.result.site;
    if (!entry.pass) {
        return s.found ? "landing site at " + Fixed(s.x_m, 3) + ", " + Fixed(s.y_m, 3) +
                             " m: slope " + Fixed(s.slope_deg, 2) + " deg, roughness " +
                             Fixed(s.roughness_m * 100, 1) + " cm, margin " + Fixed(s.margin_m, 2) +
                             " m"
                       : s.reason;
    }
    const landing::LandingPass& pass = *entry.pass;
    return entry.title + ": " + std::to_string(pass.FlatScans()) + " of " +
           std::to_string(pass.flatness.size()) + " scans flat; " +
           (s.found
                ? "landing site at " + Fixed(s.x_m, 3) + ", " + Fixed(s.y_m, 3) + " m, slope " +
                      Fixed(s.slope_deg, 2) + " deg, roughness " + Fixed(s.roughness_m * 100, 1) +
                      " cm, margin " + Fixed(s.margin_m, 2) + " m"
                : s.reason) +
           "; hover scan " + (pass.flatness[pass.hover_scan].flat ? "flat" : "not flat") +
           ", obstacles left: " + reports::SideObstaclesText(pass.hover_left) +
           ", right: " + reports::SideObstaclesText(pass.hover_right);
}

}  // namespace

Command AddLzCommand(CLI::App& app) {
    auto* command = app.add_subcommand(
        "lz", "Safe landing zone from a map or a recording (seed paper Fig. 3 and Fig. 8)");
    struct Arguments {
        std::string input, out, store;
        landing::LandingZoneOptions options;
        double cell_m = 0.0;
    };
    auto args = std::make_shared<Arguments>();
    command
        ->add_option("MAP_OR_RECORDING", args->input,
                     "map.ply (or a directory holding it), a recording directory, or a run of the "
                     "native store")
        ->required();
    command->add_option("--out", args->out, "Directory to write")->required();
    command
        ->add_option("--rotor-diameter", args->options.config.platform.rotor_diameter_m,
                     "Rotor diameter (m; SR100: 2.0)")
        ->capture_default_str();
    command->add_option(
        "--cell-size", args->cell_m,
        "Grid cell (m); default: eq. (6) from a recording's scanner, rotor / 40 for a map");
    command
        ->add_option("--max-slope-deg", args->options.config.platform.max_slope_deg,
                     "Steepest landing plane (deg)")
        ->capture_default_str();
    command
        ->add_option("--max-roughness", args->options.config.platform.max_roughness_m,
                     "Largest height off the landing plane under the rotor disc (m)")
        ->capture_default_str();
    command
        ->add_option("--slope-weight", args->options.config.platform.slope_weight,
                     "Cost weight of slope")
        ->capture_default_str();
    command
        ->add_option("--roughness-weight", args->options.config.platform.roughness_weight,
                     "Cost weight of roughness")
        ->capture_default_str();
    command
        ->add_option(
            "--clearance-weight", args->options.config.platform.clearance_weight,
            "Cost weight of being near a hazard, among sites of equal margin (0: the paper's cost "
            "alone)")
        ->capture_default_str();
    command
        ->add_option("--fill-radius", args->options.config.fill_radius_m,
                     "Interpolation reach from a measured cell (m)")
        ->capture_default_str();
    command
        ->add_option("--cell-height", args->options.config.cell_height,
                     "What a cell of several points holds: mean (default) or median (ignores stray "
                     "smoke returns)")
        ->transform(CLI::CheckedTransformer(std::map<std::string, landing::CellHeight>{
            {"mean", landing::CellHeight::kMean}, {"median", landing::CellHeight::kMedian}}));
    command->add_flag("--paper-stride", args->options.config.paper_stride,
                      "Fit planes every 1/8 rotor diameter, not every cell");
    command->add_option("--split-at", args->options.split_at_s,
                        "A recording: start a new pass at this time (s); repeatable");
    command->add_flag("--split-at-events", args->options.split_at_events,
                      "A recording: start a new pass wherever its run.events change the air (sistr "
                      "run's obscurant steps)");
    command->add_option("--store", args->store,
                        "Store to find runs in (default: $SISTR_STORE, else runs.sqlite)");
    return {command, [args]() {
                landing::LandingZoneOptions options = args->options;
                if (!(options.config.platform.rotor_diameter_m > 0.0)) {
                    throw Error("--rotor-diameter: must be > 0 m, got " +
                                std::to_string(options.config.platform.rotor_diameter_m));
                }
                if (args->cell_m != 0.0) options.config.cell_m = args->cell_m;
                const fs::path out = args->out;
                // A store run is exported to a temporary directory while the analysis reads it.
                std::optional<RunSource> source;
                if (!landing::PlyMapOf(args->input)) source.emplace(args->input, args->store);
                const landing::LandingZoneRun run = landing::IdentifyAndWrite(
                    source ? source->Dir() : fs::path(args->input), options, out);
                reports::WriteLandingZonePage(run, out, fs::path(args->input).filename().string());
                for (const landing::LandingZoneEntry& entry : run.entries)
                    std::cout << Summary(entry) << '\n';
                std::cout << "wrote " << (out / "landing_zone.json").string() << " and "
                          << (out / "landing_zone.html").string() << '\n';
                return kExitOk;
            }};
}

}  // namespace sistr::cli
