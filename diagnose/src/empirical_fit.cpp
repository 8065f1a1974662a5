// Spec 6.1's empirical effect (empirical_fit.hpp).
#include "empirical_fit.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "correlates.hpp"
#include "effect_fit_parts.hpp"

namespace sistr::diagnose {
namespace {

constexpr std::size_t kProfileBins = 24;
// Per round, the terms fitted for at most this many regions (those with the most returns): each
// costs the variable at every sample of its region (four more rays a beam for incidence_deg) and
// a scoring of its scans, and a pattern that the locate stage cut into many regions is taken
// first where it covers most.
constexpr std::size_t kMaxTermsPerRound = 2;

// The full prediction's scans [first, last) (its slots are the scans), for scoring them alone.
ScanPrediction Slice(const ScanPrediction& full, std::uint32_t first, std::uint32_t last,
                     std::size_t beams) {
    ScanPrediction p;
    p.scans.assign(full.scans.begin() + first, full.scans.begin() + last);
    const std::size_t a = first * beams, b = last * beams;
    const auto copy = [&](const std::vector<float>& from, std::vector<float>& to) {
        if (!from.empty())
            to.assign(from.begin() + static_cast<std::ptrdiff_t>(a),
                      from.begin() + static_cast<std::ptrdiff_t>(b));
    };
    copy(full.true_m, p.true_m);
    copy(full.pose_sd_m, p.pose_sd_m);
    copy(full.edge_alt_m, p.edge_alt_m);
    copy(full.edge_share, p.edge_share);
    for (FoliageCrossing f : full.foliage) {
        if (f.sample < a || f.sample >= b) continue;
        f.sample -= static_cast<std::uint32_t>(a);
        p.foliage.push_back(f);
    }
    return p;
}

std::string Fraction(double f) {
    char text[32];
    std::snprintf(text, sizeof(text), "%.3f", f);
    return text;
}

// The scans of `region`: [first, last).
std::pair<std::uint32_t, std::uint32_t> ScanSpan(const DiagnoseState& s, double t0, double t1) {
    const std::vector<double>& t = s.Observations().t;
    return {static_cast<std::uint32_t>(std::lower_bound(t.begin(), t.end(), t0) - t.begin()),
            static_cast<std::uint32_t>(std::upper_bound(t.begin(), t.end(), t1) - t.begin())};
}

}  // namespace

std::shared_ptr<const RangeOffsetTerm> MakeOffsetTerm(DiagnoseState& s, const FullModel& model,
                                                      const DiagnosisRegion& r,
                                                      ResidualVariable variable,
                                                      const SmoothFunction& g) {
    auto term = std::make_shared<RangeOffsetTerm>();
    const auto [first, last] = ScanSpan(s, r.t0, r.t1);
    const int beams = s.Observations().beams;
    term->first_scan = first;
    term->last_scan = last;
    term->beam0 = std::clamp(*r.beam0, 0, beams - 1);
    term->beam1 = std::clamp(*r.beam1, term->beam0, beams - 1);
    std::vector<std::uint32_t> samples;
    for (std::uint32_t scan = first; scan < last; ++scan) {
        for (int b = term->beam0; b <= term->beam1; ++b)
            samples.push_back(scan * static_cast<std::uint32_t>(beams) +
                              static_cast<std::uint32_t>(b));
    }
    const std::vector<double> x = VariableAt(s, model, variable, samples);
    term->offset_m.resize(samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i)
        term->offset_m[i] = std::isfinite(x[i]) ? static_cast<float>(g(x[i])) : 0.0f;
    return term;
}

std::vector<Candidate> FitEmpirical(DiagnoseState& s, const FullModel& cur,
                                    const Evaluation& current, const std::vector<float>& residual_m,
                                    const std::vector<ScanRegionStats>& regions,
                                    const std::function<void(const std::string&)>& log) {
    std::vector<Candidate> out;
    if (!s.HasScans()) return out;
    (void)current;
    const double min_fraction = s.Nominal().empirical.min_explained_fraction;
    struct Qualified {
        const DiagnosisRegion* region;
        ResidualVariable variable;
        RegionSamples samples;
    };
    std::vector<Qualified> qualified;
    for (const ScanRegionStats& stats : regions) {
        const DiagnosisRegion& r = stats.region;
        if (r.channel != Channel::kScans || !r.beam0 || !r.beam1) continue;
        const std::vector<Correlate> correlates = ScanCorrelates(s, cur, residual_m, r);
        if (correlates.empty()) continue;
        const Correlate& strongest = correlates.front();
        if (strongest.explained_fraction < min_fraction) {
            if (log)
                log("  empirical: region at " + std::to_string(r.t0) + " s: strongest correlate " +
                    std::string(VariableName(strongest.variable)) + " explains " +
                    Fraction(strongest.explained_fraction) + " < " + Fraction(min_fraction) +
                    " (diagnose.empirical.min_explained_fraction)");
            continue;
        }
        qualified.push_back({&r, strongest.variable, SampleScanRegion(s, cur, residual_m, r, 0)});
    }
    std::stable_sort(qualified.begin(), qualified.end(),
                     [](const Qualified& a, const Qualified& b) {
                         return a.samples.sample.size() > b.samples.sample.size();
                     });
    if (qualified.size() > kMaxTermsPerRound) qualified.resize(kMaxTermsPerRound);
    const auto beams = static_cast<std::size_t>(s.Observations().beams);
    for (const Qualified& q : qualified) {
        const DiagnosisRegion& r = *q.region;
        const std::string name(VariableName(q.variable));
        // The correlate's function, refitted on both halves of the same samples.
        const RegionSamples rs = SampleScanRegion(s, cur, residual_m, r, kMaxCorrelateSamples);
        std::vector<double> y(rs.sample.size());
        for (std::size_t i = 0; i < y.size(); ++i) y[i] = residual_m[rs.sample[i]];
        const std::vector<double> x = VariableAt(s, cur, q.variable, rs.sample);
        const SmoothFunction g = FitSmooth(x, y, rs.fold, SmoothOptionsFor(q.variable));
        if (g.basis == SmoothBasis::kNone) continue;
        FullModel m = cur;
        m.range.offsets.push_back(MakeOffsetTerm(s, cur, r, q.variable, g));
        const RangeOffsetTerm& term = *m.range.offsets.back();
        // Its size over the region's returns.
        double sum_sq = 0.0;
        std::size_t n = 0;
        for (std::size_t i = 0; i < x.size(); ++i) {
            if (!std::isfinite(x[i])) continue;
            sum_sq += g(x[i]) * g(x[i]);
            ++n;
        }
        EmpiricalParams p;
        p.variable = q.variable;
        p.form = g.Form(name);
        p.basis_size = g.size;
        p.explained_fraction = g.explained_fraction;
        p.rms_m = n > 0 ? std::sqrt(sum_sq / static_cast<double>(n)) : 0.0;
        p.t0 = r.t0;
        p.t1 = r.t1;
        p.beam0 = term.beam0;
        p.beam1 = term.beam1;
        // The term is zero outside its scans: their score is the whole recording's change.
        const ScanPrediction slice =
            Slice(s.FullPrediction(cur.geometry), term.first_scan, term.last_scan, beams);
        const double delta_nll = ScoreScans(s.Observations(), slice, m.range).nll -
                                 ScoreScans(s.Observations(), slice, cur.range).nll;
        out.push_back(Make(p, m, delta_nll, g.size));
    }
    return out;
}

EmpiricalProfile MakeEmpiricalProfile(DiagnoseState& s, const FullModel& model,
                                      std::size_t effect_index, const EmpiricalParams& params,
                                      std::size_t term_index) {
    EmpiricalProfile profile;
    profile.effect = effect_index;
    profile.variable = params.variable;
    if (term_index >= model.range.offsets.size()) return profile;
    const RangeOffsetTerm& term = *model.range.offsets[term_index];
    FullModel without = model;
    without.range.offsets.erase(without.range.offsets.begin() +
                                static_cast<std::ptrdiff_t>(term_index));
    std::vector<float> after, before;
    s.Evaluate(model, nullptr, &after);
    s.Evaluate(without, nullptr, &before);
    const DiagnosisRegion r{Channel::kScans, params.t0,    params.t1, params.beam0,
                            params.beam1,    std::nullopt, ""};
    const RegionSamples rs = SampleScanRegion(s, model, after, r, kMaxCorrelateSamples);
    const std::vector<double> x = VariableAt(s, model, params.variable, rs.sample);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < x.size(); ++i)
        if (std::isfinite(x[i]) && std::isfinite(before[rs.sample[i]])) order.push_back(i);
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return x[a] < x[b]; });
    const auto beams = static_cast<std::size_t>(s.Observations().beams);
    const std::size_t bins = std::min(kProfileBins, order.size() / 10);
    for (std::size_t k = 0; k < bins; ++k) {
        const std::size_t lo = k * order.size() / bins, hi = (k + 1) * order.size() / bins;
        double sx = 0, sb = 0, sbb = 0, sa = 0, saa = 0, st = 0;
        for (std::size_t j = lo; j < hi; ++j) {
            const std::size_t i = order[j];
            const double b = before[rs.sample[i]], a = after[rs.sample[i]];
            sx += x[i], sb += b, sbb += b * b, sa += a, saa += a * a;
            st += term.At(rs.sample[i] / beams, static_cast<int>(rs.sample[i] % beams));
        }
        const double n = static_cast<double>(hi - lo);
        const auto sd = [n](double s1, double s2) {
            return std::sqrt(std::max(0.0, s2 / n - (s1 / n) * (s1 / n)));
        };
        profile.v.push_back(sx / n);
        profile.before_mean_m.push_back(sb / n);
        profile.before_sd_m.push_back(sd(sb, sbb));
        profile.after_mean_m.push_back(sa / n);
        profile.after_sd_m.push_back(sd(sa, saa));
        profile.term_m.push_back(st / n);
    }
    return profile;
}

}  // namespace sistr::diagnose
