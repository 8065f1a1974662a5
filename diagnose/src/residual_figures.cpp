// The report's data: the residual as a time x beam image in sigma units, and a subsample of the
// residuals for the histograms.
#include "residual_figures.hpp"

#include <algorithm>
#include <cmath>

namespace sistr::diagnose {
namespace {

constexpr int kImageRows = 300;
constexpr std::size_t kHistogramSamples = 200000;

}  // namespace

ResidualImage Image(const DiagnoseState& s, const std::vector<float>& residual_m,
                    const std::vector<float>& sample_nll, double sd) {
    const double improbable_nll = s.Nominal().locate.improbable_nll;
    ResidualImage img;
    if (!s.HasScans()) return img;
    const ScanObservations& obs = s.Observations();
    const std::size_t scans = obs.t.size();
    const auto beams = static_cast<std::size_t>(obs.beams);
    img.rows = static_cast<int>(std::min<std::size_t>(kImageRows, scans));
    img.cols = obs.beams;
    img.t0 = obs.t.front();
    img.t1 = obs.t.back();
    img.values.assign(static_cast<std::size_t>(img.rows) * beams, NAN);
    std::vector<double> sum(img.values.size(), 0.0);
    std::vector<int> n(img.values.size(), 0);
    for (std::size_t j = 0; j < scans; ++j) {
        const std::size_t row = j * static_cast<std::size_t>(img.rows) / scans;
        for (std::size_t b = 0; b < beams; ++b) {
            const float e = residual_m[j * beams + b];
            // An improbable outcome without a residual (a lost or unexpected return) shows as the
            // clamp.
            const double z = std::isfinite(e)
                                 ? e / sd
                                 : (sample_nll[j * beams + b] > improbable_nll ? -10.0 : NAN);
            if (!std::isfinite(z)) continue;
            sum[row * beams + b] += std::clamp(z, -10.0, 10.0);
            ++n[row * beams + b];
        }
    }
    for (std::size_t i = 0; i < sum.size(); ++i) {
        if (n[i] > 0) img.values[i] = static_cast<float>(sum[i] / n[i]);
    }
    return img;
}

std::vector<float> Sampled(const std::vector<float>& residual_m) {
    std::vector<float> out;
    const std::size_t stride = std::max<std::size_t>(1, residual_m.size() / kHistogramSamples);
    for (std::size_t i = 0; i < residual_m.size(); i += stride) {
        if (std::isfinite(residual_m[i])) out.push_back(residual_m[i]);
    }
    return out;
}

}  // namespace sistr::diagnose
