#include "sistr/diagnose/odometry_calibration.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string>

#include "odometry_motion_cost.hpp"
#include "sistr/core/error.hpp"

namespace sistr::diagnose {
namespace {

// A residual beyond this many sds is an odometry slip, not information (Cauchy's scale).
constexpr double kLossScale = 3.0;
constexpr std::size_t kMinPairs = 20;
constexpr std::size_t kJackknifeBlocks = 20;

double Wrap(double angle) {
    return angle - 2.0 * std::numbers::pi * std::round(angle / (2.0 * std::numbers::pi));
}

struct PlanarPose {
    double x = 0.0, y = 0.0, heading = 0.0;
};

PlanarPose SensorPose(const Pose& carriage, const Pose& mount) {
    const Eigen::Isometry3d T = carriage.Transform() * mount.Transform();
    return {T.translation().x(), T.translation().y(),
            std::atan2(T.linear()(1, 0), T.linear()(0, 0))};
}

// Samples closer than this in time are one reading (an import spreads equal stamps by a
// microsecond; between them the interpolation would be a step, whose slope stalls the fit).
constexpr double kSameReadingS = 1e-3;

PlanarOdometry OdometryOf(const std::vector<GantrySample>& samples) {
    PlanarOdometry o;
    for (const GantrySample& s : samples) {
        const double yaw = s.encoder[Axis::kYaw];
        if (!o.t.empty() && s.t - o.t.back() < kSameReadingS) {  // the later reading stands
            o.x.back() = s.encoder[Axis::kX];
            o.y.back() = s.encoder[Axis::kY];
            const double previous = o.yaw.size() > 1 ? o.yaw[o.yaw.size() - 2] : yaw;
            o.yaw.back() = o.yaw.size() > 1 ? previous + Wrap(yaw - previous) : yaw;
            continue;
        }
        o.t.push_back(s.t);
        o.x.push_back(s.encoder[Axis::kX]);
        o.y.push_back(s.encoder[Axis::kY]);
        o.yaw.push_back(o.yaw.empty() ? yaw : o.yaw.back() + Wrap(yaw - o.yaw.back()));
    }
    const std::size_t n = o.t.size();
    const auto rate = [&](const std::vector<double>& p, std::size_t i) {
        const std::size_t a = i == 0 ? 0 : i - 1, b = std::min(i + 1, n - 1);
        return b > a ? (p[b] - p[a]) / (o.t[b] - o.t[a]) : 0.0;
    };
    for (std::size_t i = 0; i < n; ++i) {
        o.vx.push_back(rate(o.x, i));
        o.vy.push_back(rate(o.y, i));
        o.vyaw.push_back(rate(o.yaw, i));
    }
    return o;
}

std::vector<ScanPairMotion> PairsOf(const OdometryCalibrationInput& input) {
    std::vector<ScanPairMotion> pairs;
    const double t0 = input.odometry.front().t, t1 = input.odometry.back().t;
    for (std::size_t k = 0; k + 1 < input.scan_t.size(); ++k) {
        const double ta = input.scan_t[k], tb = input.scan_t[k + 1];
        if (tb - ta > input.max_pair_gap_s || tb <= ta || ta < t0 || tb > t1) continue;
        const PlanarPose a = SensorPose(input.carriage[k], input.mount);
        const PlanarPose b = SensorPose(input.carriage[k + 1], input.mount);
        const double c = std::cos(a.heading), s = std::sin(a.heading);
        const double dx = b.x - a.x, dy = b.y - a.y;
        pairs.push_back({ta, tb, {c * dx + s * dy, -s * dx + c * dy}, Wrap(b.heading - a.heading)});
    }
    return pairs;
}

struct Problem {
    const PlanarOdometry& odometry;
    const PlanarMount& mount;
    double sd_t, sd_h;
};

// The fitted {tau, delta} over every pair but those of [skip0, skip1) (the jackknife's block).
std::array<double, 2> Fit(const Problem& p, const std::vector<ScanPairMotion>& pairs,
                          std::size_t skip0, std::size_t skip1,
                          const OdometryCalibrationTerms& terms, std::array<double, 2> start) {
    ceres::Problem problem;
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        if (k >= skip0 && k < skip1) continue;
        problem.AddResidualBlock(
            OdometryMotionCost::Create(p.odometry, pairs[k], p.mount, p.sd_t, p.sd_h),
            new ceres::CauchyLoss(kLossScale), start.data());
    }
    std::vector<int> held;
    if (!terms.latency) held.push_back(0);
    if (!terms.mount_yaw) held.push_back(1);
    if (held.size() == 2) return start;
    if (!held.empty()) problem.SetManifold(start.data(), new ceres::SubsetManifold(2, held));
    ceres::Solver::Options options;
    options.linear_solver_type = ceres::DENSE_QR;
    options.max_num_iterations = 50;
    options.num_threads = 1;
    options.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(options, &problem, &summary);
    return start;
}

// Per pair: [translation error x, y (m), heading error (rad)].
std::vector<std::array<double, 3>> Residuals(const Problem& p,
                                             const std::vector<ScanPairMotion>& pairs,
                                             const std::array<double, 2>& parameters) {
    std::vector<std::array<double, 3>> out;
    for (const ScanPairMotion& pair : pairs) {
        const OdometryMotionCost cost(p.odometry, pair, p.mount, 1.0, 1.0);
        std::array<double, 3> r{};
        cost(parameters.data(), r.data());
        out.push_back(r);
    }
    return out;
}

double RobustSd(std::vector<double> values, double floor) {
    for (double& v : values) v = std::abs(v);
    auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    return std::max(1.4826 * *middle, floor);
}

// The cost has a local minimum wherever the odometry's jerky motion lines up with the scans' at
// another shift: the latency starts from the best of a grid (kGridStepS over +-kGridHalfWidthS),
// not from 0.
constexpr double kGridHalfWidthS = 0.5;
constexpr double kGridStepS = 0.005;

double GridLatency(const Problem& p, const std::vector<ScanPairMotion>& pairs) {
    double best = 0.0, best_cost = std::numeric_limits<double>::infinity();
    const ceres::CauchyLoss loss(kLossScale);
    const int steps = static_cast<int>(std::lround(kGridHalfWidthS / kGridStepS));
    for (int i = -steps; i <= steps; ++i) {
        const double tau = i * kGridStepS;
        double cost = 0.0;
        for (const std::array<double, 3>& r : Residuals(p, pairs, {tau, 0.0})) {
            double rho[3];
            loss.Evaluate(
                (r[0] * r[0] + r[1] * r[1]) / (p.sd_t * p.sd_t) + r[2] * r[2] / (p.sd_h * p.sd_h),
                rho);
            cost += rho[0];
        }
        if (cost < best_cost) best_cost = cost, best = tau;
    }
    return best;
}

MotionFit Summarise(const Problem& p, const std::vector<ScanPairMotion>& pairs,
                    const std::array<double, 2>& parameters) {
    MotionFit fit;
    fit.pairs = pairs.size();
    const ceres::CauchyLoss loss(kLossScale);
    double st = 0.0, sh = 0.0;
    for (const std::array<double, 3>& r : Residuals(p, pairs, parameters)) {
        st += r[0] * r[0] + r[1] * r[1];
        sh += r[2] * r[2];
        const double s =
            (r[0] * r[0] + r[1] * r[1]) / (p.sd_t * p.sd_t) + r[2] * r[2] / (p.sd_h * p.sd_h);
        double rho[3];
        loss.Evaluate(s, rho);
        fit.nll += 0.5 * rho[0];
    }
    const double n = static_cast<double>(std::max<std::size_t>(pairs.size(), 1));
    fit.rms_translation_m = std::sqrt(st / n);
    fit.rms_heading_rad = std::sqrt(sh / n);
    return fit;
}

}  // namespace

OdometryCalibration CalibrateAgainstOdometry(const OdometryCalibrationInput& input,
                                             const OdometryCalibrationTerms& terms) {
    if (input.scan_t.size() != input.carriage.size())
        throw Error("odometry calibration: " + std::to_string(input.scan_t.size()) +
                    " scan times but " + std::to_string(input.carriage.size()) + " map poses");
    if (input.odometry.size() < 2)
        throw Error("odometry calibration: the recording has " +
                    std::to_string(input.odometry.size()) +
                    " odometry samples (gantry.csv); at least 2 are needed");
    const PlanarOdometry odometry = OdometryOf(input.odometry);
    const std::vector<ScanPairMotion> pairs = PairsOf(input);
    if (pairs.size() < kMinPairs)
        throw Error("odometry calibration: " + std::to_string(pairs.size()) +
                    " pairs of consecutive scans within the odometry's time and at most " +
                    std::to_string(input.max_pair_gap_s) + " s apart; at least " +
                    std::to_string(kMinPairs) + " are needed");
    const Eigen::Matrix3d R_mount = input.mount.Rotation();
    const PlanarMount mount{input.mount[Axis::kX], input.mount[Axis::kY],
                            std::atan2(R_mount(1, 0), R_mount(0, 0))};

    // A first fit with generous sds, then the sds the residuals show, then the fit with them. The
    // sds come from the fit with both terms whichever terms are asked for, so that the NLLs of
    // fits with different terms compare (the BIC of each term).
    Problem problem{odometry, mount, 0.05, 0.02};
    std::array<double, 2> parameters =
        Fit(problem, pairs, 0, 0, {}, {GridLatency(problem, pairs), 0.0});
    std::vector<double> translation, heading;
    for (const std::array<double, 3>& r : Residuals(problem, pairs, parameters)) {
        translation.push_back(r[0]);
        translation.push_back(r[1]);
        heading.push_back(r[2]);
    }
    problem.sd_t = RobustSd(translation, 1e-3);
    problem.sd_h = RobustSd(heading, 1e-4);
    if (!terms.latency) parameters[0] = 0.0;
    if (!terms.mount_yaw) parameters[1] = 0.0;
    parameters = Fit(problem, pairs, 0, 0, terms, parameters);

    OdometryCalibration c;
    c.latency_s = parameters[0];
    c.mount_yaw_rad = parameters[1];
    c.sd_translation_m = problem.sd_t;
    c.sd_heading_rad = problem.sd_h;
    c.before = Summarise(problem, pairs, {0.0, 0.0});
    c.after = Summarise(problem, pairs, parameters);

    // Delete-one-block jackknife: blocks of contiguous pairs carry the odometry's correlated
    // errors together.
    c.blocks = std::min(kJackknifeBlocks, pairs.size() / 5);
    std::vector<std::array<double, 2>> leave_out;
    for (std::size_t b = 0; b < c.blocks; ++b) {
        const std::size_t first = b * pairs.size() / c.blocks;
        const std::size_t last = (b + 1) * pairs.size() / c.blocks;
        leave_out.push_back(Fit(problem, pairs, first, last, terms, parameters));
    }
    for (int i = 0; i < 2; ++i) {
        double mean = 0.0;
        for (const auto& estimate : leave_out) mean += estimate[i];
        mean /= static_cast<double>(c.blocks);
        double ss = 0.0;
        for (const auto& estimate : leave_out) ss += (estimate[i] - mean) * (estimate[i] - mean);
        const double se =
            std::sqrt(ss * static_cast<double>(c.blocks - 1) / static_cast<double>(c.blocks));
        (i == 0 ? c.latency_se_s : c.mount_yaw_se_rad) = se;
    }
    return c;
}

}  // namespace sistr::diagnose
