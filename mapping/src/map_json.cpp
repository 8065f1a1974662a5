// map.json (sistr-map/1) written from and read into MapResult, the one way sistr writes and reads
// its result files (recording/json_fields.hpp).
#include "sistr/core/error.hpp"
#include "sistr/mapping/map_result.hpp"
#include "sistr/recording/json_fields.hpp"

namespace sistr::mapping {
namespace {

using Json = nlohmann::json;
using recording::JsonFields;

constexpr const char* kElevationPng = "grey 1..255 = z_min..z_max, 0 = no point; row 0 = largest y";
constexpr const char* kElevationTiff = "32-bit float z in m, NaN = no point; row 0 = largest y";

const char* DofName(MappingDof dof) { return dof == MappingDof::kPlanar ? "planar" : "6dof"; }

Json ConfigJson(const MappingConfig& c) {
    return {{"dof", DofName(c.dof)},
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
            {"pair_search_rad", c.dof == MappingDof::kPlanar ? c.pair_search_rad : 0.0},
            {"pair_search_step_rad", c.pair_search_step_rad},
            {"links", c.links == MappingLinks::kConsistent ? "consistent" : "consecutive"},
            {"link_every", c.link_every},
            {"links_per_scan", c.links_per_scan},
            {"link_min_gap_s", c.link_min_gap_s},
            {"link_cell_m", c.link_cell_m},
            {"link_min_overlap", c.link_min_overlap},
            {"link_max_distance_m", c.link_max_distance_m},
            {"link_max_off_plane_m", c.link_max_off_plane_m},
            {"link_loss_chi2", c.link_loss_chi2},
            {"link_min_inliers", c.link_min_inliers},
            {"link_min_fit", c.link_min_fit},
            {"link_seed_fit", c.link_seed_fit},
            {"link_search_sd_m", c.link_search_sd_m},
            {"link_search_sd_rad", c.link_search_sd_rad},
            {"link_close_iterations", c.link_close_iterations},
            {"heading_span_scans", c.heading_span_scans},
            {"link_nll_tolerance", c.link_nll_tolerance},
            {"patch_root_m", c.patch_root_m},
            {"patch_least_m", c.patch_least_m},
            {"patch_planar_rms_m", c.patch_planar_rms_m},
            {"patch_planar_max_m", c.patch_planar_max_m},
            {"patch_min_span_s", c.patch_min_span_s},
            {"patch_merge_angle_rad", c.patch_merge_angle_rad},
            {"patch_point_sd_m", c.patch_point_sd_m},
            {"patch_rounds", c.patch_rounds}};
}

Json LinksJson(const AlignmentSummary& a) {
    Json list = Json::array();
    std::size_t rejected = 0;
    for (const LinkSummary& l : a.links) {
        rejected += l.link.rejected;
        list.push_back({{"a", l.link.a},
                        {"b", l.link.b},
                        {"t_a", l.t_a},
                        {"t_b", l.t_b},
                        {"xy_a", {l.x_a, l.y_a}},
                        {"xy_b", {l.x_b, l.y_b}},
                        {"overlap", l.link.overlap},
                        {"inliers", l.link.inliers},
                        {"associated", l.link.associated},
                        {"rejected", l.link.rejected}});
    }
    return {{"consecutive_pairs", a.consecutive_pairs},
            {"surface_patches", a.surface_patches},
            {"patch_observations", a.patch_observations},
            {"found", a.links.size()},
            {"rejected", rejected},
            {"list", list}};
}

Json PoseErrorJson(const PoseError& e) {
    return {{"rms_translation_m", e.rms_translation_m},
            {"rms_x_m", e.rms_xyz_m[0]},
            {"rms_y_m", e.rms_xyz_m[1]},
            {"rms_z_m", e.rms_xyz_m[2]},
            {"rms_rotation_rad", e.rms_rotation_rad}};
}

Json MapErrorJson(const MapError& e) {
    return {{"points", e.points}, {"rms_m", e.rms_m}, {"p95_m", e.p95_m}, {"mean_m", e.mean_m}};
}

Json EvaluationJson(const MapEvaluation& e) {
    Json j = Json::object();
    if (const auto& pose = e.pose_error_vs_encoders) {
        j["pose_error_vs_encoders"] = {{"before", PoseErrorJson(pose->before)},
                                       {"after", PoseErrorJson(pose->after)}};
    }
    if (const auto& map = e.map_error_vs_scene) {
        j["map_error_vs_scene"] = {{"before", MapErrorJson(map->before)},
                                   {"after", MapErrorJson(map->after)}};
    }
    return j;
}

Json ResultJson(const MapResult& r) {
    Json j = AlignmentSummaryJson(r.alignment);
    j["format"] = kMapFormat;
    j["recording"] = r.recording;
    j["points"] = r.points;
    const MapFiles& f = r.files;
    j["files"] = {{"poses", f.poses},
                  {"cloud", f.cloud},
                  {"elevation_png", f.elevation_png},
                  {"elevation_tiff", f.elevation_tiff},
                  {"report", f.report},
                  {"report_before_png", f.report_before_png},
                  {"report_after_png", f.report_after_png}};
    const ElevationSummary& e = r.elevation;
    j["elevation"] = {{"cell_m", e.cell_m},
                      {"cols", e.cols},
                      {"rows", e.rows},
                      {"origin_x_m", e.origin_x_m},
                      {"origin_y_m", e.origin_y_m},
                      {"z_min_m", e.z_min_m},
                      {"z_max_m", e.z_max_m},
                      {"png", kElevationPng},
                      {"tiff", kElevationTiff}};
    j["sharpness"] = {{"cell_m", r.sharpness.cell_m},
                      {"grid", r.sharpness.planar ? "x-y" : "x-y-z"},
                      {"occupied_cells_before", r.sharpness.before},
                      {"occupied_cells_after", r.sharpness.after}};
    if (const auto& noise = r.added_position_noise) {
        j["added_position_noise"] = {
            {"sigma_m", noise->sigma_m}, {"tau_s", noise->tau_s}, {"seed", noise->seed}};
    }
    j["evaluation"] = EvaluationJson(r.evaluation);
    return j;
}

MappingConfig ReadConfig(const JsonFields& f) {
    MappingConfig c;
    const std::string dof = f.Get<std::string>("/config/dof");
    if (dof != "planar" && dof != "6dof")
        throw Error(f.Where("/config/dof") + " is \"" + dof +
                    "\", expected \"6dof\" or \"planar\"");
    c.dof = dof == "planar" ? MappingDof::kPlanar : MappingDof::kSixDof;
    c.use_pose_prior = f.Get<bool>("/config/pose_prior");
    c.prior_sd_m = f.Get<double>("/config/prior_sd_m");
    c.prior_sd_rad = f.Get<double>("/config/prior_sd_rad");
    c.differential_sd_m = f.Get<double>("/config/differential_sd_m");
    c.differential_sd_rad = f.Get<double>("/config/differential_sd_rad");
    c.point_sd_m = f.Get<double>("/config/point_sd_m");
    c.point_normal_sd_m = f.Get<double>("/config/point_normal_sd_m");
    c.alpha = f.Get<double>("/config/alpha");
    c.point_stride = f.Get<int>("/config/point_stride");
    c.max_iterations = f.Get<int>("/config/max_iterations");
    c.nll_tolerance = f.Get<double>("/config/nll_tolerance");
    c.pair_search_rad = f.Get<double>("/config/pair_search_rad");
    c.pair_search_step_rad = f.Get<double>("/config/pair_search_step_rad");
    const std::string links = f.Get<std::string>("/config/links");
    if (links != "consistent" && links != "consecutive") {
        throw Error(f.Where("/config/links") + " is \"" + links +
                    "\", expected \"consistent\" or \"consecutive\"");
    }
    c.links = links == "consistent" ? MappingLinks::kConsistent : MappingLinks::kConsecutive;
    c.link_every = f.Get<int>("/config/link_every");
    c.links_per_scan = f.Get<int>("/config/links_per_scan");
    c.link_min_gap_s = f.Get<double>("/config/link_min_gap_s");
    c.link_cell_m = f.Get<double>("/config/link_cell_m");
    c.link_min_overlap = f.Get<double>("/config/link_min_overlap");
    c.link_max_distance_m = f.Get<double>("/config/link_max_distance_m");
    c.link_max_off_plane_m = f.Get<double>("/config/link_max_off_plane_m");
    c.link_loss_chi2 = f.Get<double>("/config/link_loss_chi2");
    c.link_min_inliers = f.Get<double>("/config/link_min_inliers");
    c.link_min_fit = f.Get<double>("/config/link_min_fit");
    c.link_seed_fit = f.Get<double>("/config/link_seed_fit");
    c.link_search_sd_m = f.Get<double>("/config/link_search_sd_m");
    c.link_search_sd_rad = f.Get<double>("/config/link_search_sd_rad");
    c.link_close_iterations = f.Get<int>("/config/link_close_iterations");
    c.heading_span_scans = f.Get<int>("/config/heading_span_scans");
    c.link_nll_tolerance = f.Get<double>("/config/link_nll_tolerance");
    // A map.json written before the surface patches has none of their keys: no patches.
    c.patch_root_m = f.Has("/config/patch_root_m") ? f.Get<double>("/config/patch_root_m") : 0.0;
    if (f.Has("/config/patch_root_m")) {
        c.patch_least_m = f.Get<double>("/config/patch_least_m");
        c.patch_planar_rms_m = f.Get<double>("/config/patch_planar_rms_m");
        c.patch_planar_max_m = f.Get<double>("/config/patch_planar_max_m");
        c.patch_min_span_s = f.Get<double>("/config/patch_min_span_s");
        c.patch_merge_angle_rad = f.Get<double>("/config/patch_merge_angle_rad");
        c.patch_point_sd_m = f.Get<double>("/config/patch_point_sd_m");
        c.patch_rounds = f.Get<int>("/config/patch_rounds");
    }
    return c;
}

std::vector<LinkSummary> ReadLinks(const JsonFields& f) {
    std::vector<LinkSummary> links;
    const std::size_t count = f.ArraySize("/links/list");
    for (std::size_t k = 0; k < count; ++k) {
        const std::string at = "/links/list/" + std::to_string(k) + "/";
        LinkSummary l;
        l.link.a = f.Get<std::size_t>(at + "a");
        l.link.b = f.Get<std::size_t>(at + "b");
        l.t_a = f.Get<double>(at + "t_a");
        l.t_b = f.Get<double>(at + "t_b");
        l.link.dt_s = l.t_b - l.t_a;
        l.x_a = f.Get<double>(at + "xy_a/0");
        l.y_a = f.Get<double>(at + "xy_a/1");
        l.x_b = f.Get<double>(at + "xy_b/0");
        l.y_b = f.Get<double>(at + "xy_b/1");
        l.link.overlap = f.Get<double>(at + "overlap");
        l.link.inliers = f.Get<std::size_t>(at + "inliers");
        l.link.associated = f.Get<std::size_t>(at + "associated");
        l.link.rejected = f.Get<bool>(at + "rejected");
        links.push_back(l);
    }
    return links;
}

AlignmentSummary ReadAlignment(const JsonFields& f) {
    AlignmentSummary a;
    a.scans = f.Get<std::size_t>("/scans");
    a.config = ReadConfig(f);
    a.converged = f.Get<bool>("/converged");
    const std::size_t iterations = f.ArraySize("/iterations");
    for (std::size_t k = 0; k < iterations; ++k) {
        const std::string at = "/iterations/" + std::to_string(k) + "/";
        MappingIteration it;
        it.nll = f.Get<double>(at + "nll");
        it.nll_prior = f.Get<double>(at + "nll_prior");
        it.nll_differential = f.Get<double>(at + "nll_differential");
        it.nll_scans = f.Get<double>(at + "nll_scans");
        if (f.Has(at + "nll_patches")) it.nll_patches = f.Get<double>(at + "nll_patches");
        it.inliers = f.Get<std::size_t>(at + "inliers");
        it.outliers = f.Get<std::size_t>(at + "outliers");
        it.links = f.Get<std::size_t>(at + "links");
        it.association_s = f.Get<double>(at + "association_s");
        it.optimisation_s = f.Get<double>(at + "optimisation_s");
        a.iterations.push_back(it);
    }
    a.pairs_reoriented = f.Get<std::size_t>("/pairs_reoriented");
    a.consecutive_pairs = f.Get<std::size_t>("/links/consecutive_pairs");
    if (f.Has("/links/surface_patches")) {
        a.surface_patches = f.Get<std::size_t>("/links/surface_patches");
        a.patch_observations = f.Get<std::size_t>("/links/patch_observations");
    }
    a.links = ReadLinks(f);
    MapTiming& t = a.timing;
    t.pair_search_s = f.Get<double>("/timing/pair_search_s");
    t.link_search_s = f.Get<double>("/timing/link_search_s");
    if (f.Has("/timing/patch_search_s")) t.patch_search_s = f.Get<double>("/timing/patch_search_s");
    t.association_s = f.Get<double>("/timing/association_s");
    t.optimisation_s = f.Get<double>("/timing/optimisation_s");
    t.total_s = f.Get<double>("/timing/total_s");
    t.scans_per_s = f.Get<double>("/timing/scans_per_s");
    a.warnings = f.Get<std::vector<std::string>>("/warnings");
    return a;
}

PoseError ReadPoseError(const JsonFields& f, const std::string& at) {
    PoseError e;
    e.rms_translation_m = f.Get<double>(at + "/rms_translation_m");
    e.rms_xyz_m[0] = f.Get<double>(at + "/rms_x_m");
    e.rms_xyz_m[1] = f.Get<double>(at + "/rms_y_m");
    e.rms_xyz_m[2] = f.Get<double>(at + "/rms_z_m");
    e.rms_rotation_rad = f.Get<double>(at + "/rms_rotation_rad");
    return e;
}

MapError ReadMapError(const JsonFields& f, const std::string& at) {
    return {f.Get<std::size_t>(at + "/points"), f.Get<double>(at + "/rms_m"),
            f.Get<double>(at + "/p95_m"), f.Get<double>(at + "/mean_m")};
}

MapEvaluation ReadEvaluation(const JsonFields& f) {
    MapEvaluation e;
    f.At("/evaluation");
    const std::string pose = "/evaluation/pose_error_vs_encoders";
    if (f.Has(pose))
        e.pose_error_vs_encoders = {ReadPoseError(f, pose + "/before"),
                                    ReadPoseError(f, pose + "/after")};
    const std::string map = "/evaluation/map_error_vs_scene";
    if (f.Has(map))
        e.map_error_vs_scene = {ReadMapError(f, map + "/before"), ReadMapError(f, map + "/after")};
    return e;
}

}  // namespace

Json AlignmentSummaryJson(const AlignmentSummary& a) {
    Json iterations = Json::array();
    for (const MappingIteration& it : a.iterations) {
        iterations.push_back({{"nll", it.nll},
                              {"nll_prior", it.nll_prior},
                              {"nll_differential", it.nll_differential},
                              {"nll_scans", it.nll_scans},
                              {"nll_patches", it.nll_patches},
                              {"inliers", it.inliers},
                              {"outliers", it.outliers},
                              {"links", it.links},
                              {"association_s", it.association_s},
                              {"optimisation_s", it.optimisation_s}});
    }
    const MapTiming& t = a.timing;
    return {{"scans", a.scans},
            {"config", ConfigJson(a.config)},
            {"converged", a.converged},
            {"iterations", iterations},
            {"pairs_reoriented", a.pairs_reoriented},
            {"links", LinksJson(a)},
            {"timing",
             {{"pair_search_s", t.pair_search_s},
              {"link_search_s", t.link_search_s},
              {"patch_search_s", t.patch_search_s},
              {"association_s", t.association_s},
              {"optimisation_s", t.optimisation_s},
              {"total_s", t.total_s},
              {"scans_per_s", t.scans_per_s}}},
            {"warnings", a.warnings}};
}

void WriteMapJson(const MapResult& result, const std::filesystem::path& file) {
    recording::WriteJsonFile(file, ResultJson(result));
}

MapResult ReadMapJson(const std::filesystem::path& file) {
    const Json root = recording::ReadJsonFile(file);
    const JsonFields f(root, file.string());
    const std::string format = f.Get<std::string>("/format");
    if (format != kMapFormat) {
        throw Error(f.Where("/format") + " is \"" + format + "\", expected \"" + kMapFormat + "\"");
    }
    MapResult r;
    r.recording = f.Get<std::string>("/recording");
    r.alignment = ReadAlignment(f);
    r.points = f.Get<std::size_t>("/points");
    MapFiles& files = r.files;
    files.poses = f.Get<std::string>("/files/poses");
    files.cloud = f.Get<std::string>("/files/cloud");
    files.elevation_png = f.Get<std::string>("/files/elevation_png");
    files.elevation_tiff = f.Get<std::string>("/files/elevation_tiff");
    files.report = f.Get<std::string>("/files/report");
    files.report_before_png = f.Get<std::string>("/files/report_before_png");
    files.report_after_png = f.Get<std::string>("/files/report_after_png");
    ElevationSummary& e = r.elevation;
    e.cell_m = f.Get<double>("/elevation/cell_m");
    e.cols = f.Get<int>("/elevation/cols");
    e.rows = f.Get<int>("/elevation/rows");
    e.origin_x_m = f.Get<double>("/elevation/origin_x_m");
    e.origin_y_m = f.Get<double>("/elevation/origin_y_m");
    e.z_min_m = f.Get<double>("/elevation/z_min_m");
    e.z_max_m = f.Get<double>("/elevation/z_max_m");
    r.sharpness.cell_m = f.Get<double>("/sharpness/cell_m");
    const std::string grid = f.Get<std::string>("/sharpness/grid");
    if (grid != "x-y" && grid != "x-y-z")
        throw Error(f.Where("/sharpness/grid") + " is \"" + grid +
                    "\", expected \"x-y\" or \"x-y-z\"");
    r.sharpness.planar = grid == "x-y";
    r.sharpness.before = f.Get<std::size_t>("/sharpness/occupied_cells_before");
    r.sharpness.after = f.Get<std::size_t>("/sharpness/occupied_cells_after");
    if (f.Has("/added_position_noise")) {
        r.added_position_noise = PositionNoise{f.Get<double>("/added_position_noise/sigma_m"),
                                               f.Get<double>("/added_position_noise/tau_s"),
                                               f.Get<std::uint64_t>("/added_position_noise/seed")};
    }
    r.evaluation = ReadEvaluation(f);
    return r;
}

}  // namespace sistr::mapping
