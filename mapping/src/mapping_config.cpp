// The mapper's defaults (MappingConfig::Rotorcraft for 6-DOF, PlanarOdometry for planar logs),
// each with the measurement that chose it; docs/mapping.md's table lists them.
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

MappingConfig MappingConfig::Rotorcraft() {
    MappingConfig config;
    // On the noisy Fig. 2 pass 1e-3 stops after 20 alternations instead of 29 with the same
    // accuracy (pose RMS 2.71 against 2.74 cm, map p95 2.21 against 2.29 cm): the last ones
    // move the likelihood by less than the noise of the association.
    config.nll_tolerance = 1e-3;
    // One Levenberg-Marquardt step per association: for the association held the pose terms are
    // nearly quadratic, and the next association moves the optimum more than a second step
    // would. On the noisy Fig. 2 pass: the same 20 alternations and the same accuracy as with 4
    // (pose RMS 2.71 cm, map p95 2.21 cm), a quarter less optimisation time.
    config.solver_iterations = 1;
    // The rig's encoders (and a GPS/INS) drift slowly: their error is common to seconds of
    // scans, so eq. 1's independent per-scan prior would count it hundreds of times over; it is
    // given the sd of a wander no map could see (0.2 m, 20 mrad), while their increments, good
    // to a millimetre, keep eq. 2 tight (1 mm, 0.5 mrad per scan). On the wandering-encoder
    // tuning flights (docs/mapping.md) with the links: y 23 -> 7, z 25 -> 11 mm, roll 11 -> 6
    // mrad, where 5 cm, 10 mrad and 5 mm, 2 mrad gave 12, 14 mm and 7 mrad.
    config.prior_sd_m = 0.2;
    config.prior_sd_rad = 0.02;
    config.differential_sd_m = 0.001;
    config.differential_sd_rad = 0.0005;
    // 10 cm cells in 3-D: a revisit a few centimetres off (the wander) shares fewer of them.
    config.link_min_overlap = 0.3;
    // Surface patches shared by every scan that sees them (surface_patches.hpp), found three
    // times on the poses they improve. On the tuning flights (docs/mapping.md), seed 1 / seed 2:
    // without, y 7.1 / 22.0, z 10.7 / 11.7 mm, roll 5.9 / 5.3 mrad; 2 m voxels unmerged, 6.0 /
    // -, 8.4 / -, 3.7 / -; merged where coplanar, one round 0.6 / -, 5.3 / -, 0.5 / -; three
    // rounds 0.6 / 11.8, 5.0 / 8.0, 0.4 / 0.3 (two: 0.6 / 12.1, 5.2 / 7.6, 0.4 / 0.3).
    config.patch_root_m = 2.0;
    config.patch_rounds = 3;
    return config;
}

MappingConfig MappingConfig::PlanarOdometry() {
    MappingConfig config;
    config.dof = MappingDof::kPlanar;
    config.use_pose_prior = false;
    // Wheel odometry between the logs' scans (GMapping keeps one per ~0.5 m or ~25 deg):
    // a few centimetres and a degree or two per step.
    config.differential_sd_m = 0.05;
    config.differential_sd_rad = 0.03;
    // Point-to-point between 1-deg beams some metres away: neighbours are ~10 cm apart.
    config.point_sd_m = 0.1;
    config.point_stride = 1;
    // B21 and Pioneer odometry in the logs' turns: tens of degrees off per step (CSAIL: median
    // 3.9, 95th percentile 19.5, largest 37.6 deg against the reference), beyond the reach of a
    // local alignment.
    config.pair_search_rad = 0.8;
    // Point-to-line: walls are flat to a few centimetres, and B21/Pioneer turns between the logs'
    // scans (20-65 deg at CSAIL) sample them at other bearings, which biases point-to-point yaw
    // (CSAIL <= 10 s relations 0.19 -> 0.13 m).
    config.point_normal_sd_m = 0.03;
    // Links: a building's floor plan in 1 m cells (the logs' returns reach tens of metres).
    config.link_cell_m = 1.0;
    // Two visits a scan: with four, the extra links (mostly to the same pass a few seconds
    // earlier) took FR079's whole-run relations from 0.226 to 0.248 m (odometry 0.247).
    config.links_per_scan = 2;
    // The logs' odometry holds its heading over 200 scans better than eq. 2's independent steps
    // say (odometry_heading.hpp). Without: whole-run relations FR079 0.237, ACES 0.376, CSAIL
    // 0.409 m; with: 0.226, 0.355, 0.378 m.
    config.heading_span_scans = 200;
    // With the links the alternation creeps (eq. 5 falling by 1e-4..1e-3 a round for twenty
    // rounds on CSAIL). 1e-4 gives whole-run relations 1-6 cm lower (FR079 0.218, ACES 0.299,
    // CSAIL 0.352 m) for 24 rounds on CSAIL instead of 15, below the 750 scans/s goal.
    config.link_nll_tolerance = 5e-4;
    // A scan's returns reach tens of metres: scans far apart share distant walls' cells, where a
    // small error in yaw is a large one in position, and every such link costs a pair search.
    // Links join sensors within 6 m: whole-run relations Intel 0.165, CSAIL 0.377 m (3 m: 0.249,
    // 0.466; no limit: 0.172, 0.378 at two thirds of the speed on CSAIL).
    config.link_max_distance_m = 6.0;
    return config;
}

}  // namespace sistr::mapping
