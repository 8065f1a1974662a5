#include "map_options.hpp"

#include <fstream>

#include "sistr/core/error.hpp"

namespace sistr::cli {

mapping::MappingOverrides MapOptions::Overrides() const {
    mapping::MappingOverrides o;
    if (dof == "6dof") o.dof = mapping::MappingDof::kSixDof;
    if (dof == "planar") o.dof = mapping::MappingDof::kPlanar;
    o.links = links == "consecutive" ? mapping::MappingLinks::kConsecutive
                                     : mapping::MappingLinks::kConsistent;
    o.link_every = link_every;
    o.links_per_scan = links_per_scan;
    o.link_max_distance_m = link_max_distance_m;
    o.link_min_overlap = link_min_overlap;
    o.link_min_gap_s = link_min_gap_s;
    o.patch_root_m = patch_size_m;
    if (no_prior) o.use_pose_prior = false;
    if (prior_sd_m || prior_sd_rad) o.use_pose_prior = !no_prior;
    o.prior_sd_m = prior_sd_m;
    o.prior_sd_rad = prior_sd_rad;
    o.differential_sd_m = differential_sd_m;
    o.differential_sd_rad = differential_sd_rad;
    o.point_sd_m = point_sd_m;
    o.point_normal_sd_m = point_normal_sd_m;
    o.alpha = alpha;
    o.nll_tolerance = tolerance;
    o.point_stride = stride;
    o.max_iterations = max_iterations;
    o.pair_search_rad = pair_search_rad;
    return o;
}

void AddMapOptions(CLI::App& command, MapOptions& o) {
    command
        .add_option("--dof", o.dof,
                    "6dof, planar, or auto: planar when scan plane and carriage stay level")
        ->check(CLI::IsMember({"auto", "6dof", "planar"}));
    command
        .add_option("--links", o.links,
                    "consistent (default): eq. 3 also over every pair of scans that see the same "
                    "surfaces, loops closed; consecutive: only (t-1, t), as the paper")
        ->check(CLI::IsMember({"consistent", "consecutive"}));
    command
        .add_option("--link-every", o.link_every,
                    "Consistent: every this many scans looks for earlier visits (default 5)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--links-per-scan", o.links_per_scan,
                    "Consistent: at most this many earlier visits linked per scan (default 4)")
        ->check(CLI::PositiveNumber);
    command
        .add_option(
            "--link-max-distance", o.link_max_distance_m,
            "Consistent: link scans whose sensors are at most this far apart, m (default 3)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--link-min-overlap", o.link_min_overlap,
                    "Consistent: share of cells two scans must have in common (default 0.5)")
        ->check(CLI::Range(0.01, 1.0));
    command
        .add_option("--link-min-gap", o.link_min_gap_s,
                    "Consistent: a linked earlier scan is at least this long before, s (default 5)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--patch-size", o.patch_size_m,
                    "Consistent, 6-DOF: the largest surface patch shared by the scans that see "
                    "it, m (default 2; 0: no patches)")
        ->check(CLI::NonNegativeNumber);
    command
        .add_option(
            "--add-pose-noise", o.noise_sigma_m,
            "Add Gaussian noise of this sd (m) to the encoder positions before mapping (Fig. 2)")
        ->check(CLI::NonNegativeNumber);
    command
        .add_option(
            "--pose-noise-tau", o.noise_tau_s,
            "Correlation time of that noise, s (default 0: independent per sample, as the paper)")
        ->check(CLI::NonNegativeNumber);
    command.add_option("--noise-seed", o.noise_seed, "Seed of that noise (default 1)");
    command.add_flag("--no-prior", o.no_prior,
                     "Drop eq. 1 (no absolute pose measurement; odometry only)");
    command
        .add_option("--prior-sd-m", o.prior_sd_m, "Eq. 1, A: position sd, m (6-DOF default 0.05)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--prior-sd-rad", o.prior_sd_rad, "Eq. 1, A: attitude sd, rad (default 0.01)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--diff-sd-m", o.differential_sd_m,
                    "Eq. 2, D: motion sd per scan, m (6-DOF 0.005, planar 0.05)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--diff-sd-rad", o.differential_sd_rad,
                    "Eq. 2, D: rotation sd per scan, rad (6-DOF 0.002, planar 0.03)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--point-sd-m", o.point_sd_m,
                    "Eq. 3, B: point sd in the scan plane (along the surface with "
                    "--point-normal-sd-m), m (6-DOF 0.02, planar 0.1)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--point-normal-sd-m", o.point_normal_sd_m,
                    "Eq. 3, B: point sd across the previous scan's surface, m (point-to-line; "
                    "6-DOF 0: isotropic, planar 0.03)")
        ->check(CLI::NonNegativeNumber);
    command
        .add_option("--alpha", o.alpha,
                    "Eq. 3 truncation of the squared Mahalanobis distance (default 9)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--stride", o.stride,
                    "Use every Nth return of the current scan in eq. 3 (6-DOF 2, planar 1)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--max-iterations", o.max_iterations,
                    "Association/minimisation rounds at most (default 30)")
        ->check(CLI::PositiveNumber);
    command
        .add_option(
            "--tolerance", o.tolerance,
            "Stop when eq. 5 changes by less than this fraction (6-DOF default 1e-3, planar 1e-4)")
        ->check(CLI::PositiveNumber);
    command
        .add_option("--pair-search-rad", o.pair_search_rad,
                    "Planar: search each scan pair's initial yaw within +-this of the odometry, "
                    "rad (default 0.8; 0: off; 6-DOF: a warning)")
        ->check(CLI::NonNegativeNumber);
}

}  // namespace sistr::cli
