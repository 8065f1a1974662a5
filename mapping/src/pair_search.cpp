#include "pair_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "point_information.hpp"
#include "pose_math.hpp"

namespace sistr::mapping {

namespace {

constexpr double kInitialGateM = 1.0;  // first ICP gate: odometry's translation error in a turn
constexpr double kGateShrink = 0.7;    // per ICP iteration, down to eq. 3's sqrt(alpha) sd
constexpr int kMinPairs = 5;
// Every start runs three point-to-point ICP iterations on every 8th return (enough to rank
// them); the best two are refined on the pair's score (RefineOnScore) on every 4th, and the
// better of those on all of them.
constexpr int kCoarseStride = 8;
constexpr int kCoarseIterations = 3;
constexpr std::size_t kRefinedStarts = 2;
constexpr int kScreenStride = 4;
constexpr int kMaxRefineIterations = 20;
// The refinement stops once a step moves the pose less than this. Stopping at 3 mm and 3e-4 rad
// instead made the search 10-20 % faster and the whole mapping slower: the alternation of eq. 5
// then takes more rounds from the looser start.
constexpr double kRefinedStepM = 1e-3;
constexpr double kRefinedStepRad = 1e-4;
constexpr double kAcceptedInlierShare = 0.8;

class PairMatcher {
  public:
    PairMatcher(const ScanTree& tree, const std::vector<Eigen::Vector2d>& previous_points_s,
                const std::vector<Eigen::Vector3d>& previous_points_c,
                const std::vector<Eigen::Matrix2d>& previous_information,
                const std::vector<Eigen::Vector3d>& current_points_c, const MountGeometry& mount,
                double truncated_beyond_m2)
        : tree_(tree),
          previous_points_s_(previous_points_s),
          previous_points_c_(previous_points_c),
          previous_information_(previous_information),
          current_points_c_(current_points_c),
          R_sc_(mount.R_carriage_sensor.transpose()),
          t_cs_(mount.t_carriage_sensor),
          truncated_beyond_m2_(truncated_beyond_m2),
          guesses_(current_points_c.size(), ScanTree::kNone) {}

    // Current point i under motion m in the previous sensor frame's plane.
    Eigen::Vector2d InPreviousSensor(std::size_t i, const PlanarMotion& m) const {
        const double c = std::cos(m.yaw), s = std::sin(m.yaw);
        const Eigen::Vector3d& p = current_points_c_[i];
        const Eigen::Vector3d p_previous(c * p.x() - s * p.y() + m.x, s * p.x() + c * p.y() + m.y,
                                         p.z());
        return (R_sc_ * (p_previous - t_cs_)).head<2>();
    }

    // Point-to-point ICP in the plane from m, the gate shrinking to final_gate_m.
    PlanarMotion Refine(PlanarMotion m, double initial_gate_m, double final_gate_m, int stride,
                        int max_iterations) const {
        double gate = std::max(initial_gate_m, final_gate_m);
        for (int iteration = 0; iteration < max_iterations; ++iteration) {
            Eigen::Vector2d mean_a = Eigen::Vector2d::Zero(), mean_b = Eigen::Vector2d::Zero();
            pairs_a_.clear();
            pairs_b_.clear();
            std::size_t last = ScanTree::kNone;
            for (std::size_t i = 0; i < current_points_c_.size();
                 i += static_cast<std::size_t>(stride)) {
                double d2 = 0.0;
                const std::size_t j =
                    tree_.NearestWithin(InPreviousSensor(i, m), gate * gate, GuessFor(i, last), d2);
                if (j == ScanTree::kNone) continue;
                guesses_[i] = last = j;
                pairs_a_.push_back(current_points_c_[i].head<2>());
                pairs_b_.push_back(previous_points_c_[j].head<2>());
                mean_a += pairs_a_.back();
                mean_b += pairs_b_.back();
            }
            if (static_cast<int>(pairs_a_.size()) < kMinPairs) return m;
            mean_a /= static_cast<double>(pairs_a_.size());
            mean_b /= static_cast<double>(pairs_b_.size());
            // Closed-form 2-D rigid fit of b ~ R a + t (Umeyama without scale).
            double sxx = 0.0, sxy = 0.0, syx = 0.0, syy = 0.0;
            for (std::size_t k = 0; k < pairs_a_.size(); ++k) {
                const Eigen::Vector2d a = pairs_a_[k] - mean_a, b = pairs_b_[k] - mean_b;
                sxx += a.x() * b.x();
                sxy += a.x() * b.y();
                syx += a.y() * b.x();
                syy += a.y() * b.y();
            }
            const double yaw = std::atan2(sxy - syx, sxx + syy);
            const double c = std::cos(yaw), s = std::sin(yaw);
            const PlanarMotion next{mean_b.x() - (c * mean_a.x() - s * mean_a.y()),
                                    mean_b.y() - (s * mean_a.x() + c * mean_a.y()), yaw};
            const bool still = std::hypot(next.x - m.x, next.y - m.y) < 1e-3 &&
                               std::abs(WrapAngle(next.yaw - m.yaw)) < 1e-4;
            m = next;
            if (still && gate <= final_gate_m) break;
            gate = std::max(final_gate_m, gate * kGateShrink);
        }
        return m;
    }

    // Gauss-Newton from m on the pair's own score (what SearchPairMotion ranks by): eq. 3 over
    // every stride-th current point, each against its nearest previous point under that point's
    // B^-1 and truncated at alpha (no pull beyond it), plus eq. 2's pull towards the measured
    // motion. B^-1 weighs mostly across the wall a point lies on, so this is point-to-line ICP:
    // a few iterations where point-to-point slides along a corridor for twenty.
    PlanarMotion RefineOnScore(PlanarMotion m, const PlanarMotion& measured,
                               const PairSearchSettings& settings, int point_stride) const {
        const Eigen::Matrix<double, 2, 3> R2 =
            R_sc_.topRows<2>();  // previous carriage -> sensor plane
        const double w_m = 1.0 / (settings.differential_sd_m * settings.differential_sd_m);
        const double w_rad = 1.0 / (settings.differential_sd_rad * settings.differential_sd_rad);
        for (int iteration = 0; iteration < kMaxRefineIterations; ++iteration) {
            const double c = std::cos(m.yaw), s = std::sin(m.yaw);
            Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
            Eigen::Vector3d g = Eigen::Vector3d::Zero();
            int used = 0;
            ForEachNearest(m, point_stride, [&](std::size_t i, const Nearest& n) {
                if (n.j == ScanTree::kNone || n.mahalanobis >= settings.alpha) return;
                const Eigen::Vector3d& p = current_points_c_[i];
                Eigen::Matrix<double, 2, 3> J;  // dq / d(x, y, yaw)
                J.col(0) = R2.col(0);
                J.col(1) = R2.col(1);
                J.col(2) = R2 * Eigen::Vector3d(-s * p.x() - c * p.y(), c * p.x() - s * p.y(), 0.0);
                H.noalias() += J.transpose() * previous_information_[n.j] * J;
                g.noalias() += J.transpose() * n.Wd;
                ++used;
            });
            if (used < kMinPairs) return m;
            H.diagonal() += Eigen::Vector3d(w_m, w_m, w_rad);
            g += Eigen::Vector3d(w_m * (m.x - measured.x), w_m * (m.y - measured.y),
                                 w_rad * WrapAngle(m.yaw - measured.yaw));
            const Eigen::Vector3d step = H.ldlt().solve(-g);
            if (!step.allFinite()) return m;
            m = {m.x + step.x(), m.y + step.y(), m.yaw + step.z()};
            if (std::hypot(step.x(), step.y()) < kRefinedStepM &&
                std::abs(step.z()) < kRefinedStepRad)
                break;
        }
        return m;
    }

    struct ScanScore {
        double nll = 0.0;           // sum_i min[alpha, d_i^T B_j^-1 d_i] (eq. 3 without the 1/2)
        double inlier_share = 0.0;  // of the points scored, those below alpha
    };

    // Eq. 3 of the pair at m, over every stride-th current point.
    ScanScore ScanTerm(const PlanarMotion& m, double alpha, int stride) const {
        ScanScore score;
        std::size_t inliers = 0, scored = 0;
        ForEachNearest(m, stride, [&](std::size_t, const Nearest& n) {
            ++scored;
            if (n.j == ScanTree::kNone) {  // farther than any B reaches: truncated
                score.nll += alpha;
                return;
            }
            score.nll += std::min(alpha, n.mahalanobis);
            inliers += n.mahalanobis < alpha ? 1 : 0;
        });
        score.inlier_share =
            scored > 0 ? static_cast<double>(inliers) / static_cast<double>(scored) : 0.0;
        return score;
    }

  private:
    // A current point's nearest previous point within eq. 3's reach (j, or kNone beyond it), the
    // offset d between them in the previous sensor frame, B^-1 d there, and d^T B^-1 d.
    struct Nearest {
        std::size_t j = ScanTree::kNone;
        Eigen::Vector2d d = Eigen::Vector2d::Zero(), Wd = Eigen::Vector2d::Zero();
        double mahalanobis = 0.0;
    };

    // Eq. 3's inner minimisation at motion m for every stride-th current point, in order:
    // visit(i, nearest). Each answer is the next search's guess.
    template <class Visit>
    void ForEachNearest(const PlanarMotion& m, int stride, Visit&& visit) const {
        std::size_t last = ScanTree::kNone;
        for (std::size_t i = 0; i < current_points_c_.size();
             i += static_cast<std::size_t>(stride)) {
            const Eigen::Vector2d q = InPreviousSensor(i, m);
            double d2 = 0.0;
            Nearest n;
            n.j = tree_.NearestWithin(q, truncated_beyond_m2_, GuessFor(i, last), d2);
            if (n.j != ScanTree::kNone) {
                guesses_[i] = last = n.j;
                n.d = q - previous_points_s_[n.j];
                n.Wd = previous_information_[n.j] * n.d;
                n.mahalanobis = n.d.dot(n.Wd);
            }
            visit(i, n);
        }
    }

    // Point i's own last answer, or else the last answer to the point before it: neighbouring
    // beams of the current scan have neighbouring nearest points, so a walk from it is short.
    std::size_t GuessFor(std::size_t i, std::size_t last) const {
        return guesses_[i] != ScanTree::kNone ? guesses_[i] : last;
    }

    const ScanTree& tree_;
    const std::vector<Eigen::Vector2d>& previous_points_s_;
    const std::vector<Eigen::Vector3d>& previous_points_c_;
    const std::vector<Eigen::Matrix2d>& previous_information_;
    const std::vector<Eigen::Vector3d>& current_points_c_;
    Eigen::Matrix3d R_sc_;
    Eigen::Vector3d t_cs_;
    double truncated_beyond_m2_;  // alpha times the largest variance of any B
    mutable std::vector<Eigen::Vector2d> pairs_a_, pairs_b_;
    // Each current point's nearest previous point at the last motion tried: every motion of the
    // search is near the others, so it starts the next search (ScanTree::NearestWithin).
    mutable std::vector<std::size_t> guesses_;
};

// Eq. 2 of the pair (without the 1/2): m against the measured motion, both in the previous frame.
double DifferentialTerm(const PlanarMotion& m, const PlanarMotion& measured,
                        const PairSearchSettings& s) {
    const double dx = (m.x - measured.x) / s.differential_sd_m;
    const double dy = (m.y - measured.y) / s.differential_sd_m;
    const double dyaw = WrapAngle(m.yaw - measured.yaw) / s.differential_sd_rad;
    return dx * dx + dy * dy + dyaw * dyaw;
}

}  // namespace

PlanarMotion SearchPairMotion(const ScanTree& previous_tree,
                              const std::vector<Eigen::Vector2d>& previous_points_s,
                              const std::vector<Eigen::Vector3d>& previous_points_c,
                              const std::vector<Eigen::Matrix2d>& previous_information,
                              const std::vector<Eigen::Vector3d>& current_points_c,
                              const PlanarMotion& measured, const MountGeometry& mount,
                              const PairSearchSettings& settings) {
    const PairMatcher matcher(
        previous_tree, previous_points_s, previous_points_c, previous_information, current_points_c,
        mount,
        settings.alpha * LargestPointVariance(settings.point_sd_m, settings.point_normal_sd_m));
    const double final_gate_m = std::sqrt(settings.alpha) * settings.point_sd_m;
    const int offsets =
        settings.step_rad > 0.0
            ? static_cast<int>(std::floor(settings.search_rad / settings.step_rad + 1e-9))
            : 0;

    // Starts in the order 0, +step, -step, +2 step, ...; when the measured start aligns 80 % of
    // the points, the others are not tried (most pairs: the robot went straight).
    std::vector<std::pair<double, PlanarMotion>> coarse;
    for (int n = 0; n <= 2 * offsets; ++n) {
        const int k = n % 2 == 1 ? (n + 1) / 2 : -(n / 2);
        PlanarMotion start = measured;
        start.yaw += k * settings.step_rad;
        const PlanarMotion refined =
            matcher.Refine(start, kInitialGateM, final_gate_m, kCoarseStride, kCoarseIterations);
        const auto score = matcher.ScanTerm(refined, settings.alpha, kCoarseStride);
        coarse.push_back(
            {kCoarseStride * score.nll + DifferentialTerm(refined, measured, settings), refined});
        if (n == 0 && score.inlier_share >= kAcceptedInlierShare) break;
    }
    std::sort(coarse.begin(), coarse.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    // The best two are refined on every kScreenStride-th point, and only the better of them on all
    // points: when the runner-up ends lower (a third of the CSAIL log's searched pairs), it is
    // nearly always in the same basin, a centimetre or two away.
    PlanarMotion winner = coarse.front().second;
    if (coarse.size() > 1) {
        const int screen_stride = kScreenStride * settings.point_stride;
        double winner_nll = std::numeric_limits<double>::infinity();
        for (std::size_t c = 0; c < coarse.size() && c < kRefinedStarts; ++c) {
            const PlanarMotion refined =
                matcher.RefineOnScore(coarse[c].second, measured, settings, screen_stride);
            const double nll =
                screen_stride * matcher.ScanTerm(refined, settings.alpha, screen_stride).nll +
                DifferentialTerm(refined, measured, settings);
            if (nll < winner_nll) {
                winner_nll = nll;
                winner = refined;
            }
        }
    }
    PlanarMotion best = matcher.RefineOnScore(winner, measured, settings, settings.point_stride);
    const double best_nll = matcher.ScanTerm(best, settings.alpha, settings.point_stride).nll +
                            DifferentialTerm(best, measured, settings);
    // The measured motion itself keeps its place if nothing beats it (a pair without overlap).
    const double measured_nll =
        matcher.ScanTerm(measured, settings.alpha, settings.point_stride).nll;
    if (measured_nll <= best_nll) best = measured;
    return best;
}

PairFit ScorePairMotion(const ScanTree& previous_tree,
                        const std::vector<Eigen::Vector2d>& previous_points_s,
                        const std::vector<Eigen::Vector3d>& previous_points_c,
                        const std::vector<Eigen::Matrix2d>& previous_information,
                        const std::vector<Eigen::Vector3d>& current_points_c, const PlanarMotion& m,
                        const MountGeometry& mount, const PairSearchSettings& settings) {
    const PairMatcher matcher(
        previous_tree, previous_points_s, previous_points_c, previous_information, current_points_c,
        mount,
        settings.alpha * LargestPointVariance(settings.point_sd_m, settings.point_normal_sd_m));
    const auto score = matcher.ScanTerm(m, settings.alpha, settings.point_stride);
    return {score.nll, score.inlier_share};
}

}  // namespace sistr::mapping
