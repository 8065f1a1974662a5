// The orchestrator of eq. 5: associate (eq. 3's inner minimum), minimise over the poses
// (eqs. 1-3 with the association held), repeat until eq. 5 settles.
#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <memory>
#include <set>
#include <sstream>
#include <utility>

#include "differential_cost.hpp"
#include "link_motion.hpp"
#include "mapping_checks.hpp"
#include "odometry_heading.hpp"
#include "pair_search.hpp"
#include "point_information.hpp"
#include "pose_prior_cost.hpp"
#include "scan_association.hpp"
#include "scan_consistency_cost.hpp"
#include "scan_links.hpp"
#include "sistr/core/error.hpp"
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

namespace {

using mapping::kPoseSize;
using PoseBlock = std::array<double, kPoseSize>;
using Clock = std::chrono::steady_clock;
// Levenberg-Marquardt iterations for a minimisation whose every step was rejected.
constexpr int kRetryIterations = 10;

double Seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

struct PreparedScans {
    std::vector<std::vector<Eigen::Vector3d>> points_c;     // returns in their carriage frame
    std::vector<std::unique_ptr<mapping::ScanTree>> trees;  // null: too few returns
    std::vector<std::vector<Eigen::Matrix2d>> information;  // B^-1 of each return
};

PreparedScans Prepare(const MappingInput& input, const MappingConfig& config,
                      const mapping::MountGeometry& mount) {
    PreparedScans prepared;
    const std::size_t n = input.t.size();
    prepared.points_c.resize(n);
    prepared.trees.resize(n);
    prepared.information.resize(n);
    for (std::size_t s = 0; s < n; ++s) {
        const auto& points = input.points_s[s];
        if (static_cast<int>(points.size()) < config.min_points) continue;
        prepared.points_c[s].reserve(points.size());
        for (const Eigen::Vector2d& p : points) {
            prepared.points_c[s].push_back(mount.R_carriage_sensor *
                                               Eigen::Vector3d(p.x(), p.y(), 0.0) +
                                           mount.t_carriage_sensor);
        }
        prepared.trees[s] = std::make_unique<mapping::ScanTree>(points);
        prepared.information[s] =
            mapping::PointInformation(points, config.point_sd_m, config.point_normal_sd_m);
    }
    return prepared;
}

struct Terms {
    double prior = 0.0;
    double differential = 0.0;
};

// Eqs. 1 and 2 at the current poses (squared Mahalanobis sums, without the 1/2).
Terms EvaluatePoseTerms(const std::vector<PoseBlock>& poses, const std::vector<PoseBlock>& measured,
                        const MappingConfig& config) {
    Terms terms;
    double r[6];
    for (std::size_t s = 0; s < poses.size(); ++s) {
        if (config.use_pose_prior) {
            mapping::PosePriorCost(measured[s].data(), config.prior_sd_m, config.prior_sd_rad)(
                poses[s].data(), r);
            for (double v : r) terms.prior += v * v;
        }
        if (s > 0) {
            mapping::DifferentialCost(measured[s - 1].data(), measured[s].data(),
                                      config.differential_sd_m, config.differential_sd_rad)(
                poses[s - 1].data(), poses[s].data(), r);
            for (double v : r) terms.differential += v * v;
        }
    }
    return terms;
}

Pose ToPose(const PoseBlock& b) { return Pose{{b[0], b[1], b[2], b[3], b[4], b[5]}}; }

// The planar motion from pose block a to b, in a's frame (yaw unwrapped: b[5] - a[5]).
mapping::PlanarMotion PlanarMotionBetween(const PoseBlock& a, const PoseBlock& b) {
    const double c = std::cos(a[5]), s = std::sin(a[5]);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    return {c * dx + s * dy, -s * dx + c * dy, b[5] - a[5]};
}

// Pose block a moved by m in its own frame (planar); z, roll and pitch those of `like`.
PoseBlock ComposePlanar(const PoseBlock& a, const mapping::PlanarMotion& m, const PoseBlock& like) {
    const double c = std::cos(a[5]), sn = std::sin(a[5]);
    PoseBlock b = like;
    b[0] = a[0] + c * m.x - sn * m.y;
    b[1] = a[1] + sn * m.x + c * m.y;
    b[5] = a[5] + m.yaw;
    return b;
}

// Planar initial guess (pair_search.hpp): each pair's searched motion, chained from the first
// measured pose; z, roll and pitch stay as measured. Returns the number of pairs reoriented.
std::size_t SearchInitialPoses(const MappingInput& input, const PreparedScans& prepared,
                               const std::vector<PoseBlock>& measured,
                               const mapping::MountGeometry& mount, const MappingConfig& config,
                               std::vector<PoseBlock>& poses) {
    const mapping::PairSearchSettings settings{config.pair_search_rad,
                                               config.pair_search_step_rad,
                                               config.point_sd_m,
                                               config.point_normal_sd_m,
                                               config.alpha,
                                               config.point_stride,
                                               config.differential_sd_m,
                                               config.differential_sd_rad};
    std::size_t reoriented = 0;
    for (std::size_t s = 1; s < measured.size(); ++s) {
        const mapping::PlanarMotion measured_motion =
            PlanarMotionBetween(measured[s - 1], measured[s]);
        mapping::PlanarMotion motion = measured_motion;
        if (prepared.trees[s - 1] && prepared.trees[s]) {
            motion =
                mapping::SearchPairMotion(*prepared.trees[s - 1], input.points_s[s - 1],
                                          prepared.points_c[s - 1], prepared.information[s - 1],
                                          prepared.points_c[s], measured_motion, mount, settings);
            // The search returns yaw in (-pi, pi]; keep the chain continuous with the measurement.
            motion.yaw = measured_motion.yaw + mapping::WrapAngle(motion.yaw - measured_motion.yaw);
            if (std::abs(motion.yaw - measured_motion.yaw) > 0.5 * config.pair_search_step_rad)
                ++reoriented;
        }
        const PoseBlock& a = poses[s - 1];
        const double c = std::cos(a[5]), sn = std::sin(a[5]);
        poses[s] = measured[s];
        poses[s][0] = a[0] + c * motion.x - sn * motion.y;
        poses[s][1] = a[1] + sn * motion.x + c * motion.y;
        poses[s][5] = a[5] + motion.yaw;
    }
    return reoriented;
}

// A non-consecutive pair's eq. 3 term (owned by the problem) and its robust loss.
struct Link {
    ScanLink result;
    mapping::ScanConsistencyCost* cost = nullptr;
    ceres::LossFunctionWrapper* loss = nullptr;
    mapping::PairAssociation association;
    std::vector<std::size_t> guesses;
    mapping::PlanarMotion motion;  // planar: the searched motion of b in a's (link_motion.hpp)
};

// A link's term is its excess over the pair's own best fit (scan_consistency_cost.hpp): a Cauchy
// loss whose scale grows with its inliers keeps a correct link quadratic while the passes close
// in, and bounds the pull of one that joins different surfaces.
ceres::LossFunction* LinkLoss(std::size_t inliers, const MappingConfig& config) {
    return new ceres::CauchyLoss(
        std::sqrt(config.link_loss_chi2 * static_cast<double>(std::max<std::size_t>(inliers, 1))));
}

}  // namespace

MappingResult AlignScans(const MappingInput& input, const MappingConfig& config) {
    mapping::CheckMappingInput(input, config);
    const std::size_t n = input.t.size();
    const mapping::MountGeometry mount{input.mount.Rotation(), input.mount.Translation()};
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R_sc = mount.R_carriage_sensor.transpose();

    MappingResult result;
    result.warnings = mapping::ScanWarnings(input, config);
    const PreparedScans prepared = Prepare(input, config, mount);

    std::vector<PoseBlock> measured(n), poses(n);
    for (std::size_t s = 0; s < n; ++s) {
        for (int k = 0; k < kPoseSize; ++k) measured[s][k] = input.measured[s].values[k];
    }
    poses = measured;
    if (config.dof == MappingDof::kPlanar && config.pair_search_rad > 0.0) {
        const auto search_start = Clock::now();
        result.pairs_reoriented =
            SearchInitialPoses(input, prepared, measured, mount, config, poses);
        result.pair_search_s = Seconds(search_start);
    }

    ceres::Solver::Options solver_options;
    solver_options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
    solver_options.max_num_iterations = config.solver_iterations;
    solver_options.num_threads = 1;
    solver_options.logging_type = ceres::SILENT;
    // Planar: z, roll and pitch stay as measured.
    ceres::SubsetManifold planar_manifold(kPoseSize, {2, 3, 4});

    // One problem for every alternation: eqs. 1 and 2 do not change, and each pair's eq. 3 term
    // (scan_costs, owned by the problem) is refilled from its new association.
    const auto build_start = Clock::now();
    ceres::Problem::Options problem_options;
    problem_options.manifold_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    ceres::Problem problem(problem_options);
    std::vector<mapping::ScanConsistencyCost*> scan_costs(n, nullptr);
    for (std::size_t s = 0; s < n; ++s) {
        problem.AddParameterBlock(poses[s].data(), kPoseSize);
        if (config.dof == MappingDof::kPlanar)
            problem.SetManifold(poses[s].data(), &planar_manifold);
        if (config.use_pose_prior) {
            problem.AddResidualBlock(
                mapping::PosePriorCost::Create(measured[s].data(), config.prior_sd_m,
                                               config.prior_sd_rad),
                nullptr, poses[s].data());
        }
        if (s == 0) continue;
        problem.AddResidualBlock(
            mapping::DifferentialCost::Create(measured[s - 1].data(), measured[s].data(),
                                              config.differential_sd_m, config.differential_sd_rad),
            nullptr, poses[s - 1].data(), poses[s].data());
        if (prepared.trees[s - 1] && prepared.trees[s]) {
            scan_costs[s] =
                new mapping::ScanConsistencyCost({}, R_sc.data(), mount.t_carriage_sensor);
            problem.AddResidualBlock(mapping::ScanConsistencyCost::Create(scan_costs[s]), nullptr,
                                     poses[s - 1].data(), poses[s].data());
        }
    }
    // Without eq. 1 the likelihood does not see where the whole map is: hold the first pose.
    if (!config.use_pose_prior) problem.SetParameterBlockConstant(poses[0].data());
    result.optimisation_s += Seconds(build_start);

    // Eq. 3's association of scan b's returns with scan a's (a before b).
    const auto Associate = [&](std::size_t a, std::size_t b, std::vector<std::size_t>& guess) {
        return mapping::AssociatePair(
            *prepared.trees[a], input.points_s[a], prepared.information[a], prepared.points_c[b],
            ToPose(poses[a]), ToPose(poses[b]), mount, config.alpha,
            mapping::LargestPointVariance(config.point_sd_m, config.point_normal_sd_m),
            config.point_stride, guess);
    };
    std::vector<Link> links;
    // Eq. 5 alternated until it settles: association (eq. 3's min_j, and min[alpha, .] deciding
    // the inliers, for the consecutive pairs and the links), then the minimisation over all poses
    // with the association held. Returns whether it settled within max_iterations.
    std::vector<std::vector<std::size_t>> guesses(n);
    const auto alternate = [&]() {
        double previous_nll = 0.0;
        for (int iteration = 0; iteration < config.max_iterations; ++iteration) {
            const auto association_start = Clock::now();
            std::vector<mapping::PairAssociation> associations(n);
            MappingIteration stats;
            for (std::size_t s = 1; s < n; ++s) {
                if (!scan_costs[s]) continue;
                associations[s] = Associate(s - 1, s, guesses[s]);
                stats.nll_scans += 0.5 * associations[s].nll_scans;
                stats.inliers += associations[s].inliers.size();
                stats.outliers += associations[s].outliers;
            }
            for (Link& link : links) {
                if (link.result.rejected) continue;
                link.association = Associate(link.result.a, link.result.b, link.guesses);
                link.result.inliers = link.association.inliers.size();
                link.result.associated =
                    link.association.inliers.size() + link.association.outliers;
                stats.nll_scans += 0.5 * link.association.nll_scans;
                stats.inliers += link.association.inliers.size();
                stats.outliers += link.association.outliers;
                ++stats.links;
            }
            const Terms terms = EvaluatePoseTerms(poses, measured, config);
            stats.nll_prior = 0.5 * terms.prior;
            stats.nll_differential = 0.5 * terms.differential;
            stats.nll = stats.nll_prior + stats.nll_differential + stats.nll_scans;  // eq. 5
            stats.association_s = Seconds(association_start);
            result.association_s += stats.association_s;

            const double tolerance = links.empty() || config.link_nll_tolerance <= 0.0
                                         ? config.nll_tolerance
                                         : config.link_nll_tolerance;
            const bool settled = iteration > 0 && std::abs(previous_nll - stats.nll) <=
                                                      tolerance * std::abs(stats.nll);
            previous_nll = stats.nll;
            if (settled) {
                result.iterations.push_back(stats);
                return true;
            }

            // Minimisation over all poses with the association held (eq. 5).
            const auto optimisation_start = Clock::now();
            for (std::size_t s = 1; s < n; ++s) {
                if (scan_costs[s]) scan_costs[s]->Reset(associations[s].inliers);
            }
            for (Link& link : links) {
                if (link.result.rejected) continue;
                link.cost->Reset(link.association.inliers);
                link.loss->Reset(LinkLoss(link.association.inliers.size(), config),
                                 ceres::TAKE_OWNERSHIP);
            }
            ceres::Solver::Summary summary;
            ceres::Solve(solver_options, &problem, &summary);
            if (summary.num_successful_steps == 0 &&
                summary.termination_type == ceres::NO_CONVERGENCE) {
                // Every step tried was rejected: the poses did not move, which the next round
                // would take for convergence. Let Levenberg-Marquardt shrink its region until one
                // is taken.
                ceres::Solver::Options retry = solver_options;
                retry.max_num_iterations = std::max(config.solver_iterations, kRetryIterations);
                ceres::Solve(retry, &problem, &summary);
            }
            stats.optimisation_s = Seconds(optimisation_start);
            result.optimisation_s += stats.optimisation_s;
            result.iterations.push_back(stats);
            mapping::CheckFinitePoses(poses.front().data(), n, input.t);
        }
        return false;
    };
    result.converged = alternate();

    if (config.links == MappingLinks::kConsistent) {
        // Planar: each candidate's motion searched (link_motion.hpp), the loops closed on it.
        const bool search_links = config.dof == MappingDof::kPlanar && config.pair_search_rad > 0.0;
        const mapping::PairSearchSettings link_settings{config.pair_search_rad,
                                                        config.pair_search_step_rad,
                                                        config.point_sd_m,
                                                        config.point_normal_sd_m,
                                                        config.alpha,
                                                        config.point_stride,
                                                        config.link_search_sd_m,
                                                        config.link_search_sd_rad};
        std::set<std::pair<std::size_t, std::size_t>> linked;
        // The links are found on the consecutive alignment's poses: locally consistent, so a
        // return to an area lands near enough to it for eq. 3's association; planar, also on the
        // measured ones.
        const auto add_links = [&]() {
            const auto search_start = Clock::now();
            std::vector<Pose> current;
            current.reserve(n);
            for (const PoseBlock& b : poses) current.push_back(ToPose(b));
            std::vector<ScanLink> found =
                mapping::FindScanLinks(prepared.points_c, input.t, current, mount, config);
            if (search_links) {
                std::vector<ScanLink> more = mapping::FindScanLinks(prepared.points_c, input.t,
                                                                    input.measured, mount, config);
                found.insert(found.end(), more.begin(), more.end());
                // One list in time order again (FindScanLinks' own order is kept otherwise).
                std::stable_sort(found.begin(), found.end(),
                                 [](const ScanLink& x, const ScanLink& y) {
                                     return x.b < y.b || (x.b == y.b && x.a < y.a);
                                 });
            }
            for (const ScanLink& l : found) {
                if (!prepared.trees[l.a] || !prepared.trees[l.b]) continue;
                if (!linked.insert({l.a, l.b}).second) continue;
                mapping::LinkMotion searched;
                if (search_links) {
                    searched = mapping::SearchLinkMotion(
                        *prepared.trees[l.a], input.points_s[l.a], prepared.points_c[l.a],
                        prepared.information[l.a], prepared.points_c[l.b],
                        {PlanarMotionBetween(poses[l.a], poses[l.b]),
                         PlanarMotionBetween(measured[l.a], measured[l.b])},
                        config.link_seed_fit, mount, link_settings);
                    if (searched.fit.inlier_share < config.link_min_fit) continue;
                }
                Link& link = links.emplace_back();
                link.motion = searched.motion;
                link.result = l;
                link.cost =
                    new mapping::ScanConsistencyCost({}, R_sc.data(), mount.t_carriage_sensor);
                link.loss =
                    new ceres::LossFunctionWrapper(LinkLoss(0, config), ceres::TAKE_OWNERSHIP);
                problem.AddResidualBlock(mapping::ScanConsistencyCost::Create(link.cost), link.loss,
                                         poses[l.a].data(), poses[l.b].data());
            }
            result.link_search_s += Seconds(search_start);
        };
        // Close the loops: each searched link associated at its searched motion (a loop's drift
        // can leave the current poses too far apart for eq. 3's nearest neighbours), without the
        // robust loss (the search verified it), all poses solved.
        const auto close_loops = [&]() {
            const auto close_start = Clock::now();
            for (Link& link : links) {
                const PoseBlock& a = poses[link.result.a];
                const PoseBlock at_b = ComposePlanar(a, link.motion, poses[link.result.b]);
                link.association = mapping::AssociatePair(
                    *prepared.trees[link.result.a], input.points_s[link.result.a],
                    prepared.information[link.result.a], prepared.points_c[link.result.b],
                    ToPose(a), ToPose(at_b), mount, config.alpha,
                    mapping::LargestPointVariance(config.point_sd_m, config.point_normal_sd_m),
                    config.point_stride, link.guesses);
                link.cost->Reset(link.association.inliers);
                link.loss->Reset(nullptr, ceres::TAKE_OWNERSHIP);
            }
            ceres::Solver::Options close = solver_options;
            close.max_num_iterations = config.link_close_iterations;
            ceres::Solver::Summary summary;
            ceres::Solve(close, &problem, &summary);
            result.optimisation_s += Seconds(close_start);
            mapping::CheckFinitePoses(poses.front().data(), n, input.t);
        };
        add_links();
        if (search_links && !links.empty()) {
            close_loops();
            if (config.heading_span_scans > 0) {
                mapping::AddHeadingSpanTerms(problem, poses, measured,
                                             static_cast<std::size_t>(config.heading_span_scans));
            }
        }
        if (!links.empty()) {
            result.converged = alternate();
            // A link whose returns mostly find nothing near at the solution joined scans that do
            // not see the same surfaces (or a place that changed): left out, the rest solved again.
            bool rejected = false;
            for (Link& link : links) {
                const double share = link.result.associated
                                         ? static_cast<double>(link.result.inliers) /
                                               static_cast<double>(link.result.associated)
                                         : 0.0;
                if (share >= config.link_min_inliers) continue;
                link.result.rejected = rejected = true;
                link.cost->Reset({});
            }
            if (rejected) result.converged = alternate();
        }
    }
    for (const Link& link : links) result.links.push_back(link.result);
    for (std::size_t s = 1; s < n; ++s) result.consecutive_pairs += scan_costs[s] != nullptr;
    for (std::string& warning : mapping::LinkWarnings(result.links, input.t, config))
        result.warnings.push_back(std::move(warning));

    result.poses.reserve(n);
    for (const PoseBlock& b : poses) result.poses.push_back(ToPose(b));
    return result;
}

std::vector<Eigen::Vector3d> WorldPoints(const MappingInput& input,
                                         const std::vector<Pose>& poses) {
    if (poses.size() != input.points_s.size()) {
        throw Error("WorldPoints: " + std::to_string(poses.size()) + " poses for " +
                    std::to_string(input.points_s.size()) + " scans");
    }
    const Eigen::Isometry3d T_cs = input.mount.Transform();
    std::vector<Eigen::Vector3d> points;
    for (std::size_t s = 0; s < poses.size(); ++s) {
        const Eigen::Isometry3d T_ws = poses[s].Transform() * T_cs;
        for (const Eigen::Vector2d& p : input.points_s[s])
            points.push_back(T_ws * Eigen::Vector3d(p.x(), p.y(), 0.0));
    }
    return points;
}

}  // namespace sistr::mapping
