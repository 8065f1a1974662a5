#include "sistr/reports/map_report.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "html_report.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/reports/landing_figures.hpp"
#include "sistr/reports/section_page.hpp"

namespace sistr::reports {
namespace {

using mapping::MapResult;

PageSection Alignment(const MapResult& r) {
    const mapping::AlignmentSummary& a = r.alignment;
    const mapping::MapTiming& t = a.timing;
    PageSection section;
    section.heading = "Alignment (eqs. 1-5)";
    const bool planar = a.config.dof == mapping::MappingDof::kPlanar;
    section.facts = {
        {"recording", r.recording},
        {"scans, map points", std::to_string(a.scans) + ", " + std::to_string(r.points)},
        {"poses", planar ? "planar: x, y, yaw" : "6-DOF: x, y, z, roll, pitch, yaw"},
        {"eq. 5 alternation", std::to_string(a.iterations.size()) + " iterations, " +
                                  (a.converged ? "converged" : "not converged (max iterations)")},
        {"time", Fixed(t.total_s, 2) + " s, " + Fixed(t.scans_per_s, 0) + " scans/s (pair search " +
                     Fixed(t.pair_search_s, 2) + " s, association " + Fixed(t.association_s, 2) +
                     " s, optimisation " + Fixed(t.optimisation_s, 2) + " s)"}};
    if (planar)
        section.facts.push_back(
            {"pairs re-oriented by the yaw search", std::to_string(a.pairs_reoriented)});
    if (const auto& noise = r.added_position_noise) {
        section.facts.push_back({"noise added to the encoder positions",
                                 "Gaussian, sigma " + Fixed(noise->sigma_m, 4) + " m, seed " +
                                     std::to_string(noise->seed)});
    }
    return section;
}

template <typename T>
std::vector<std::string> Row(const std::string& label, const mapping::BeforeAfter<T>& values,
                             double (*field)(const T&), double scale, int digits) {
    return {label, Fixed(scale * field(values.before), digits),
            Fixed(scale * field(values.after), digits)};
}

PageSection Accuracy(const MapResult& r) {
    PageSection section;
    section.heading = "Accuracy before and after alignment (Fig. 2)";
    const mapping::MapEvaluation& evaluation = r.evaluation;
    if (!evaluation.pose_error_vs_encoders && !evaluation.map_error_vs_scene) {
        section.notes.push_back(
            "No evaluation: the recording has no scene and no noise was added to its poses. "
            "For a log with reference poses, sistr map-eval gives the relation metric.");
        return section;
    }
    using mapping::MapError;
    using mapping::PoseError;
    PageTable table{{"", "before (measured poses)", "after (aligned)"}, {}};
    if (const auto& pose = evaluation.pose_error_vs_encoders) {
        table.rows.push_back(Row<PoseError>(
            "pose error RMS, translation (m)", *pose,
            [](const PoseError& e) { return e.rms_translation_m; }, 1.0, 4));
        table.rows.push_back(Row<PoseError>(
            "pose error RMS, x (m)", *pose, [](const PoseError& e) { return e.rms_xyz_m[0]; }, 1.0,
            4));
        table.rows.push_back(Row<PoseError>(
            "pose error RMS, y (m)", *pose, [](const PoseError& e) { return e.rms_xyz_m[1]; }, 1.0,
            4));
        table.rows.push_back(Row<PoseError>(
            "pose error RMS, z (m)", *pose, [](const PoseError& e) { return e.rms_xyz_m[2]; }, 1.0,
            4));
        table.rows.push_back(Row<PoseError>(
            "pose error RMS, rotation (mrad)", *pose,
            [](const PoseError& e) { return e.rms_rotation_rad; }, 1e3, 2));
        section.notes.push_back(
            "Pose error: against the recording's encoder poses without the added noise.");
    }
    if (const auto& map = evaluation.map_error_vs_scene) {
        table.rows.push_back(Row<MapError>(
            "map error RMS (m)", *map, [](const MapError& e) { return e.rms_m; }, 1.0, 4));
        table.rows.push_back(Row<MapError>(
            "map error, 95th percentile (m)", *map, [](const MapError& e) { return e.p95_m; }, 1.0,
            4));
        table.rows.push_back(Row<MapError>(
            "map error, mean (m)", *map, [](const MapError& e) { return e.mean_m; }, 1.0, 4));
        section.notes.push_back(
            "Map error: each map point's distance to the nearest surface of the recording's "
            "scene, read for this evaluation only (the mapper never sees it).");
    }
    section.tables.push_back(std::move(table));
    return section;
}

// Which pairs eq. 3 tied, the map's sharpness before and after, and the links left out.
PageSection Consistency(const MapResult& r) {
    const mapping::AlignmentSummary& a = r.alignment;
    PageSection section;
    section.heading = "Scan pairs and sharpness";
    const bool consistent = a.config.links == mapping::MappingLinks::kConsistent;
    section.facts.push_back(
        {"eq. 3 over", consistent
                           ? "consecutive scans and every pair found seeing the same surfaces"
                           : "consecutive scans only (the paper's form, --links consecutive)"});
    section.facts.push_back({"consecutive pairs", std::to_string(a.consecutive_pairs)});
    if (a.config.patch_root_m > 0.0 && consistent && a.config.dof == mapping::MappingDof::kSixDof) {
        section.facts.push_back(
            {"surface patches",
             std::to_string(a.surface_patches) + " planes shared by the scans that see them (" +
                 std::to_string(a.patch_observations) + " scans' shares; voxels up to " +
                 Fixed(a.config.patch_root_m, 2) + " m, merged where coplanar; found in " +
                 Fixed(a.timing.patch_search_s, 2) + " s)"});
    }
    std::vector<double> spans;
    std::size_t rejected = 0;
    for (const mapping::LinkSummary& l : a.links) {
        rejected += l.link.rejected;
        if (!l.link.rejected) spans.push_back(l.t_b - l.t_a);
    }
    if (consistent) {
        std::string links = std::to_string(a.links.size() - rejected) + " kept, " +
                            std::to_string(rejected) + " rejected";
        if (!spans.empty()) {
            std::sort(spans.begin(), spans.end());
            links += "; apart in time " + Fixed(spans.front(), 1) + " s to " +
                     Fixed(spans.back(), 1) + " s, median " + Fixed(spans[spans.size() / 2], 1) +
                     " s";
        }
        section.facts.push_back({"links between non-consecutive scans", links});
        section.facts.push_back({"link search", Fixed(a.timing.link_search_s, 3) + " s"});
    }
    const mapping::MapSharpness& sharp = r.sharpness;
    section.facts.push_back(
        {"sharpness: occupied " + Fixed(100.0 * sharp.cell_m, 0) + " cm cells (" +
             (sharp.planar ? "x-y" : "x-y-z") + "), fewer is crisper",
         "before " + std::to_string(sharp.before) + ", after " + std::to_string(sharp.after)});
    if (rejected > 0) {
        PageTable table{{"scan a", "t a (s)", "scan b", "t b (s)", "inliers", "of"}, {}};
        for (const mapping::LinkSummary& l : a.links) {
            if (!l.link.rejected) continue;
            table.rows.push_back({std::to_string(l.link.a), Fixed(l.t_a, 3),
                                  std::to_string(l.link.b), Fixed(l.t_b, 3),
                                  std::to_string(l.link.inliers),
                                  std::to_string(l.link.associated)});
        }
        section.tables.push_back(std::move(table));
        section.notes.push_back(
            "Rejected: fewer than " + Fixed(100.0 * a.config.link_min_inliers, 0) +
            " % of the later scan's returns found a return of the earlier one near them at the "
            "solution; the link was left out and the rest solved again. Drawn red on the "
            "aligned elevation, the kept links white.");
    } else if (!a.links.empty()) {
        section.notes.push_back("The kept links are drawn white on the aligned elevation.");
    }
    return section;
}

PageSection Iterations(const MapResult& r) {
    PageSection section;
    section.heading = "Eq. 5 per iteration";
    PageTable table{
        {"iteration", "eq. 5", "eq. 1 (prior)", "eq. 2 (differential)", "eq. 3 (scans)",
         "surface patches", "inliers", "outliers", "association (s)", "optimisation (s)"},
        {}};
    for (std::size_t k = 0; k < r.alignment.iterations.size(); ++k) {
        const mapping::MappingIteration& it = r.alignment.iterations[k];
        table.rows.push_back({std::to_string(k + 1), Fixed(it.nll, 1), Fixed(it.nll_prior, 1),
                              Fixed(it.nll_differential, 1), Fixed(it.nll_scans, 1),
                              Fixed(it.nll_patches, 1), std::to_string(it.inliers),
                              std::to_string(it.outliers), Fixed(it.association_s, 3),
                              Fixed(it.optimisation_s, 3)});
    }
    section.tables.push_back(std::move(table));
    section.notes.push_back(
        "Each row: the negative log likelihood at the poses before that iteration's "
        "minimisation (without constant terms), after its association.");
    return section;
}

// The configuration as map.json writes it, key by key.
PageSection Configuration(const MapResult& r) {
    PageSection section;
    section.heading = "Configuration";
    const nlohmann::json alignment = mapping::AlignmentSummaryJson(r.alignment);
    for (const auto& [key, value] : alignment.at("config").items())
        section.facts.push_back({key, value.dump()});
    return section;
}

// The report's raster (row 0 the smallest y) of an elevation image (row 0 the largest y).
LandingRaster Raster(const mapping::ElevationMap& map) {
    LandingRaster raster{map.rows,
                         map.cols,
                         map.cell_m,
                         map.origin_x + 0.5 * map.cols * map.cell_m,
                         map.origin_y + 0.5 * map.rows * map.cell_m,
                         {}};
    raster.values.reserve(map.z.size());
    for (int row = map.rows - 1; row >= 0; --row) {
        for (int c = 0; c < map.cols; ++c) raster.values.push_back(map.At(row, c));
    }
    return raster;
}

}  // namespace

void WriteMapReport(const std::filesystem::path& out_dir, const MapResult& result,
                    const mapping::ElevationMap& elevation_before,
                    const mapping::ElevationMap& elevation_after) {
    const mapping::MapFiles& files = result.files;
    std::vector<PageSection> sections = {Alignment(result), Accuracy(result), Consistency(result)};

    // One colour range, the aligned map's, so the two compare cell by cell.
    const LandingRaster before = Raster(elevation_before), after = Raster(elevation_after);
    const auto range = RasterColourRange(after);
    WriteRasterFigure(before, "before: on the measured poses", "elevation (m)",
                      out_dir / files.report_before_png, range);
    RasterSegments loops;
    for (const mapping::LinkSummary& l : result.alignment.links)
        (l.link.rejected ? loops.rejected : loops.kept).push_back({l.x_a, l.y_a, l.x_b, l.y_b});
    WriteRasterFigure(after, "after: on the aligned poses", "elevation (m)",
                      out_dir / files.report_after_png, range, loops);
    PageSection maps;
    maps.heading = "Elevation";
    maps.figures = {
        {files.report_before_png, "mean z per cell, the scans placed on the measured poses"},
        {files.report_after_png, "the same on the aligned poses"}};
    sections.push_back(std::move(maps));

    sections.push_back(Iterations(result));
    if (!result.alignment.warnings.empty()) {
        PageSection section;
        section.heading = "Warnings";
        section.notes = result.alignment.warnings;
        sections.push_back(std::move(section));
    }
    sections.push_back(Configuration(result));
    WriteSectionPage(out_dir / files.report, "Map: " + result.recording, sections, "map report");
}

}  // namespace sistr::reports
