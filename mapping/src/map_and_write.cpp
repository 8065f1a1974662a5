#include "sistr/mapping/map_and_write.hpp"

#include <optional>

#include "sistr/recording/scene.hpp"

namespace sistr::mapping {
namespace {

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

MapEvaluation Evaluate(const MappedRecording& mapped, const PositionNoise& noise,
                       const std::vector<Eigen::Vector3d>& map_before,
                       const std::vector<Eigen::Vector3d>& map_after) {
    MapEvaluation evaluation;
    if (noise.sigma_m > 0.0) {
        evaluation.pose_error_vs_encoders = {
            ComparePoses(mapped.source.input.measured, mapped.clean_encoder),
            ComparePoses(mapped.result.poses, mapped.clean_encoder)};
    }
    if (const auto scene = SceneForEvaluation(mapped.recording)) {
        evaluation.map_error_vs_scene = {CompareToScene(map_before, *scene),
                                         CompareToScene(map_after, *scene)};
    }
    return evaluation;
}

}  // namespace

AlignmentSummary SummariseAlignment(const MappedRecording& mapped) {
    const MappingResult& r = mapped.result;
    AlignmentSummary a;
    a.scans = r.poses.size();
    a.config = mapped.config;
    a.converged = r.converged;
    a.iterations = r.iterations;
    a.pairs_reoriented = r.pairs_reoriented;
    a.consecutive_pairs = r.consecutive_pairs;
    a.surface_patches = r.surface_patches;
    a.patch_observations = r.patch_observations;
    const std::vector<double>& t = mapped.source.input.t;
    for (const ScanLink& link : r.links) {
        const Eigen::Vector3d pa = r.poses[link.a].Translation(),
                              pb = r.poses[link.b].Translation();
        a.links.push_back({link, t[link.a], t[link.b], pa.x(), pa.y(), pb.x(), pb.y()});
    }
    a.timing = {r.pair_search_s,
                r.association_s,
                r.optimisation_s,
                r.link_search_s,
                mapped.total_s,
                mapped.total_s > 0.0 ? static_cast<double>(a.scans) / mapped.total_s : 0.0};
    a.timing.patch_search_s = r.patch_search_s;
    a.warnings = r.warnings;
    return a;
}

WrittenMap MapAndWrite(const std::filesystem::path& recording_dir, const MapJobOptions& options,
                       const std::filesystem::path& out_dir) {
    WrittenMap written;
    written.mapped = MapRecording(recording_dir, options.overrides, options.noise);
    const MappedRecording& mapped = written.mapped;
    MapResult& result = written.result;
    std::filesystem::create_directories(out_dir);

    const auto points = WorldPoints(mapped.source.input, mapped.result.poses);
    const auto points_before = WorldPoints(mapped.source.input, mapped.source.input.measured);
    WritePosesCsv(out_dir / result.files.poses, mapped.source.input.t, mapped.result.poses);
    WriteMapPly(out_dir / result.files.cloud, points);
    const double cell =
        options.cell_m > 0.0 ? options.cell_m : DefaultElevationCell(mapped.config.dof);
    written.elevation_after = ComputeElevation(points, cell);
    const ElevationMap& elevation = written.elevation_after;
    double z_min = 0.0, z_max = 0.0;
    WriteElevationImages(elevation, out_dir / result.files.elevation_png,
                         out_dir / result.files.elevation_tiff, z_min, z_max);
    // On the aligned map's cell, which ComputeElevation may have enlarged.
    written.elevation_before = ComputeElevation(points_before, elevation.cell_m);

    result.recording = recording_dir.string();
    result.alignment = SummariseAlignment(mapped);
    result.points = points.size();
    result.elevation = {elevation.cell_m,   elevation.cols, elevation.rows, elevation.origin_x,
                        elevation.origin_y, z_min,          z_max};
    result.sharpness.planar = mapped.config.dof == MappingDof::kPlanar;
    result.sharpness.before =
        OccupiedCells(points_before, result.sharpness.cell_m, result.sharpness.planar);
    result.sharpness.after =
        OccupiedCells(points, result.sharpness.cell_m, result.sharpness.planar);
    if (options.noise.sigma_m > 0.0) result.added_position_noise = options.noise;
    result.evaluation = Evaluate(mapped, options.noise, points_before, points);
    WriteMapJson(result, out_dir / "map.json");
    return written;
}

}  // namespace sistr::mapping
