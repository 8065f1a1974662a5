#include "scan_likelihood.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "smoke_table.hpp"

namespace sistr::diagnose {
namespace {

constexpr double kInvSqrt2Pi = 0.3989422804014327;

double NormalCdf(double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); }

// Density (per m) of a reading r, rounded to `unit`, from N(mu, sd): the bin's probability / unit
// (exact when the unit is coarse against the noise, the plain density when it is fine).
double QuantisedDensity(double r, double mu, double sd, double unit) {
    if (unit < 0.25 * sd) {
        const double z = (r - mu) / sd;
        // exp below -746 is 0 anyway; libm's underflow path (errno) would cost a tenth of a fit.
        const double exponent = 0.5 * z * z;
        return exponent > 746.0 ? 0.0 : kInvSqrt2Pi / sd * std::exp(-exponent);
    }
    return (NormalCdf((r + unit / 2 - mu) / sd) - NormalCdf((r - unit / 2 - mu) / sd)) / unit;
}

}  // namespace

ScanScore ScoreScans(const ScanObservations& obs, const ScanPrediction& p, const RangeModel& m,
                     std::vector<float>* sample_nll, std::vector<float>* residual_m) {
    const auto beams = static_cast<std::size_t>(obs.beams);
    const double outlier_density = m.outlier_fraction / obs.max_range_m;
    ScanScore score;
    if (sample_nll) sample_nll->assign(p.true_m.size(), 0.0f);
    if (residual_m) residual_m->assign(p.true_m.size(), std::numeric_limits<float>::quiet_NaN());
    std::size_t next_foliage = 0;
    for (std::size_t j = 0; j < p.scans.size(); ++j) {
        const std::size_t scan = p.scans[j];
        const double t = obs.t[scan];
        const double drift = m.Drift(t);
        const float* measured = obs.measured_m.data() + scan * beams;
        const float* truth = p.true_m.data() + j * beams;
        bool offset_here = false;
        for (const auto& term : m.offsets) offset_here = offset_here || term->Covers(scan);
        for (std::size_t b = 0; b < beams; ++b) {
            const std::size_t sample = j * beams + b;
            const double r = measured[b];
            const bool target = std::isfinite(truth[b]);
            const double offset = offset_here ? m.Offset(scan, static_cast<int>(b)) : 0.0;
            const double mu = target ? m.MeanWithDrift(truth[b], drift) + offset : 0.0;
            const double pose_sd = p.pose_sd_m.empty() ? 0.0 : p.pose_sd_m[sample];
            const double sd = std::sqrt(m.sd_m * m.sd_m + pose_sd * pose_sd);
            // Foliage in front of the target: each crossing hits with rate per m (Poisson).
            double through = 1.0, foliage_density = 0.0;
            while (next_foliage < p.foliage.size() && p.foliage[next_foliage].sample == sample) {
                const FoliageCrossing& f = p.foliage[next_foliage++];
                if (r > 0.0 && r >= f.a - 3 * m.sd_m && r <= f.b + 3 * m.sd_m) {
                    const double s = std::clamp(r - f.a, 0.0, static_cast<double>(f.b - f.a));
                    foliage_density += through * f.rate * std::exp(-f.rate * s);
                }
                through *= std::exp(-f.rate * (f.b - f.a));
            }
            SmokeOutcome smoke;
            const bool in_smoke = m.InSmoke(t, static_cast<int>(b), obs.beam_angle_deg[b]);
            if (in_smoke) {
                // The target's echo crosses the smoke twice (Beer-Lambert, Koschmieder's
                // extinction 3.912 / V); a beam that loses it returns from the volume or not at
                // all.
                const double transmission =
                    target ? std::exp(-2.0 * 3.912 / m.visibility_m * truth[b]) : 0.0;
                smoke.target = transmission;
                smoke.smoke = (1.0 - transmission) * m.smoke_return_share;
                smoke.lost = (1.0 - transmission) * (1.0 - m.smoke_return_share);
            }
            const double p_target = through * smoke.target;
            // The target's reading beyond max_range is reported as no return.
            double likelihood;
            bool attributed = false;
            // Near a depth edge the encoders' noise may put the beam on either side.
            const double share = p.edge_share.empty() ? 0.0 : p.edge_share[sample];
            const double alt = share > 0.0 ? p.edge_alt_m[sample] : NAN;
            const bool alt_target = share > 0.0 && std::isfinite(alt);
            if (r > 0.0) {
                double target_density =
                    target ? p_target * QuantisedDensity(r, mu, sd, obs.unit_m) : 0.0;
                if (share > 0.0) {
                    target_density *= 1.0 - share;
                    if (alt_target) {
                        target_density += through * smoke.target * share *
                                          QuantisedDensity(r, m.MeanWithDrift(alt, drift) + offset,
                                                           std::max(sd, 0.01), obs.unit_m);
                    }
                }
                const double smoke_density =
                    in_smoke ? through * smoke.smoke *
                                   QuantisedDensity(r, m.smoke_mean_m, m.smoke_sd_m, obs.unit_m)
                             : 0.0;
                likelihood = target_density + smoke_density +
                             foliage_density * (in_smoke ? smoke.target : 1.0) + outlier_density;
                attributed =
                    target && target_density >= smoke_density && target_density >= foliage_density;
            } else {
                // Through the foliage, then the target's return beyond reach, or the smoke's loss.
                double beyond = target ? 1.0 - NormalCdf((obs.max_range_m - mu) / sd) : 1.0;
                if (share > 0.0) beyond = (1.0 - share) * beyond + share * (alt_target ? 0.0 : 1.0);
                likelihood = through * (smoke.target * beyond + smoke.lost) + m.outlier_fraction;
            }
            const double nll = -std::log(likelihood);
            score.nll += nll;
            ++score.n;
            if (sample_nll) (*sample_nll)[sample] = static_cast<float>(nll);
            // Readings near the reach are truncated (beyond it they read 0): no residual there.
            // Nor where foliage may have answered instead of the target (its hits are random).
            if (target && r > 0.0 && mu + 3 * sd < obs.max_range_m && through > 0.999) {
                const double e = r - mu;
                // Scaled to the model's range noise, so that e / sd_m is the standardised residual.
                // Only readings the model puts down to the target (not smoke or foliage) have one.
                if (residual_m && attributed)
                    (*residual_m)[sample] = static_cast<float>(e * m.sd_m / sd);
                if (attributed) {
                    score.sum_sq += e * e;
                    ++score.n_residual;
                }
            }
        }
    }
    return score;
}

}  // namespace sistr::diagnose
