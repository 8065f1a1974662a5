#include "smoke_table.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include "sistr/sensor/obscurant_uniform.hpp"
#include "sistr/sensor/smoke_obscurant.hpp"

namespace sistr::diagnose {
namespace {

constexpr int kVisibilities = 28;
constexpr int kRanges = 24;
constexpr double kMaxTableRange = 8.2;
constexpr int kSamples = 96;
constexpr double kReflectivity = 0.5;  // a mid-grey target: the table has no reflectivity axis

}  // namespace

const SmokeTable& SmokeTable::Get() {
    static const SmokeTable table;
    return table;
}

SmokeTable::SmokeTable() {
    for (int i = 0; i < kVisibilities; ++i) {
        log_v_.push_back(std::log(kMinVisibility) +
                         (std::log(kMaxVisibility) - std::log(kMinVisibility)) * i /
                             (kVisibilities - 1));
    }
    for (int j = 0; j < kRanges; ++j)
        r_.push_back(0.15 + (kMaxTableRange - 0.15) * j / (kRanges - 1));
    std::mt19937_64 rng(20091);
    sensor::BeamRay ray;
    for (double log_v : log_v_) {
        const sensor::SmokeObscurant smoke(
            std::make_shared<sensor::UniformObscurant>(std::exp(log_v)));
        for (int j = 0; j <= kRanges; ++j) {
            const double r = j < kRanges ? r_[j] : std::numeric_limits<double>::infinity();
            SmokeOutcome o{0.0, 0.0, 0.0};
            std::vector<double> ranges;
            for (int s = 0; s < kSamples; ++s) {
                const sensor::BeamOutcome out = smoke.Apply(ray, r, kReflectivity, rng);
                if (out.kind == sensor::BeamOutcomeKind::kSmoke) ranges.push_back(out.range_m);
                (out.kind == sensor::BeamOutcomeKind::kTarget ? o.target
                 : out.kind == sensor::BeamOutcomeKind::kLost ? o.lost
                                                              : o.smoke) += 1.0 / kSamples;
            }
            cells_.push_back(o);
            if (j == kRanges) {
                std::sort(ranges.begin(), ranges.end());
                smoke_range_.push_back(ranges.empty() ? NAN : ranges[ranges.size() / 2]);
            }
        }
    }
}

SmokeOutcome SmokeTable::At(double visibility_m, double target_range_m) const {
    const double lv = std::clamp(std::log(visibility_m), log_v_.front(), log_v_.back());
    const double fv = (lv - log_v_.front()) / (log_v_[1] - log_v_[0]);
    const int i0 = std::min(static_cast<int>(fv), kVisibilities - 2);
    const double wv = fv - i0;
    const int cols = kRanges + 1;
    auto column = [&](int i) -> SmokeOutcome {
        const SmokeOutcome* row = &cells_[static_cast<std::size_t>(i * cols)];
        if (!std::isfinite(target_range_m) || target_range_m > kMaxTableRange) return row[kRanges];
        const double fr =
            std::clamp((target_range_m - r_.front()) / (r_[1] - r_[0]), 0.0, kRanges - 1.0);
        const int j0 = std::min(static_cast<int>(fr), kRanges - 2);
        const double wr = fr - j0;
        return {row[j0].target * (1 - wr) + row[j0 + 1].target * wr,
                row[j0].lost * (1 - wr) + row[j0 + 1].lost * wr,
                row[j0].smoke * (1 - wr) + row[j0 + 1].smoke * wr};
    };
    const SmokeOutcome a = column(i0), b = column(i0 + 1);
    return {a.target * (1 - wv) + b.target * wv, a.lost * (1 - wv) + b.lost * wv,
            a.smoke * (1 - wv) + b.smoke * wv};
}

double SmokeTable::SmokeReturnRange(double visibility_m) const {
    const double lv = std::clamp(std::log(visibility_m), log_v_.front(), log_v_.back());
    const double f = (lv - log_v_.front()) / (log_v_[1] - log_v_[0]);
    const int i = std::min(static_cast<int>(f), kVisibilities - 2);
    return smoke_range_[i] * (1 - (f - i)) + smoke_range_[i + 1] * (f - i);
}

double SmokeTable::VisibilityForSmokeReturn(double range_m) const {
    double best = 15.0, best_error = INFINITY;
    for (double lv = log_v_.front(); lv <= log_v_.back(); lv += 0.01) {
        const double r = SmokeReturnRange(std::exp(lv));
        if (std::isfinite(r) && std::abs(r - range_m) < best_error) {
            best_error = std::abs(r - range_m);
            best = std::exp(lv);
        }
    }
    return best;
}

}  // namespace sistr::diagnose
