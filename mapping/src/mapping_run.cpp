#include "sistr/mapping/mapping_run.hpp"

#include <chrono>
#include <sstream>

namespace sistr::mapping {

MappingConfig ConfigFor(MappingDof dof, const MappingOverrides& o) {
    MappingConfig c =
        dof == MappingDof::kPlanar ? MappingConfig::PlanarOdometry() : MappingConfig::Rotorcraft();
    c.links = o.links.value_or(c.links);
    c.link_every = o.link_every.value_or(c.link_every);
    c.links_per_scan = o.links_per_scan.value_or(c.links_per_scan);
    c.link_max_distance_m = o.link_max_distance_m.value_or(c.link_max_distance_m);
    c.link_min_overlap = o.link_min_overlap.value_or(c.link_min_overlap);
    c.link_min_gap_s = o.link_min_gap_s.value_or(c.link_min_gap_s);
    c.use_pose_prior = o.use_pose_prior.value_or(c.use_pose_prior);
    c.prior_sd_m = o.prior_sd_m.value_or(c.prior_sd_m);
    c.prior_sd_rad = o.prior_sd_rad.value_or(c.prior_sd_rad);
    c.differential_sd_m = o.differential_sd_m.value_or(c.differential_sd_m);
    c.differential_sd_rad = o.differential_sd_rad.value_or(c.differential_sd_rad);
    c.point_sd_m = o.point_sd_m.value_or(c.point_sd_m);
    c.point_normal_sd_m = o.point_normal_sd_m.value_or(c.point_normal_sd_m);
    c.alpha = o.alpha.value_or(c.alpha);
    c.nll_tolerance = o.nll_tolerance.value_or(c.nll_tolerance);
    c.point_stride = o.point_stride.value_or(c.point_stride);
    c.max_iterations = o.max_iterations.value_or(c.max_iterations);
    c.pair_search_rad = o.pair_search_rad.value_or(c.pair_search_rad);
    c.patch_root_m = o.patch_root_m.value_or(c.patch_root_m);
    return c;
}

MappedRecording MapRecording(const std::filesystem::path& dir, const MappingOverrides& overrides,
                             const PositionNoise& noise) {
    MappedRecording mapped;
    // The mapper measures the world: it never reads the scene (spec section 3).
    mapped.recording = recording::ReadRecording(dir, {.read_scene = false, .need_scans = true});
    mapped.clean_encoder = EncoderPosesAt(mapped.recording.gantry, mapped.recording.scans.t);
    if (noise.sigma_m > 0.0)
        AddPositionNoise(mapped.recording.gantry, noise.sigma_m, noise.tau_s, noise.seed);
    mapped.source = MappingInputFromRecording(mapped.recording);
    mapped.config = ConfigFor(overrides.dof.value_or(mapped.source.dof), overrides);
    const auto start = std::chrono::steady_clock::now();
    mapped.result = AlignScans(mapped.source.input, mapped.config);
    mapped.total_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    mapped.result.warnings.insert(mapped.result.warnings.begin(), mapped.source.warnings.begin(),
                                  mapped.source.warnings.end());
    if (overrides.pair_search_rad.value_or(0.0) > 0.0 && mapped.config.dof == MappingDof::kSixDof) {
        std::ostringstream text;
        text << "pair_search_rad (--pair-search-rad) " << *overrides.pair_search_rad
             << " is for planar mapping; this recording was mapped 6-DOF, from its measured poses, "
                "without a pair search";
        mapped.result.warnings.push_back(text.str());
    }
    return mapped;
}

}  // namespace sistr::mapping
