// One round's contenders (round_candidates.hpp).
#include "round_candidates.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "delta_bic.hpp"
#include "empirical_fit.hpp"
#include "identifiability.hpp"

namespace sistr::diagnose {

std::string CandidateName(const Candidate& c) {
    std::string name(EffectName(EffectOf(c.params)));
    if (const auto* term = std::get_if<EmpiricalParams>(&c.params)) {
        name += ':';
        name += VariableName(term->variable);
    }
    if (const std::optional<Axis> axis = AxisOf(c.params)) {
        name += ':';
        name += AxisName(Index(*axis));
    }
    return name;
}

std::vector<Candidate> RoundCandidates(DiagnoseState& s, const FullModel& model,
                                       const Evaluation& current, const TakenEffects& taken,
                                       const std::vector<ScanRegionStats>& scan_regions,
                                       const std::vector<float>& residual_m, double log_n,
                                       const std::function<void(const std::string&)>& log) {
    const NominalModel& nominal = s.Nominal();
    std::vector<Candidate> candidates = FitCandidates(s, model, taken, scan_regions);
    // Issue 22 part 1: a contender the recording cannot show is not named, and says why.
    IdentifiabilityGates gates(s, model, residual_m, scan_regions);
    for (Candidate& c : candidates) {
        if (c.veto.empty() && DeltaBic(c.delta_nll, c.parameters, log_n) <= nominal.min_delta_bic)
            c.veto = gates.WhyNot(c);
    }
    // Spec 6.1: a located region's pattern as a fitted term, ranked with the named effects.
    const auto empirical_start = std::chrono::steady_clock::now();
    std::vector<Candidate> empirical =
        FitEmpirical(s, model, current, residual_m, scan_regions, log);
    // A term stands for physics outside the table: where a named effect explains as much of
    // the misfit (its likelihood gain at least the term's, whatever the gates then say of
    // its size this round), the pattern is that effect's, and the term is not offered.
    double best_named = 0.0;
    for (const Candidate& c : candidates)
        if (c.veto.empty()) best_named = std::min(best_named, c.delta_nll);
    for (Candidate& c : empirical) {
        c.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - empirical_start)
                .count();
        if (c.delta_nll >= best_named) {
            log("  " + CandidateName(c) + ": a named effect explains as much; not offered");
            continue;
        }
        candidates.push_back(std::move(c));
    }
    std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
        return DeltaBic(a.delta_nll, a.parameters, log_n) <
               DeltaBic(b.delta_nll, b.parameters, log_n);
    });
    for (const Candidate& c : candidates) {
        char took[32];
        std::snprintf(took, sizeof took, " (%.2f s)", c.seconds);
        log("  fitted " + CandidateName(c) + ": estimated delta BIC " +
            std::to_string(DeltaBic(c.delta_nll, c.parameters, log_n)) + took);
    }
    return candidates;
}

}  // namespace sistr::diagnose
