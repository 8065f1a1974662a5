#include "locate.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "sistr/core/statistics.hpp"

namespace sistr::diagnose {
namespace {

// The mean and spread tests use residuals within 4.5 sd, whose truncated normal has variance
// 0.9997 sd^2: a pair that is one formula, not a threshold (the thresholds are diagnose.locate).
constexpr double kTruncationSd = 4.5;
constexpr double kTruncatedVariance = 0.9997;

struct Block {
    std::size_t n = 0, improbable = 0, n_z = 0;
    double sum_z = 0.0, sum_z2 = 0.0;
    // The variance of sum_z: independent range noise plus, per scan, the encoders' noise that all
    // of that scan's beams share (it moves them together).
    double var_sum_z = 0.0;
    bool flagged = false;
};

std::string Metres(double v) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3g m", v);
    return text;
}

}  // namespace

std::vector<ScanRegionStats> LocateScanRegions(const ScanObservations& obs, const ScanPrediction& p,
                                               const std::vector<float>& sample_nll,
                                               const std::vector<float>& residual_m, double sd,
                                               const NominalModel::Locate& t) {
    const std::size_t scans = p.scans.size();
    const auto beams_per_block = static_cast<std::size_t>(t.block_beams);
    const auto beams = static_cast<std::size_t>(obs.beams);
    if (scans == 0) return {};
    const double duration = obs.t[p.scans.back()] - obs.t[p.scans.front()];
    const double rate = duration > 0 ? static_cast<double>(scans - 1) / duration : 1.0;
    const std::size_t scans_per_block =
        std::max<std::size_t>(static_cast<std::size_t>(t.block_min_scans),
                              static_cast<std::size_t>(std::lround(t.block_s * rate)));
    const std::size_t rows = (scans + scans_per_block - 1) / scans_per_block;
    const std::size_t cols = (beams + beams_per_block - 1) / beams_per_block;
    std::vector<Block> blocks(rows * cols);
    std::vector<double> shared(cols);
    for (std::size_t j = 0; j < scans; ++j) {
        std::fill(shared.begin(), shared.end(), 0.0);
        for (std::size_t b = 0; b < beams; ++b) {
            Block& k = blocks[(j / scans_per_block) * cols + b / beams_per_block];
            const std::size_t s = j * beams + b;
            ++k.n;
            if (sample_nll[s] > t.improbable_nll) ++k.improbable;
            const float e = residual_m[s];
            if (std::isfinite(e) && std::abs(e) < kTruncationSd * sd) {
                const double z = e / sd;
                k.sum_z += z;
                k.sum_z2 += z * z;
                ++k.n_z;
                const double pose = p.pose_sd_m.empty() ? 0.0 : p.pose_sd_m[s];
                const double total2 = sd * sd + pose * pose;
                k.var_sum_z += sd * sd / total2;
                shared[b / beams_per_block] += pose / std::sqrt(total2);
            }
        }
        for (std::size_t c = 0; c < cols; ++c)
            blocks[(j / scans_per_block) * cols + c].var_sum_z += shared[c] * shared[c];
    }
    for (Block& k : blocks) {
        const double expected = static_cast<double>(k.n) * t.improbable_rate;
        const bool many_improbable = k.improbable >= static_cast<std::size_t>(t.min_improbable) &&
                                     static_cast<double>(k.improbable) >
                                         expected + t.sigmas * std::sqrt(expected + 1.0) + 2.0;
        bool shifted = false, spread = false;
        if (k.n_z >= static_cast<std::size_t>(t.min_residuals)) {
            const double mean = k.sum_z / static_cast<double>(k.n_z);
            // The spread test uses the truncated normal's variance (|z| < 4.5: 0.9997).
            const double var = k.sum_z2 / static_cast<double>(k.n_z) - mean * mean;
            shifted = std::abs(k.sum_z) > t.sigmas * std::sqrt(k.var_sum_z);
            // Only a clearly wider spread: the pose part of the model's spread is approximate (a
            // linearisation), so up to spread_ratio times the variance is model detail, not noise.
            spread =
                var > t.spread_ratio &&
                var - kTruncatedVariance > t.sigmas * std::sqrt(2.0 / static_cast<double>(k.n_z));
        }
        k.flagged = many_improbable || shifted || spread;
    }
    // Connected components (8-neighbourhood) of flagged blocks.
    std::vector<int> label(blocks.size(), -1);
    std::vector<ScanRegionStats> regions;
    for (std::size_t start = 0; start < blocks.size(); ++start) {
        if (!blocks[start].flagged || label[start] >= 0) continue;
        const int id = static_cast<int>(regions.size());
        std::vector<std::size_t> stack{start}, members;
        label[start] = id;
        while (!stack.empty()) {
            const std::size_t cur = stack.back();
            stack.pop_back();
            members.push_back(cur);
            const long r = static_cast<long>(cur / cols), c = static_cast<long>(cur % cols);
            for (long dr = -1; dr <= 1; ++dr) {
                for (long dc = -1; dc <= 1; ++dc) {
                    const long rr = r + dr, cc = c + dc;
                    if (rr < 0 || cc < 0 || rr >= static_cast<long>(rows) ||
                        cc >= static_cast<long>(cols))
                        continue;
                    const std::size_t nb =
                        static_cast<std::size_t>(rr) * cols + static_cast<std::size_t>(cc);
                    if (blocks[nb].flagged && label[nb] < 0) {
                        label[nb] = id;
                        stack.push_back(nb);
                    }
                }
            }
        }
        // A physical effect covers many blocks; one or two flagged blocks are a local oddity of
        // the scene's geometry (a wire or an edge within the encoders' noise) unless most of
        // their readings are improbable.
        const bool overwhelming = std::any_of(members.begin(), members.end(), [&](std::size_t m) {
            return blocks[m].improbable * static_cast<std::size_t>(t.overwhelming_ratio) >=
                   blocks[m].n;
        });
        if (members.size() < static_cast<std::size_t>(t.min_blocks) && !overwhelming) {
            label[start] = -2;  // isolated outliers: not a region
            continue;
        }
        std::size_t r0 = rows, r1 = 0, c0 = cols, c1 = 0;
        for (std::size_t m : members) {
            r0 = std::min(r0, m / cols);
            r1 = std::max(r1, m / cols);
            c0 = std::min(c0, m % cols);
            c1 = std::max(c1, m % cols);
        }
        ScanRegionStats stats;
        const std::size_t j0 = r0 * scans_per_block,
                          j1 = std::min(scans - 1, (r1 + 1) * scans_per_block - 1);
        const std::size_t b0 = c0 * beams_per_block,
                          b1 = std::min(beams - 1, (c1 + 1) * beams_per_block - 1);
        stats.region.channel = Channel::kScans;
        stats.region.t0 = obs.t[p.scans[j0]];
        stats.region.t1 = obs.t[p.scans[j1]];
        stats.region.beam0 = static_cast<int>(b0);
        stats.region.beam1 = static_cast<int>(b1);
        double sum_e = 0.0;
        std::size_t n_e = 0, lost = 0, expected_return = 0;
        std::vector<float> shorts;
        for (std::size_t j = j0; j <= j1; ++j) {
            const float* measured = obs.measured_m.data() + p.scans[j] * beams;
            for (std::size_t b = b0; b <= b1; ++b) {
                const std::size_t s = j * beams + b;
                const bool target = std::isfinite(p.true_m[s]) && p.true_m[s] < obs.max_range_m;
                if (!target) continue;
                ++expected_return;
                if (measured[b] == 0.0f) {
                    ++lost;
                } else if (std::isfinite(residual_m[s])) {
                    sum_e += residual_m[s];
                    ++n_e;
                    if (residual_m[s] < -t.short_sigmas * sd) shorts.push_back(measured[b]);
                }
            }
        }
        stats.mean_residual_m = n_e ? sum_e / static_cast<double>(n_e) : 0.0;
        stats.lost_fraction = expected_return
                                  ? static_cast<double>(lost) / static_cast<double>(expected_return)
                                  : 0.0;
        stats.short_fraction = expected_return ? static_cast<double>(shorts.size()) /
                                                     static_cast<double>(expected_return)
                                               : 0.0;
        if (!shorts.empty()) {
            stats.median_short_m = Median(std::vector<double>(shorts.begin(), shorts.end()));
            // The deviations in float, as the readings are.
            std::vector<double> deviations;
            deviations.reserve(shorts.size());
            for (const float v : shorts)
                deviations.push_back(std::abs(v - static_cast<float>(stats.median_short_m)));
            stats.mad_short_m = 1.4826 * Median(std::move(deviations));
        }
        stats.area =
            (stats.region.t1 - stats.region.t0 + 1.0 / rate) * static_cast<double>(b1 - b0 + 1);
        if (stats.short_fraction + stats.lost_fraction > t.short_fraction) {
            stats.region.what = "readings short (" +
                                std::to_string(static_cast<int>(100 * stats.short_fraction)) +
                                " %, around " + Metres(stats.median_short_m) + ") or lost (" +
                                std::to_string(static_cast<int>(100 * stats.lost_fraction)) + " %)";
        } else {
            stats.region.what = "ranges off by " + Metres(stats.mean_residual_m) + " on average";
        }
        regions.push_back(stats);
    }
    std::sort(regions.begin(), regions.end(),
              [](const auto& a, const auto& b) { return a.area > b.area; });
    return regions;
}

std::vector<DiagnosisRegion> LocateGantryRegions(const GantrySeries& g, int axis,
                                                 const std::vector<float>& e, double sd,
                                                 const NominalModel::Locate& t) {
    std::vector<DiagnosisRegion> out;
    const std::size_t n = g.t.size();
    if (n < 2) return out;
    const double window = t.gantry_window_s;
    std::size_t start = 0;
    double open_t0 = -1.0, open_t1 = -1.0, worst = 0.0;
    auto close = [&]() {
        if (open_t0 < 0) return;
        DiagnosisRegion r;
        r.channel = Channel::kGantry;
        r.axis = AxisName(axis);
        r.t0 = open_t0;
        r.t1 = open_t1;
        r.what = "encoder off its setpoint by up to " + Metres(worst) + (axis >= 3 ? " (rad)" : "");
        out.push_back(r);
        open_t0 = -1.0;
        worst = 0.0;
    };
    while (start < n) {
        std::size_t end = start;
        while (end < n && g.t[end] < g.t[start] + window) ++end;
        std::size_t beyond = 0;
        double w = 0.0;
        for (std::size_t k = start; k < end; ++k) {
            if (std::abs(e[k]) > t.gantry_sigmas * sd) ++beyond;
            w = std::max(w, static_cast<double>(std::abs(e[k])));
        }
        if (beyond >= static_cast<std::size_t>(t.gantry_min_beyond)) {
            if (open_t0 >= 0 && g.t[start] - open_t1 > t.gantry_join_s) close();
            if (open_t0 < 0) open_t0 = g.t[start];
            open_t1 = g.t[end - 1];
            worst = std::max(worst, w);
        }
        start = end;
    }
    close();
    return out;
}

}  // namespace sistr::diagnose
