// The diagnosis pipeline: predict, compare, locate, explain (greedy BIC), say, and the figures'
// data. The stages and their reasons are in docs/diagnose.md.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "correlates.hpp"
#include "delta_bic.hpp"
#include "diagnose_state.hpp"
#include "effect_fits.hpp"
#include "empirical_fit.hpp"
#include "explain.hpp"
#include "locate.hpp"
#include "residual_figures.hpp"
#include "round_candidates.hpp"
#include "self_referenced_diagnosis.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {
namespace {

using Clock = std::chrono::steady_clock;

struct Located {
    std::vector<ScanRegionStats> scans;
    std::vector<DiagnosisRegion> gantry;
    std::vector<float> sample_nll, residual_m;
    std::vector<std::vector<float>> axis_residuals;
    Evaluation evaluation;
};

Located Locate(DiagnoseState& s, const FullModel& model) {
    Located l;
    l.evaluation = s.Evaluate(model, &l.sample_nll, &l.residual_m);
    if (s.HasScans()) {
        l.scans =
            LocateScanRegions(s.Observations(), s.FullPrediction(model.geometry), l.sample_nll,
                              l.residual_m, model.range.sd_m, s.Nominal().locate);
    }
    l.axis_residuals.resize(kAxisCount);
    for (int a = 0; a < kAxisCount; ++a) {
        ScoreAxis(s.Gantry(), a, model.axes[a], s.AxisSd(a), &l.axis_residuals[a]);
        for (DiagnosisRegion& r : LocateGantryRegions(s.Gantry(), a, l.axis_residuals[a],
                                                      s.AxisSd(a), s.Nominal().locate)) {
            l.gantry.push_back(r);
        }
    }
    return l;
}

double Overlap(double a0, double a1, double b0, double b1) {
    return std::max(0.0, std::min(a1, b1) - std::max(a0, b0));
}

std::optional<int> RegionOf(const Candidate& c, const std::vector<DiagnosisRegion>& regions) {
    std::optional<int> best;
    double best_score = 0.0;
    for (std::size_t i = 0; i < regions.size(); ++i) {
        const DiagnosisRegion& r = regions[i];
        double score = 0.0;
        const Effect effect = EffectOf(c.params);
        if (const std::optional<Axis> axis = AxisOf(c.params)) {
            if (r.channel == Channel::kGantry && r.axis == AxisName(Index(*axis)))
                score = r.t1 - r.t0 + 1e-3;
        } else if (r.channel == Channel::kScans) {
            const double beams = r.beam1 ? *r.beam1 - *r.beam0 + 1 : 1;
            if (effect == Effect::kObscurant || effect == Effect::kDownwashClearing) {
                // The smoke's span: the obscurant's own, or (downwash) the one it clears.
                const auto* smoke = std::get_if<ObscurantParams>(&c.params);
                const double t0 = smoke ? smoke->t0 : c.model.range.t0;
                const double t1 = smoke ? smoke->t1 : c.model.range.t1;
                const double b0 = c.model.range.beam0, b1 = c.model.range.beam1;
                score = Overlap(t0, t1, r.t0, r.t1) * Overlap(b0, b1 + 1, *r.beam0, *r.beam1 + 1);
            } else if (const auto* term = std::get_if<EmpiricalParams>(&c.params)) {
                // The region it was fitted in.
                score = Overlap(term->t0, term->t1 + 1e-3, r.t0, r.t1 + 1e-3) *
                        Overlap(term->beam0, term->beam1 + 1, *r.beam0, *r.beam1 + 1);
            } else {
                score = (r.t1 - r.t0 + 1e-3) * beams;
            }
        }
        if (score > best_score) {
            best_score = score;
            best = static_cast<int>(i);
        }
    }
    return best;
}

// An effect is named only when it is larger than the smallest a lab would act on (the nominal
// model file's diagnose.min_effect): a BIC gain from a 1 ms latency is model detail, not physics.
struct LargeEnough {
    const DiagnoseState& s;
    const NominalModel& n;
    const NominalModel::MinEffect& e = n.min_effect;

    bool operator()(const ObscurantParams&) const { return true; }
    bool operator()(const DownwashClearingParams& p) const {
        return p.half_angle_deg >= e.half_angle_deg;
    }
    bool operator()(const RangeBiasParams& p) const {
        return std::abs(p.bias_m - n.range_bias_m) >= e.bias_m;
    }
    bool operator()(const RangeScaleParams& p) const { return std::abs(p.scale) >= e.scale; }
    bool operator()(const WarmupDriftParams& p) const {
        // A time constant of a large share of the recording is a constant offset: range_bias's.
        const double duration =
            s.HasScans() ? s.Observations().t.back() - s.Observations().t.front() : 0.0;
        return std::abs(p.amplitude_m) >= e.drift_amplitude_m &&
               p.time_constant_s < e.drift_time_constant_fraction * duration;
    }
    bool operator()(const NoiseLevelParams& p) const {
        return std::abs(p.sd_m / n.range_sd_m - 1.0) >= e.noise_ratio;
    }
    bool operator()(const MountMisalignmentParams& p) const {
        return std::max({std::abs(p.roll), std::abs(p.pitch), std::abs(p.yaw)}) >=
               e.misalignment_rad;
    }
    bool operator()(const PoseLatencyParams& p) const {
        return std::abs(p.latency_s) >= e.latency_s;
    }
    bool operator()(const MixedPixelsParams& p) const {
        return p.beam_divergence_rad >= e.divergence_rad;
    }
    bool operator()(const ServoLagParams& p) const {
        return p.time_constant_s >= e.lag_time_constant_s;
    }
    bool operator()(const VelocityLimitParams& p) const {
        return p.v_max <= (1.0 - e.speed_ratio) * s.Gantry().max_commanded_speed[Index(p.axis)];
    }
    bool operator()(const StictionParams& p) const {
        const double nominal =
            IsAngular(p.axis) ? 0.0 : n.min_speed_mps[static_cast<std::size_t>(Index(p.axis))];
        return p.v_min >= nominal * (1.0 + e.speed_ratio) + e.stiction_margin_mps;
    }
    bool operator()(const EmpiricalParams& p) const { return p.rms_m >= e.empirical_rms_m; }
};

bool IsLargeEnough(const Candidate& c, const DiagnoseState& s, const NominalModel& n) {
    return std::visit(LargeEnough{s, n}, c.params);
}

std::pair<Effect, std::optional<Axis>> TakenKey(const EffectParams& p) {
    return {EffectOf(p), AxisOf(p)};
}

// One entry per candidate, the reason of the last round that met it.
void NoteNotNamed(Diagnosis& d, const std::string& candidate, double estimated,
                  const std::string& why) {
    std::erase_if(d.not_named,
                  [&](const CandidateNotNamed& n) { return n.candidate == candidate; });
    d.not_named.push_back({candidate, estimated, why});
}

struct Refitted {
    std::size_t effect = 0;  // index into the diagnosis's effects
    Candidate fit;
};

// `m` with every effect of `d` but the one at `except` fitted again in turn (those RefitEffect
// takes): a later effect may have been fitted around the one being dropped (a fast drift on top
// of a bias, where the truth is a slow drift alone), and only refitted does it show what it
// explains by itself.
FullModel RefitOtherEffects(DiagnoseState& s, FullModel m, const Diagnosis& d, std::size_t except,
                            std::vector<Refitted>& refitted) {
    for (std::size_t k = 0; k < d.effects.size(); ++k) {
        if (k == except) continue;
        std::optional<Candidate> c = RefitEffect(s, m, EffectOf(d.effects[k].params));
        if (!c) continue;
        m = c->model;
        refitted.push_back({k, std::move(*c)});
    }
    return m;
}

// Stepwise: once an effect joins, the range and continuous geometry effects named before it are
// fitted again (one that absorbed part of the newcomer is corrected), and one that no longer earns
// its place by the BIC margin, against the model without it and the others refitted, or has
// shrunk below the smallest effect reported, is dropped.
void Revisit(DiagnoseState& s, Diagnosis& d, FullModel& model, Evaluation& current,
             TakenEffects& taken, double log_n, const DiagnoseOptions& options) {
    for (std::size_t i = 0; i + 1 < d.effects.size();) {
        DiagnosedEffect& e = d.effects[i];
        const Effect effect = EffectOf(e.params);
        const std::optional<Candidate> refit = RefitEffect(s, model, effect);
        if (!refit) {
            ++i;
            continue;
        }
        const Evaluation with_it = s.Evaluate(refit->model);
        FullModel without = WithoutEffect(s, refit->model, effect);
        Evaluation without_it = s.Evaluate(without);
        std::vector<Refitted> refitted;
        const FullModel others_refitted = RefitOtherEffects(s, without, d, i, refitted);
        const Evaluation others_refitted_it = s.Evaluate(others_refitted);
        const bool use_refitted = !refitted.empty() && others_refitted_it.Nll() < without_it.Nll();
        if (use_refitted) {
            without = others_refitted;
            without_it = others_refitted_it;
        }
        const double keep_gain =
            DeltaBic(with_it.Nll() - without_it.Nll(), refit->parameters, log_n);
        if (keep_gain > options.model.min_delta_bic || !IsLargeEnough(*refit, s, options.model)) {
            if (options.log)
                options.log("dropped " + std::string(EffectName(effect)) +
                            ": no longer needed (delta BIC " + std::to_string(keep_gain) + ")");
            if (use_refitted) {
                for (const Refitted& r : refitted) {
                    d.effects[r.effect].params = r.fit.params;
                    d.effects[r.effect].stderr_ = r.fit.stderr_;
                }
            }
            taken.erase(TakenKey(e.params));
            d.effects.erase(d.effects.begin() + static_cast<std::ptrdiff_t>(i));
            model = without;
            current = without_it;
            continue;
        }
        e.params = refit->params;
        e.stderr_ = refit->stderr_;
        model = refit->model;
        current = with_it;
        ++i;
    }
    if (!d.effects.empty()) d.effects.back().after = current.fit;
}

}  // namespace

Diagnosis Diagnose(const recording::Recording& recording, const DiagnoseOptions& options) {
    // No scene to predict the ranges from: the recording is its own reference.
    if (recording.has_scans && !recording.scene) return DiagnoseAgainstOwnMap(recording, options);
    Diagnosis d;
    auto log = [&](const std::string& line) {
        if (options.log) options.log(line);
    };
    auto stage_start = Clock::now();
    auto stage = [&](const std::string& name) {
        const auto now = Clock::now();
        d.timings.push_back({name, std::chrono::duration<double>(now - stage_start).count()});
        stage_start = now;
        log(name + ": " + std::to_string(d.timings.back().seconds) + " s");
    };

    DiagnoseState s(recording, options.model);
    FullModel model = s.NominalModelState();
    Located base = Locate(s, model);
    stage("predict and compare");
    d.baseline = base.evaluation.fit;
    for (const ScanRegionStats& r : base.scans) d.regions.push_back(r.region);
    for (const DiagnosisRegion& r : base.gantry) d.regions.push_back(r);
    stage("locate");

    const double log_n = std::log(static_cast<double>(s.SampleCount()));
    Evaluation current = base.evaluation;
    std::vector<ScanRegionStats> scan_regions = base.scans;
    std::vector<float> scan_residual = base.residual_m;  // the current model's
    TakenEffects taken;
    const bool anything_located = !d.regions.empty() || options.always_try_effects;
    for (int round = 0; anything_located && round < options.model.max_effects; ++round) {
        std::vector<Candidate> candidates =
            RoundCandidates(s, model, current, taken, scan_regions, scan_residual, log_n, log);
        bool accepted = false;
        // A candidate the recording cannot show takes no trial: the next one gets it.
        int tried = 0;
        for (std::size_t i = 0;
             i < candidates.size() && tried < options.model.candidates_tried && !accepted; ++i) {
            Candidate& c = candidates[i];
            const double estimated = DeltaBic(c.delta_nll, c.parameters, log_n);
            if (estimated > options.model.min_delta_bic) break;
            if (!c.veto.empty()) {
                log("candidate " + CandidateName(c) + ": not named: " + c.veto);
                NoteNotNamed(d, CandidateName(c), estimated, c.veto);
                continue;
            }
            ++tried;
            if (!IsLargeEnough(c, s, options.model)) {
                log("candidate " + CandidateName(c) + ": below the smallest effect reported");
                continue;
            }
            const Evaluation after = s.Evaluate(c.model);
            const double delta_bic = DeltaBic(after.Nll() - current.Nll(), c.parameters, log_n);
            log("candidate " + CandidateName(c) + ": delta BIC " + std::to_string(delta_bic));
            if (delta_bic > options.model.min_delta_bic) continue;
            DiagnosedEffect e;
            e.params = c.params;
            e.stderr_ = c.stderr_;
            e.region = RegionOf(c, d.regions);
            e.delta_bic = delta_bic;
            e.after = after.fit;
            if (EffectOf(c.params) == Effect::kDownwashClearing) {
                // The obscurant's visibility was refitted with the sector cleared.
                for (DiagnosedEffect& o : d.effects) {
                    if (auto* smoke = std::get_if<ObscurantParams>(&o.params))
                        smoke->visibility_m = c.model.range.visibility_m;
                }
            }
            d.effects.push_back(e);
            std::erase_if(d.not_named, [&](const CandidateNotNamed& n) {
                return n.candidate == CandidateName(c);
            });
            taken.insert(TakenKey(c.params));
            model = c.model;
            current = after;
            accepted = true;
            Revisit(s, d, model, current, taken, log_n, options);
        }
        if (!accepted) break;
        if (s.HasScans()) {
            std::vector<float> nll;
            s.Evaluate(model, &nll, &scan_residual);
            scan_regions =
                LocateScanRegions(s.Observations(), s.FullPrediction(model.geometry), nll,
                                  scan_residual, model.range.sd_m, s.Nominal().locate);
        }
    }
    // Said last, from the final parameters (the stepwise refits may have moved them), each
    // improvement counted from the effect before it.
    for (std::size_t i = 0; i < d.effects.size(); ++i) {
        DiagnosedEffect& e = d.effects[i];
        e.explanation =
            Explain(e, i == 0 ? d.baseline : d.effects[i - 1].after,
                    e.region ? &d.regions[static_cast<std::size_t>(*e.region)] : nullptr);
    }
    stage("explain");

    // What is left: regions that the final model still does not account for.
    Located final_state = Locate(s, model);
    // An empirical term names no cause, so the region it was fitted in stays here too
    // (docs/diagnose.md 6.1), with its correlates without the terms: what the term was fitted on.
    // A region still located there is not listed twice.
    std::vector<DiagnosisRegion> modelled;
    for (const DiagnosedEffect& e : d.effects) {
        if (std::holds_alternative<EmpiricalParams>(e.params) && e.region)
            modelled.push_back(d.regions[static_cast<std::size_t>(*e.region)]);
    }
    if (!modelled.empty()) {
        FullModel without = model;
        without.range.offsets.clear();
        std::vector<float> residual;
        s.Evaluate(without, nullptr, &residual);
        for (const DiagnosisRegion& r : modelled)
            d.unexplained.push_back({r, ScanCorrelates(s, without, residual, r), r.what});
    }
    const auto overlaps_modelled = [&](const DiagnosisRegion& r) {
        return std::any_of(modelled.begin(), modelled.end(), [&](const DiagnosisRegion& m) {
            return Overlap(m.t0, m.t1 + 1e-3, r.t0, r.t1 + 1e-3) > 0.0 &&
                   Overlap(*m.beam0, *m.beam1 + 1, *r.beam0, *r.beam1 + 1) > 0.0;
        });
    };
    for (const ScanRegionStats& r : final_state.scans) {
        if (overlaps_modelled(r.region)) continue;
        d.unexplained.push_back(
            {r.region, ScanCorrelates(s, model, final_state.residual_m, r.region), r.region.what});
    }
    for (const DiagnosisRegion& r : final_state.gantry)
        d.unexplained.push_back({r, GantryCorrelates(s, final_state.axis_residuals, r), r.what});
    d.mismatch = !d.effects.empty() || !d.unexplained.empty();
    d.fitted_range_sd_m = model.range.sd_m;
    if (s.HasScans()) {
        d.residual_before = Image(s, base.residual_m, base.sample_nll, options.model.range_sd_m);
        d.residual_after =
            Image(s, final_state.residual_m, final_state.sample_nll, model.range.sd_m);
        d.scan_residuals_before = Sampled(base.residual_m);
        d.scan_residuals_after = Sampled(final_state.residual_m);
    }
    std::size_t term = 0;
    for (std::size_t i = 0; i < d.effects.size(); ++i) {
        if (const auto* p = std::get_if<EmpiricalParams>(&d.effects[i].params))
            d.empirical_profiles.push_back(MakeEmpiricalProfile(s, model, i, *p, term++));
    }
    d.gantry_t = s.Gantry().t;
    for (int a = 0; a < kAxisCount; ++a) {
        d.gantry_axes.push_back(AxisName(a));
        d.gantry_residual_before.push_back(base.axis_residuals[a]);
        d.gantry_residual_after.push_back(final_state.axis_residuals[a]);
    }
    stage("unexplained and figures");
    return d;
}

}  // namespace sistr::diagnose
