#include "sistr/landing/landing_zone_run.hpp"

#include "sistr/core/number_format.hpp"
#include "sistr/recording/ply_points.hpp"
#include "sistr/recording/recording_metadata.hpp"

namespace sistr::landing {
namespace {

namespace fs = std::filesystem;

LandingZoneRun AnalyseMap(const fs::path& ply, const LandingZoneOptions& options,
                          const fs::path& out_dir) {
    LandingZoneConfig config = options.config;
    std::string rule = "given";
    if (!config.cell_m) {
        config.cell_m = config.platform.rotor_diameter_m / options.map_cells_per_rotor;
        rule = "rotor / " + Fixed(options.map_cells_per_rotor, 0);
    }
    LandingZoneEntry entry;
    entry.title = ply.filename().string();
    entry.dir = out_dir;
    entry.points_w = recording::ReadPlyPoints(ply);
    entry.zone = FindLandingZone(entry.points_w, config);
    entry.result = MakeLandingZoneResult(entry.zone, entry.points_w.size(), rule, ply.string());
    LandingZoneRun run;
    run.entries.push_back(std::move(entry));
    return run;
}

LandingZoneRun AnalyseRecording(const fs::path& recording_dir, const LandingZoneOptions& options,
                                const fs::path& out_dir) {
    const LandingZoneConfig& config = options.config;
    LandingZoneRun run;
    // The flatness check judges a scan by the platform's own limits over the rotor's width.
    run.flatness.half_width_m = 0.5 * config.platform.rotor_diameter_m;
    run.flatness.max_slope_deg = config.platform.max_slope_deg;
    run.flatness.max_residual_m = config.platform.max_roughness_m;
    const std::string rule = config.cell_m ? "given" : "eq. (6)";
    const RecordingPointCloud cloud = ReadRecordingPointCloud(recording_dir);
    // The run's own name (a store run is exported to a temporary directory).
    const std::string name = recording::ReadRecordingMetadata(recording_dir).name;
    std::vector<double> splits = options.split_at_s;
    if (options.split_at_events) {
        for (double t : ObscurantEventTimes(recording_dir)) splits.push_back(t);
    }
    std::vector<std::pair<LandingPass, fs::path>> passes;
    passes.emplace_back(AnalyseLandingPass(cloud, config, run.flatness, name), out_dir);
    if (!splits.empty()) {
        const auto parts = SplitAtTimes(cloud, splits);
        for (std::size_t k = 0; k < parts.size(); ++k) {
            const std::string label = name + " pass " + std::to_string(k + 1);
            passes.emplace_back(AnalyseLandingPass(parts[k], config, run.flatness, label),
                                out_dir / ("pass-" + std::to_string(k + 1)));
        }
    }
    for (auto& [pass, dir] : passes) {
        LandingZoneEntry entry;
        entry.title =
            pass.label + " (t " + Fixed(pass.t_from_s, 1) + "-" + Fixed(pass.t_to_s, 1) + " s)";
        entry.dir = dir;
        entry.points_w = pass.cloud.AllPoints();
        entry.result = MakeLandingZoneResult(pass, rule, recording_dir.string());
        entry.pass = std::move(pass);
        run.entries.push_back(std::move(entry));
    }
    return run;
}

}  // namespace

std::optional<fs::path> PlyMapOf(const fs::path& input) {
    if (fs::is_regular_file(input)) return input;
    if (fs::is_directory(input) && fs::exists(input / "map.ply")) return input / "map.ply";
    return std::nullopt;
}

LandingZoneRun IdentifyAndWrite(const fs::path& input, const LandingZoneOptions& options,
                                const fs::path& out_dir) {
    fs::create_directories(out_dir);
    const std::optional<fs::path> ply = PlyMapOf(input);
    LandingZoneRun run =
        ply ? AnalyseMap(*ply, options, out_dir) : AnalyseRecording(input, options, out_dir);
    for (const LandingZoneEntry& entry : run.entries) {
        fs::create_directories(entry.dir);
        WriteLandingZoneJson(entry.result, entry.dir / "landing_zone.json");
        if (entry.pass) WriteScanFlatnessCsv(*entry.pass, entry.dir / "scan_flatness.csv");
    }
    return run;
}

}  // namespace sistr::landing
