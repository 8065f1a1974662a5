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
#include "initial_guess.hpp"
#include "link_motion.hpp"
#include "mapping_checks.hpp"
#include "odometry_heading.hpp"
#include "pair_search.hpp"
#include "patch_terms.hpp"
#include "point_information.hpp"
#include "pose_blocks.hpp"
#include "pose_prior_cost.hpp"
#include "prepared_scans.hpp"
#include "scan_association.hpp"
#include "scan_consistency_cost.hpp"
#include "scan_links.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/mapping.hpp"

namespace sistr::mapping {

namespace {

using mapping::kPoseSize;
using Clock = std::chrono::steady_clock;
// Levenberg-Marquardt iterations for a minimisation whose every step was rejected.
constexpr int kRetryIterations = 10;

double Seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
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
    // The surface patches' plane terms once they are in the problem (patch_root_m).
    PatchTerms patch_terms;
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
            stats.nll_patches = patch_terms.Nll(problem);  // Ceres' cost: half the norm
            stats.nll = stats.nll_prior + stats.nll_differential + stats.nll_scans +
                        stats.nll_patches;  // eq. 5 and the surfaces' planes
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
    // Surfaces many scans see, as planes they share (surface_patches.hpp), found again on the
    // poses each round improves.
    if (config.links == MappingLinks::kConsistent && config.dof == MappingDof::kSixDof &&
        config.patch_root_m > 0.0) {
        for (int round = 0; round < config.patch_rounds; ++round) {
            const auto patch_start = Clock::now();
            const PatchTerms::Counts counts =
                patch_terms.Replace(problem, poses, prepared.points_c, input.t, config);
            result.surface_patches = counts.patches;
            result.patch_observations = counts.observations;
            result.patch_search_s += Seconds(patch_start);
            result.converged = alternate();
        }
        patch_terms.RemoveFrom(problem);
    }
    for (const Link& link : links) result.links.push_back(link.result);
    for (std::size_t s = 1; s < n; ++s) result.consecutive_pairs += scan_costs[s] != nullptr;
    for (std::string& warning : mapping::LinkWarnings(result.links, input.t, config))
        result.warnings.push_back(std::move(warning));

    result.poses.reserve(n);
    for (const PoseBlock& b : poses) result.poses.push_back(ToPose(b));
    return result;
}

}  // namespace sistr::mapping
