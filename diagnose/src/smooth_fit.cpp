// The smooth fit of spec 6.1's correlates (smooth_fit.hpp). The samples are first pooled into
// fine bins of x (each distinct value when there are few, as beams are; else equal-count bins),
// keeping per bin and half the count, the sum of y and of y^2: every candidate is a function of
// the fine bin, so its least-squares fit and its held-out sum of squares come from those sums
// exactly, and a fit costs the number of bins, not of samples.
#include "sistr/diagnose/smooth_fit.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <numeric>
#include <optional>

namespace sistr::diagnose {
// Named apart: the unity build joins this file's helpers with the effect fits'.
namespace smooth_fit_internal {
namespace {

constexpr std::size_t kMaxFineBins = 256;
constexpr std::size_t kMaxDistinct = 512;  // more distinct values than this: equal-count bins
constexpr int kMaxHarmonics = 4;
constexpr int kSplineKnots[] = {0, 1, 2, 3, 5, 8};
constexpr int kBinCounts[] = {2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 256, 512};

struct FineBin {
    double x_mean = 0.0, x_min = 0.0, x_max = 0.0;
    double n[2] = {0, 0}, sy[2] = {0, 0}, syy[2] = {0, 0};
    double N() const { return n[0] + n[1]; }
};

// A candidate's basis, evaluated at any x (for the fine bins and for the function kept).
using Basis = std::function<Eigen::VectorXd(double)>;

struct Pooled {
    std::vector<FineBin> bins;
    double total[2] = {0, 0};
};

Pooled Pool(std::span<const double> x, std::span<const double> y,
            std::span<const std::uint8_t> fold) {
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(y[i])) order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    std::size_t distinct = 0;
    for (std::size_t k = 0; k < order.size(); ++k)
        if (k == 0 || x[order[k]] != x[order[k - 1]]) ++distinct;
    const std::size_t per_bin =
        distinct <= kMaxDistinct ? 1 : (order.size() + kMaxFineBins - 1) / kMaxFineBins;
    Pooled p;
    std::size_t in_bin = 0;
    for (std::size_t k = 0; k < order.size(); ++k) {
        const std::size_t i = order[k];
        // A bin closes only between distinct values, so a value lies in one bin.
        if (p.bins.empty() || (x[i] != p.bins.back().x_max && in_bin >= per_bin)) {
            p.bins.push_back({0.0, x[i], x[i], {0, 0}, {0, 0}, {0, 0}});
            in_bin = 0;
        }
        FineBin& b = p.bins.back();
        const int h = fold[i] ? 1 : 0;
        b.x_mean += x[i];
        b.x_max = x[i];
        b.n[h] += 1;
        b.sy[h] += y[i];
        b.syy[h] += y[i] * y[i];
        p.total[h] += 1;
        ++in_bin;
    }
    for (FineBin& b : p.bins) b.x_mean /= b.N();
    return p;
}

// Least squares of the bins' samples of halves `use` (0, 1, or 2 for both) on `basis`.
Eigen::VectorXd Solve(const std::vector<FineBin>& bins, const Basis& basis, int use) {
    const Eigen::Index p = basis(bins.front().x_mean).size();
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(p, p);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(p);
    for (const FineBin& bin : bins) {
        const double n = use == 2 ? bin.N() : bin.n[use];
        if (n == 0) continue;
        const Eigen::VectorXd phi = basis(bin.x_mean);
        a.selfadjointView<Eigen::Lower>().rankUpdate(phi, n);
        b += (use == 2 ? bin.sy[0] + bin.sy[1] : bin.sy[use]) * phi;
    }
    a = a.selfadjointView<Eigen::Lower>();
    // A whisper of ridge keeps an unused basis function (a bin no sample of this half is in) at
    // 0 instead of undefined.
    a.diagonal().array() += 1e-10 * std::max(a.trace() / static_cast<double>(p), 1e-300);
    return a.ldlt().solve(b);
}

// The held-out half `test`'s sum of squares about g and about the training half's mean.
void HeldOut(const std::vector<FineBin>& bins, const Basis& basis, const Eigen::VectorXd& beta,
             double train_mean, int test, double& ss, double& ss0) {
    for (const FineBin& bin : bins) {
        if (bin.n[test] == 0) continue;
        const double g = basis(bin.x_mean).dot(beta);
        ss += bin.syy[test] - 2 * g * bin.sy[test] + bin.n[test] * g * g;
        ss0 +=
            bin.syy[test] - 2 * train_mean * bin.sy[test] + bin.n[test] * train_mean * train_mean;
    }
}

double Mean(const std::vector<FineBin>& bins, int h) {
    double n = 0, s = 0;
    for (const FineBin& b : bins) n += b.n[h], s += b.sy[h];
    return n > 0 ? s / n : 0.0;
}

// A candidate: its basis made from the halves it may look at (`use`: the training half, or 2).
struct SmoothCandidate {
    SmoothFunction shape;  // basis kind and its structure (bins, knots, period), no coefficients
    Basis basis;
};
using MakeSmoothCandidate = std::function<std::optional<SmoothCandidate>(int use)>;

// Two-fold cross-validated explained fraction of a candidate family.
double CrossValidated(const Pooled& p, const MakeSmoothCandidate& make) {
    double ss = 0.0, ss0 = 0.0;
    for (int train = 0; train < 2; ++train) {
        const std::optional<SmoothCandidate> c = make(train);
        if (!c) return -std::numeric_limits<double>::infinity();
        HeldOut(p.bins, c->basis, Solve(p.bins, c->basis, train), Mean(p.bins, train), 1 - train,
                ss, ss0);
    }
    return ss0 > 0.0 ? 1.0 - ss / ss0 : 0.0;
}

// Binned means over groups of consecutive fine bins, about `groups` of equal count, each with at
// least `min_per_bin` samples of both halves (the structure does not depend on y: both halves'
// counts may be looked at).
std::optional<SmoothCandidate> Binned(const std::vector<FineBin>& bins, int groups,
                                      int min_per_bin) {
    double total = 0;
    for (const FineBin& b : bins) total += b.N();
    std::vector<double> edges;
    double n = 0, n0 = 0, n1 = 0;
    for (std::size_t k = 0; k < bins.size(); ++k) {
        n += bins[k].N(), n0 += bins[k].n[0], n1 += bins[k].n[1];
        const bool full = n >= total / groups && n0 >= min_per_bin && n1 >= min_per_bin;
        if (full && k + 1 < bins.size()) {
            edges.push_back(0.5 * (bins[k].x_max + bins[k + 1].x_min));
            n = n0 = n1 = 0;
        }
    }
    // The last group short: joined to the one before.
    if (!edges.empty() && (n0 < min_per_bin || n1 < min_per_bin)) edges.pop_back();
    if (edges.empty()) return std::nullopt;
    edges.push_back(std::numeric_limits<double>::infinity());
    SmoothCandidate c;
    c.shape.basis = SmoothBasis::kBinnedMeans;
    c.shape.bin_edges = edges;
    c.basis = [edges](double x) {
        Eigen::VectorXd phi = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(edges.size()));
        phi(std::upper_bound(edges.begin(), edges.end() - 1, x) - edges.begin()) = 1.0;
        return phi;
    };
    return c;
}

// Cubic regression spline (truncated power basis on x scaled to [0, 1]), knots at quantiles.
std::optional<SmoothCandidate> Spline(const std::vector<FineBin>& bins, double lo, double hi,
                                      int knots) {
    if (bins.size() < static_cast<std::size_t>(2 * (4 + knots))) return std::nullopt;
    double total = 0;
    for (const FineBin& b : bins) total += b.N();
    std::vector<double> kx;
    double n = 0;
    std::size_t k = 0;
    for (int j = 1; j <= knots; ++j) {
        while (k < bins.size() && n < total * j / (knots + 1)) n += bins[k++].N();
        kx.push_back(bins[std::min(k, bins.size() - 1)].x_mean);
    }
    SmoothCandidate c;
    c.shape.basis = SmoothBasis::kCubicSpline;
    c.shape.knots = kx;
    const double span = hi - lo;
    c.basis = [kx, lo, span](double x) {
        Eigen::VectorXd phi(static_cast<Eigen::Index>(4 + kx.size()));
        const double u = (x - lo) / span;
        phi.head<4>() << 1.0, u, u * u, u * u * u;
        for (std::size_t j = 0; j < kx.size(); ++j) {
            const double d = std::max(0.0, u - (kx[j] - lo) / span);
            phi(static_cast<Eigen::Index>(4 + j)) = d * d * d;
        }
        return phi;
    };
    return c;
}

Basis FourierBasis(double period, int harmonics) {
    return [period, harmonics](double x) {
        Eigen::VectorXd phi(1 + 2 * harmonics);
        phi(0) = 1.0;
        for (int h = 1; h <= harmonics; ++h) {
            const double a = 2.0 * M_PI * h * x / period;
            phi(2 * h - 1) = std::cos(a);
            phi(2 * h) = std::sin(a);
        }
        return phi;
    };
}

// The fundamental period that one harmonic fits best on halves `use`: a periodogram from half a
// cycle over the span to 0.45 cycles per sample spacing, in quarters of the span's frequency
// resolution, refined by golden section between the best one's neighbours.
double BestPeriod(const std::vector<FineBin>& bins, double lo, double hi, int use) {
    double spacing = hi - lo;
    for (std::size_t k = 1; k < bins.size(); ++k)
        spacing = std::min(spacing, bins[k].x_mean - bins[k - 1].x_mean);
    const double span = hi - lo + spacing;
    auto sse = [&](double nu) {
        const Basis basis = FourierBasis(1.0 / nu, 1);
        const Eigen::VectorXd beta = Solve(bins, basis, use);
        double ss = 0.0;
        for (const FineBin& b : bins) {
            const double n = use == 2 ? b.N() : b.n[use];
            const double sy = use == 2 ? b.sy[0] + b.sy[1] : b.sy[use];
            const double g = basis(b.x_mean).dot(beta);
            ss += -2 * g * sy + n * g * g;  // sum of y^2 is the same for every frequency
        }
        return ss;
    };
    const double step = 0.25 / span, nu_max = 0.45 / spacing;
    double best_nu = 0.5 / span, best = std::numeric_limits<double>::infinity();
    for (double nu = 0.5 / span; nu <= nu_max; nu += step) {
        const double v = sse(nu);
        if (v < best) best = v, best_nu = nu;
    }
    double a = std::max(0.5 / span, best_nu - step), b = std::min(nu_max, best_nu + step);
    const double r = 0.5 * (std::sqrt(5.0) - 1.0);
    double c = b - r * (b - a), d = a + r * (b - a), fc = sse(c), fd = sse(d);
    for (int i = 0; i < 30; ++i) {
        if (fc < fd) {
            b = d, d = c, fd = fc, c = b - r * (b - a), fc = sse(c);
        } else {
            a = c, c = d, fc = fd, d = a + r * (b - a), fd = sse(d);
        }
    }
    return 2.0 / (a + b);
}

std::optional<SmoothCandidate> Fourier(const std::vector<FineBin>& bins, double lo, double hi,
                                       int harmonics, int use) {
    const double period = BestPeriod(bins, lo, hi, use);
    if (bins.size() < static_cast<std::size_t>(4 * harmonics + 2)) return std::nullopt;
    SmoothCandidate c;
    c.shape.basis = SmoothBasis::kFourier;
    c.shape.period = period;
    c.shape.harmonics = harmonics;
    c.basis = FourierBasis(period, harmonics);
    return c;
}

std::string FormatNumber(const char* format, double v) {
    char text[64];
    std::snprintf(text, sizeof(text), format, v);
    return text;
}

}  // namespace
}  // namespace smooth_fit_internal

double SmoothFunction::operator()(double x) const {
    switch (basis) {
        case SmoothBasis::kNone:
            return 0.0;
        case SmoothBasis::kBinnedMeans: {
            const auto i =
                std::upper_bound(bin_edges.begin(), bin_edges.end() - 1, x) - bin_edges.begin();
            return coefficients[static_cast<std::size_t>(i)];
        }
        case SmoothBasis::kCubicSpline: {
            // Beyond the samples' domain the spline is held at its ends (no extrapolated cubic).
            const double span = x_hi - x_lo, u = (std::clamp(x, x_lo, x_hi) - x_lo) / span;
            double g = coefficients[0] +
                       u * (coefficients[1] + u * (coefficients[2] + u * coefficients[3]));
            for (std::size_t j = 0; j < knots.size(); ++j) {
                const double d = std::max(0.0, u - (knots[j] - x_lo) / span);
                g += coefficients[4 + j] * d * d * d;
            }
            return g;
        }
        case SmoothBasis::kFourier: {
            double g = coefficients[0];
            for (int h = 1; h <= harmonics; ++h) {
                const double a = 2.0 * M_PI * h * x / period;
                g += coefficients[static_cast<std::size_t>(2 * h - 1)] * std::cos(a) +
                     coefficients[static_cast<std::size_t>(2 * h)] * std::sin(a);
            }
            return g;
        }
    }
    return 0.0;
}

std::string SmoothFunction::Form(std::string_view variable) const {
    using smooth_fit_internal::FormatNumber;
    const std::string v(variable);
    switch (basis) {
        case SmoothBasis::kNone:
            return "nothing fitted in " + v;
        case SmoothBasis::kBinnedMeans:
            return "binned means in " + v + ", " + std::to_string(bin_edges.size()) +
                   " equal-count bins";
        case SmoothBasis::kCubicSpline:
            return "cubic spline in " + v + ", " + std::to_string(knots.size()) + " interior knot" +
                   (knots.size() == 1 ? "" : "s");
        case SmoothBasis::kFourier:
            return "Fourier series in " + v + ", period " + FormatNumber("%.4g", period) + ", " +
                   std::to_string(harmonics) + " harmonic" + (harmonics == 1 ? "" : "s");
    }
    return "";
}

SmoothFunction FitSmooth(std::span<const double> x, std::span<const double> y,
                         std::span<const std::uint8_t> fold, const SmoothFitOptions& options) {
    using namespace smooth_fit_internal;
    SmoothFunction none;
    const Pooled p = Pool(x, y, fold);
    if (p.bins.size() < 2 || p.total[0] < 2 * options.min_per_bin ||
        p.total[1] < 2 * options.min_per_bin)
        return none;
    const double lo = p.bins.front().x_mean, hi = p.bins.back().x_mean;

    // Every family's candidates, each a function of the halves it may be built from.
    std::vector<MakeSmoothCandidate> family;
    for (int groups : kBinCounts) {
        if (static_cast<std::size_t>(groups) > 2 * p.bins.size()) break;
        family.push_back([&, groups](int) { return Binned(p.bins, groups, options.min_per_bin); });
    }
    for (int knots : kSplineKnots)
        family.push_back([&, knots](int) { return Spline(p.bins, lo, hi, knots); });
    if (options.periodic) {
        for (int h = 1; h <= kMaxHarmonics; ++h)
            family.push_back([&, h](int use) { return Fourier(p.bins, lo, hi, h, use); });
    }
    double best_f = -std::numeric_limits<double>::infinity();
    const MakeSmoothCandidate* best = nullptr;
    for (const MakeSmoothCandidate& make : family) {
        const double f = CrossValidated(p, make);
        if (f > best_f) best_f = f, best = &make;
    }
    if (best == nullptr) return none;
    std::optional<SmoothCandidate> c = (*best)(2);
    if (!c) return none;
    SmoothFunction g = c->shape;
    const Eigen::VectorXd beta = Solve(p.bins, c->basis, 2);
    g.coefficients.assign(beta.data(), beta.data() + beta.size());
    g.size = static_cast<int>(beta.size());
    g.explained_fraction = std::clamp(best_f, 0.0, 1.0);
    g.x_lo = lo;
    g.x_hi = hi;
    return g;
}

}  // namespace sistr::diagnose
