#pragma once
// Scan alignment of the seed paper's section 2.1 (Thrun, Diel, Haehnel 2003): corrected carriage
// poses x_t from pose measurements y_t (the encoders, a rotorcraft's GPS/INS, a robot's odometry)
// and the scans z_t, by minimising the negative log likelihood of eq. 5:
//   eq. 1  pose prior        (y_t - x_t)^T A^-1 (y_t - x_t)
//   eq. 2  differential      (dy_t - dx_t)^T D^-1 (dy_t - dx_t)
//   eq. 3  scan consistency  sum_i min[alpha, min_j (z_t^i - f(z_{t-1}^j))^T B^-1 (...)]
// alternating nearest-neighbour association (k-d tree) and a Ceres solve over all poses until
// eq. 5 changes by less than a threshold. Poses are carriage poses in the world frame W
// (recording format, section 1), metres and radians; docs/mapping.md states the choices made.
//
// The mapper sees poses and scans only: never a scene (spec section 3).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "sistr/core/pose.hpp"

namespace sistr::mapping {

// Which scan pairs eq. 3 ties: the paper's consecutive ones only, or every pair that sees the same
// surfaces (scan_links.hpp), so that a return to an area minutes later (a loop) holds the map
// together where slow drift (encoder wander, odometry) is common to neighbouring scans.
enum class MappingLinks {
    kConsecutive,  // eq. 3 over (t-1, t) only, as written in the paper
    kConsistent,   // and over the pairs found by their overlap, solved jointly (the default)
};

enum class MappingDof {
    kSixDof,  // x y z roll pitch yaw: the downward-looking 3-D case
    kPlanar,  // x y yaw, z roll pitch held: horizontal scans of a ground robot (CARMEN logs)
};

struct MappingConfig {
    MappingDof dof = MappingDof::kSixDof;
    // Eq. 1, A = diag(sd^2): absolute pose measurement. Off for odometry (no absolute prior).
    bool use_pose_prior = true;
    double prior_sd_m = 0.05;
    double prior_sd_rad = 0.01;
    // Eq. 2, D = diag(sd^2): the measured motion between consecutive scans, expressed in the
    // earlier pose's frame. Per scan step; smaller than A (the paper's premise).
    double differential_sd_m = 0.005;
    double differential_sd_rad = 0.002;
    // Eq. 3, B = sd^2 I in the previous scan's plane (a scan does not sample the surface off its
    // own plane, so the gap between consecutive scan planes is not a measurement error).
    double point_sd_m = 0.02;
    // > 0: B across the surface the previous point lies on (a line through its neighbours),
    // point_sd_m staying along it: point-to-line, unbiased where a turned scan samples a wall at
    // other bearings. 0: B isotropic (point-to-point).
    double point_normal_sd_m = 0.0;
    // Eq. 3's truncation of the squared Mahalanobis distance: points farther are outliers.
    double alpha = 9.0;
    // Every point_stride-th return of the current scan enters eq. 3 (all of the previous scan
    // are searched).
    int point_stride = 2;
    // Alternation: stop when eq. 5 changes by less than nll_tolerance * |eq. 5|.
    int max_iterations = 30;
    double nll_tolerance = 1e-4;
    int solver_iterations = 4;  // Ceres iterations per minimisation step (Rotorcraft: 1)
    int min_points = 5;         // fewer returns: the scan gets no eq. 3 term (warned)
    // A scan whose point directions are all within this ratio of one line (smallest over largest
    // eigenvalue of its tangent tensor) is featureless along that line: warned.
    double degenerate_ratio = 0.01;
    // Planar only: the initial poses come from a global yaw search over each consecutive pair's
    // eq. 2 + eq. 3 (ICP started from the measured motion turned by every multiple of
    // pair_search_step_rad within +-pair_search_rad), chained; 0 starts from the measurements.
    // The alternation of eq. 5 is local, and wheel odometry is off by tens of degrees in turns.
    double pair_search_rad = 0.0;
    double pair_search_step_rad = 0.1;

    // Consistent links (kConsistent): after the consecutive alternation settles, every
    // link_every-th scan is tied to at most links_per_scan earlier visits of what it sees: scans at
    // least link_min_gap_s before it whose returns share at least link_min_overlap of their cells
    // (link_cell_m) from a sensor position within link_max_distance_m (6-DOF: within
    // link_max_off_plane_m of its scan plane, as eq. 3 compares in-plane), each visit's best. A
    // link's eq. 3 term passes a Cauchy loss of scale link_loss_chi2 per inlier; a link with fewer
    // than link_min_inliers of its points inliers at the solution is rejected (named in a warning)
    // and the rest solved again.
    MappingLinks links = MappingLinks::kConsistent;
    int link_every = 5;
    int links_per_scan = 4;
    double link_min_gap_s = 5.0;
    double link_cell_m = 0.1;
    double link_min_overlap = 0.5;
    double link_max_distance_m = 3.0;  // between the two scans' sensors (planar 6 m)
    double link_max_off_plane_m = 0.03;
    double link_loss_chi2 = 4.0;
    double link_min_inliers = 0.5;
    // Planar with the pair search (pair_search_rad > 0): candidates are also found at the measured
    // poses (odometry drifts slowly where the consecutive alignment may have turned a whole wing),
    // and each candidate's motion is searched (link_motion.hpp) from the current and the measured
    // relative motion (eq. 2's sd there link_search_sd_m, link_search_sd_rad: a seed is no
    // measurement; the measured seed is not tried when the current one fits link_seed_fit of its
    // points); a candidate whose best fit has under link_min_fit of its points inliers is dropped.
    // The new links, associated at their searched motions and without the robust loss, are solved
    // with all poses for link_close_iterations Levenberg-Marquardt steps (the loops close), then
    // each scan t is tied to t + heading_span_scans by the odometry's heading change
    // (odometry_heading.hpp; 0: none), and eq. 5 is alternated again until it changes by less
    // than link_nll_tolerance (0: nll_tolerance).
    double link_min_fit = 0.6;
    double link_seed_fit = 0.8;
    double link_search_sd_m = 1.0;
    double link_search_sd_rad = 0.5;
    int link_close_iterations = 30;
    int heading_span_scans = 0;
    double link_nll_tolerance = 0.0;
    // 6-DOF consistent maps: after the links, the surfaces many scans see become planes shared
    // by all of them (surface_patches.hpp: voxels of patch_root_m edge kept whole where their
    // returns are within patch_planar_rms_m of a plane, split down to patch_least_m where not;
    // a patch seen over less than patch_min_span_s is left out), each scan's returns on one
    // held to it with sd patch_point_sd_m, and eq. 5 alternated again. 0: no patches.
    double patch_root_m = 0.0;
    double patch_least_m = 0.25;
    double patch_planar_rms_m = 0.02;
    double patch_planar_max_m = 0.06;
    double patch_min_span_s = 5.0;
    double patch_point_sd_m = 0.02;
    int patch_rounds = 1;
    double patch_merge_angle_rad = 0.05;

    // Defaults for 6-DOF poses that drift slowly with precise increments: the rig's encoders (or
    // a rotorcraft's GPS/INS); docs/mapping.md's table and why.
    static MappingConfig Rotorcraft();
    // Defaults for planar logs: odometry as eq. 2, no eq. 1.
    static MappingConfig PlanarOdometry();
};

// The pose measurements and scans, one entry per scan, in time order.
struct MappingInput {
    std::vector<double> t;       // s, strictly increasing
    std::vector<Pose> measured;  // y_t: carriage in W; yaw unwrapped (continuous)
    // Returns of scan t as (x, y) in its sensor frame S (the scan plane, z = 0), metres.
    std::vector<std::vector<Eigen::Vector2d>> points_s;
    Pose mount;  // sensor S in carriage C
};

struct MappingIteration {
    double nll = 0.0;        // eq. 5 at the poses before this step's minimisation
    double nll_prior = 0.0;  // its eq. 1 part
    double nll_differential = 0.0;
    double nll_scans = 0.0;
    std::size_t inliers = 0;  // associations below alpha
    std::size_t outliers = 0;
    std::size_t links = 0;        // non-consecutive pairs in eq. 3 (MappingLinks::kConsistent)
    double association_s = 0.0;   // wall time of this step's association
    double optimisation_s = 0.0;  // and of its minimisation (0 for the last, converged one)
    double nll_patches = 0.0;     // eq. 5's surface patches' plane terms (patch_root_m)
};

// A pair of non-consecutive scans tied by eq. 3 (MappingLinks::kConsistent), a < b.
struct ScanLink {
    std::size_t a = 0, b = 0;
    double dt_s = 0.0;           // t_b - t_a
    double overlap = 0.0;        // share of cells in common when it was found
    std::size_t inliers = 0;     // at the solution (the last association)
    std::size_t associated = 0;  // points of b tried
    bool rejected = false;       // fewer than link_min_inliers inliers: left out
};

struct MappingResult {
    std::vector<Pose> poses;  // x_t, one per input scan
    std::vector<MappingIteration> iterations;
    bool converged = false;
    double association_s = 0.0;  // totals
    double optimisation_s = 0.0;
    double pair_search_s = 0.0;  // the planar initial guess (pair_search_rad)
    std::size_t pairs_reoriented =
        0;  // pairs whose initial yaw moved > pair_search_step_rad / 2 off the measured
    std::vector<std::string> warnings;  // featureless stretches, scans without returns
    std::size_t consecutive_pairs = 0;  // pairs (t-1, t) with an eq. 3 term
    std::vector<ScanLink> links;        // the non-consecutive ones, rejected included
    double link_search_s = 0.0;
    double patch_search_s = 0.0;
    std::size_t surface_patches = 0;     // planes shared by the scans (patch_root_m)
    std::size_t patch_observations = 0;  // scans' shares of them
};

// Throws sistr::Error for empty input, mismatched sizes, non-finite poses or times, times that do
// not increase, no scan with enough returns, or a non-finite pose out of the optimiser.
MappingResult AlignScans(const MappingInput& input, const MappingConfig& config);

// The map: every return of every scan at its corrected pose, in W (p_W = T_WC T_CS p_S).
std::vector<Eigen::Vector3d> WorldPoints(const MappingInput& input, const std::vector<Pose>& poses);

}  // namespace sistr::mapping
