// sistr map RECORDING --out DIR: the scan alignment of the seed paper's eqs. 1-5 on a
// recording's encoder poses and scans (mapping/include/sistr/mapping/mapping_run.hpp);
// writes DIR/poses.csv, map.ply, elevation.png, elevation.tiff, map.json and the page map.html
// with its two figures (docs/mapping.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "map_options.hpp"
#include "run_source.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/mapping_evaluation.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/mapping/mapping_run.hpp"
#include "sistr/recording/json_fields.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/reports/map_report.hpp"

namespace sistr::cli {
namespace {

using mapping::MappedRecording;
using nlohmann::json;

json PoseErrorJson(const mapping::PoseError& e) {
    return {{"rms_translation_m", e.rms_translation_m},
            {"rms_x_m", e.rms_xyz_m[0]},
            {"rms_y_m", e.rms_xyz_m[1]},
            {"rms_z_m", e.rms_xyz_m[2]},
            {"rms_rotation_rad", e.rms_rotation_rad}};
}

json MapErrorJson(const mapping::MapError& e) {
    return {{"points", e.points}, {"rms_m", e.rms_m}, {"p95_m", e.p95_m}, {"mean_m", e.mean_m}};
}

// The scene, for evaluation only: the mapper has finished and never saw it.
std::optional<recording::Scene> SceneForEvaluation(const recording::Recording& recording) {
    const recording::RecordingMetadata& m = recording.metadata;
    if (!m.scene_path.empty()) {
        return recording::ReadScene(
            recording::PathInsideRecording(recording.dir, m.scene_path, "scene"));
    }
    if (!m.scene_inline_json.empty())
        return recording::ParseScene(m.scene_inline_json, "recording.json scene");
    return std::nullopt;
}

json Evaluation(const MappedRecording& mapped, const mapping::PositionNoise& noise,
                const std::vector<Eigen::Vector3d>& map_before,
                const std::vector<Eigen::Vector3d>& map_after) {
    json evaluation = json::object();
    if (noise.sigma_m > 0.0) {
        evaluation["pose_error_vs_encoders"] = {
            {"before", PoseErrorJson(mapping::ComparePoses(mapped.source.input.measured,
                                                           mapped.clean_encoder))},
            {"after",
             PoseErrorJson(mapping::ComparePoses(mapped.result.poses, mapped.clean_encoder))}};
    }
    if (const auto scene = SceneForEvaluation(mapped.recording)) {
        evaluation["map_error_vs_scene"] = {
            {"before", MapErrorJson(mapping::CompareToScene(map_before, *scene))},
            {"after", MapErrorJson(mapping::CompareToScene(map_after, *scene))}};
    }
    return evaluation;
}

json ConfigJson(const mapping::MappingConfig& c) {
    return {{"dof", c.dof == mapping::MappingDof::kPlanar ? "planar" : "6dof"},
            {"pose_prior", c.use_pose_prior},
            {"prior_sd_m", c.prior_sd_m},
            {"prior_sd_rad", c.prior_sd_rad},
            {"differential_sd_m", c.differential_sd_m},
            {"differential_sd_rad", c.differential_sd_rad},
            {"point_sd_m", c.point_sd_m},
            {"point_normal_sd_m", c.point_normal_sd_m},
            {"alpha", c.alpha},
            {"point_stride", c.point_stride},
            {"max_iterations", c.max_iterations},
            {"nll_tolerance", c.nll_tolerance},
            {"pair_search_rad", c.dof == mapping::MappingDof::kPlanar ? c.pair_search_rad : 0.0},
            {"pair_search_step_rad", c.pair_search_step_rad}};
}

// The report's raster (row 0 the smallest y) of an elevation image (row 0 the largest y).
reports::LandingRaster Raster(const mapping::ElevationMap& map) {
    reports::LandingRaster raster{map.rows,
                                  map.cols,
                                  map.cell_m,
                                  map.origin_x + 0.5 * map.cols * map.cell_m,
                                  map.origin_y + 0.5 * map.rows * map.cell_m,
                                  {}};
    raster.values.reserve(map.z.size());
    for (int r = map.rows - 1; r >= 0; --r) {
        for (int c = 0; c < map.cols; ++c) raster.values.push_back(map.At(r, c));
    }
    return raster;
}

}  // namespace

json MappingSummaryJson(const MappedRecording& mapped) {
    const mapping::MappingResult& r = mapped.result;
    json iterations = json::array();
    for (const auto& it : r.iterations) {
        iterations.push_back({{"nll", it.nll},
                              {"nll_prior", it.nll_prior},
                              {"nll_differential", it.nll_differential},
                              {"nll_scans", it.nll_scans},
                              {"inliers", it.inliers},
                              {"outliers", it.outliers},
                              {"association_s", it.association_s},
                              {"optimisation_s", it.optimisation_s}});
    }
    const double scans = static_cast<double>(r.poses.size());
    return {{"scans", r.poses.size()},
            {"config", ConfigJson(mapped.config)},
            {"converged", r.converged},
            {"iterations", iterations},
            {"pairs_reoriented", r.pairs_reoriented},
            {"timing",
             {{"pair_search_s", r.pair_search_s},
              {"association_s", r.association_s},
              {"optimisation_s", r.optimisation_s},
              {"total_s", mapped.total_s},
              {"scans_per_s", mapped.total_s > 0.0 ? scans / mapped.total_s : 0.0}}},
            {"warnings", r.warnings}};
}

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
    return {
        command, [args]() {
            RunSource source(args->run, args->store);
            const mapping::PositionNoise noise = args->map.Noise();
            const MappedRecording mapped =
                mapping::MapRecording(source.Dir(), args->map.Overrides(), noise);
            const std::filesystem::path out = args->out;
            std::filesystem::create_directories(out);
            const auto points = mapping::WorldPoints(mapped.source.input, mapped.result.poses);
            const auto points_before =
                mapping::WorldPoints(mapped.source.input, mapped.source.input.measured);
            mapping::WritePosesCsv(out / "poses.csv", mapped.source.input.t, mapped.result.poses);
            mapping::WriteMapPly(out / "map.ply", points);
            const double cell = args->cell_m > 0.0
                                    ? args->cell_m
                                    : mapping::DefaultElevationCell(mapped.config.dof);
            const mapping::ElevationMap elevation = mapping::ComputeElevation(points, cell);
            double z_min = 0.0, z_max = 0.0;
            mapping::WriteElevationImages(elevation, out / "elevation.png", out / "elevation.tiff",
                                          z_min, z_max);

            json summary = MappingSummaryJson(mapped);
            summary["format"] = "sistr-map/1";
            summary["recording"] = source.Dir().string();
            summary["points"] = points.size();
            const reports::MapReportFiles report_files;
            summary["files"] = {{"poses", "poses.csv"},
                                {"cloud", "map.ply"},
                                {"elevation_png", "elevation.png"},
                                {"elevation_tiff", "elevation.tiff"},
                                {"report", report_files.page},
                                {"report_before_png", report_files.before},
                                {"report_after_png", report_files.after}};
            summary["elevation"] = {
                {"cell_m", elevation.cell_m},
                {"cols", elevation.cols},
                {"rows", elevation.rows},
                {"origin_x_m", elevation.origin_x},
                {"origin_y_m", elevation.origin_y},
                {"z_min_m", z_min},
                {"z_max_m", z_max},
                {"png", "grey 1..255 = z_min..z_max, 0 = no point; row 0 = largest y"},
                {"tiff", "32-bit float z in m, NaN = no point; row 0 = largest y"}};
            if (noise.sigma_m > 0.0) {
                summary["added_position_noise"] = {
                    {"sigma_m", noise.sigma_m}, {"tau_s", noise.tau_s}, {"seed", noise.seed}};
            }
            summary["evaluation"] = Evaluation(mapped, noise, points_before, points);
            recording::WriteJsonFile(out / "map.json", summary);
            const mapping::ElevationMap elevation_before =
                mapping::ComputeElevation(points_before, elevation.cell_m);
            reports::WriteMapReport(out, summary, Raster(elevation_before), Raster(elevation));

            for (const std::string& warning : mapped.result.warnings)
                std::cerr << "warning: " << warning << "\n";
            std::printf(
                "%zu scans aligned in %.2f s (%.0f scans/s; pair search %.2f s, association %.2f "
                "s, "
                "optimisation %.2f s), %zu iterations, %s\n",
                mapped.result.poses.size(), mapped.total_s,
                static_cast<double>(mapped.result.poses.size()) / std::max(mapped.total_s, 1e-9),
                mapped.result.pair_search_s, mapped.result.association_s,
                mapped.result.optimisation_s, mapped.result.iterations.size(),
                mapped.result.converged ? "converged" : "not converged (max iterations)");
            if (summary["evaluation"].contains("pose_error_vs_encoders")) {
                const auto& e = summary["evaluation"]["pose_error_vs_encoders"];
                std::printf("pose RMS error: before %.4f m, after %.4f m\n",
                            e["before"]["rms_translation_m"].get<double>(),
                            e["after"]["rms_translation_m"].get<double>());
            }
            if (summary["evaluation"].contains("map_error_vs_scene")) {
                const auto& e = summary["evaluation"]["map_error_vs_scene"];
                std::printf("map error (RMS / p95): before %.4f / %.4f m, after %.4f / %.4f m\n",
                            e["before"]["rms_m"].get<double>(), e["before"]["p95_m"].get<double>(),
                            e["after"]["rms_m"].get<double>(), e["after"]["p95_m"].get<double>());
            }
            std::cout << "map: " << out.string()
                      << " (report: " << (out / report_files.page).string() << ")\n";
            return kExitOk;
        }};
}

}  // namespace sistr::cli
