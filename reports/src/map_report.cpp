#include "sistr/reports/map_report.hpp"

#include <string>
#include <vector>

#include "html_report.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/reports/section_page.hpp"

namespace sistr::reports {
namespace {

using nlohmann::json;

// summary at a JSON pointer ("/timing/total_s"); an Error naming it when it is missing.
const json& Field(const json& summary, const std::string& pointer) {
    const json::json_pointer at(pointer);
    if (!summary.contains(at))
        throw Error("map.json" + pointer + ": missing from the mapping summary");
    return summary[at];
}

double Number(const json& summary, const std::string& pointer) {
    const json& value = Field(summary, pointer);
    if (!value.is_number())
        throw Error("map.json" + pointer + ": expected a number, got " + value.dump());
    return value.get<double>();
}

PageSection Alignment(const json& s) {
    PageSection section;
    section.heading = "Alignment (eqs. 1-5)";
    const bool planar = Field(s, "/config/dof") == "planar";
    section.facts = {
        {"recording", Field(s, "/recording").get<std::string>()},
        {"scans, map points", std::to_string(Field(s, "/scans").get<std::size_t>()) + ", " +
                                  std::to_string(Field(s, "/points").get<std::size_t>())},
        {"poses", planar ? "planar: x, y, yaw" : "6-DOF: x, y, z, roll, pitch, yaw"},
        {"eq. 5 alternation",
         std::to_string(Field(s, "/iterations").size()) + " iterations, " +
             (Field(s, "/converged").get<bool>() ? "converged" : "not converged (max iterations)")},
        {"time", Fixed(Number(s, "/timing/total_s"), 2) + " s, " +
                     Fixed(Number(s, "/timing/scans_per_s"), 0) + " scans/s (pair search " +
                     Fixed(Number(s, "/timing/pair_search_s"), 2) + " s, association " +
                     Fixed(Number(s, "/timing/association_s"), 2) + " s, optimisation " +
                     Fixed(Number(s, "/timing/optimisation_s"), 2) + " s)"}};
    if (planar)
        section.facts.push_back({"pairs re-oriented by the yaw search",
                                 std::to_string(Field(s, "/pairs_reoriented").get<std::size_t>())});
    if (s.contains("added_position_noise")) {
        section.facts.push_back({"noise added to the encoder positions",
                                 "Gaussian, sigma " +
                                     Fixed(Number(s, "/added_position_noise/sigma_m"), 4) +
                                     " m, seed " + Field(s, "/added_position_noise/seed").dump()});
    }
    return section;
}

// A before/after row of the evaluation's `group` ("/evaluation/map_error_vs_scene").
std::vector<std::string> Row(const std::string& label, const json& s, const std::string& group,
                             const std::string& key, double scale, int digits) {
    return {label, Fixed(scale * Number(s, group + "/before/" + key), digits),
            Fixed(scale * Number(s, group + "/after/" + key), digits)};
}

PageSection Accuracy(const json& s) {
    PageSection section;
    section.heading = "Accuracy before and after alignment (Fig. 2)";
    const json& evaluation = Field(s, "/evaluation");
    if (evaluation.empty()) {
        section.notes.push_back(
            "No evaluation: the recording has no scene and no noise was added to its poses. "
            "For a log with reference poses, sistr map-eval gives the relation metric.");
        return section;
    }
    PageTable table{{"", "before (measured poses)", "after (aligned)"}, {}};
    if (evaluation.contains("pose_error_vs_encoders")) {
        const std::string pose = "/evaluation/pose_error_vs_encoders";
        table.rows.push_back(
            Row("pose error RMS, translation (m)", s, pose, "rms_translation_m", 1.0, 4));
        table.rows.push_back(Row("pose error RMS, x (m)", s, pose, "rms_x_m", 1.0, 4));
        table.rows.push_back(Row("pose error RMS, y (m)", s, pose, "rms_y_m", 1.0, 4));
        table.rows.push_back(Row("pose error RMS, z (m)", s, pose, "rms_z_m", 1.0, 4));
        table.rows.push_back(
            Row("pose error RMS, rotation (mrad)", s, pose, "rms_rotation_rad", 1e3, 2));
        section.notes.push_back(
            "Pose error: against the recording's encoder poses without the added noise.");
    }
    if (evaluation.contains("map_error_vs_scene")) {
        const std::string map = "/evaluation/map_error_vs_scene";
        table.rows.push_back(Row("map error RMS (m)", s, map, "rms_m", 1.0, 4));
        table.rows.push_back(Row("map error, 95th percentile (m)", s, map, "p95_m", 1.0, 4));
        table.rows.push_back(Row("map error, mean (m)", s, map, "mean_m", 1.0, 4));
        section.notes.push_back(
            "Map error: each map point's distance to the nearest surface of the recording's "
            "scene, read for this evaluation only (the mapper never sees it).");
    }
    section.tables.push_back(std::move(table));
    return section;
}

PageSection Iterations(const json& s) {
    PageSection section;
    section.heading = "Eq. 5 per iteration";
    PageTable table{{"iteration", "eq. 5", "eq. 1 (prior)", "eq. 2 (differential)", "eq. 3 (scans)",
                     "inliers", "outliers", "association (s)", "optimisation (s)"},
                    {}};
    const std::size_t iterations = Field(s, "/iterations").size();
    for (std::size_t k = 0; k < iterations; ++k) {
        const std::string it = "/iterations/" + std::to_string(k) + "/";
        table.rows.push_back(
            {std::to_string(k + 1), Fixed(Number(s, it + "nll"), 1),
             Fixed(Number(s, it + "nll_prior"), 1), Fixed(Number(s, it + "nll_differential"), 1),
             Fixed(Number(s, it + "nll_scans"), 1), Field(s, it + "inliers").dump(),
             Field(s, it + "outliers").dump(), Fixed(Number(s, it + "association_s"), 3),
             Fixed(Number(s, it + "optimisation_s"), 3)});
    }
    section.tables.push_back(std::move(table));
    section.notes.push_back(
        "Each row: the negative log likelihood at the poses before that iteration's "
        "minimisation (without constant terms), after its association.");
    return section;
}

PageSection Configuration(const json& s) {
    PageSection section;
    section.heading = "Configuration";
    for (const auto& [key, value] : Field(s, "/config").items())
        section.facts.push_back({key, value.dump()});
    return section;
}

}  // namespace

MapReportFiles WriteMapReport(const std::filesystem::path& out_dir, const json& summary,
                              const LandingRaster& elevation_before,
                              const LandingRaster& elevation_after) {
    MapReportFiles files;
    std::vector<PageSection> sections = {Alignment(summary), Accuracy(summary)};

    // One colour range, the aligned map's, so the two compare cell by cell.
    const auto range = RasterColourRange(elevation_after);
    WriteRasterFigure(elevation_before, "before: on the measured poses", "elevation (m)",
                      out_dir / files.before, range);
    WriteRasterFigure(elevation_after, "after: on the aligned poses", "elevation (m)",
                      out_dir / files.after, range);
    PageSection maps;
    maps.heading = "Elevation";
    maps.figures = {{files.before, "mean z per cell, the scans placed on the measured poses"},
                    {files.after, "the same on the aligned poses"}};
    sections.push_back(std::move(maps));

    sections.push_back(Iterations(summary));
    const json& warnings = Field(summary, "/warnings");
    if (!warnings.empty()) {
        PageSection section;
        section.heading = "Warnings";
        for (const json& w : warnings) section.notes.push_back(w.get<std::string>());
        sections.push_back(std::move(section));
    }
    sections.push_back(Configuration(summary));
    WriteSectionPage(out_dir / files.page,
                     "Map: " + Field(summary, "/recording").get<std::string>(), sections,
                     "map report");
    return files;
}

}  // namespace sistr::reports
