#pragma once
// The effects of spec section 6, each fitted on top of the current model: continuous parameters
// with Ceres (continuous_fit.hpp) from a coarse start, discrete or non-smooth ones by search.
// A candidate carries the model with the effect in it, its parameters and standard errors, and
// the change in negative log likelihood it brings (estimated on the fit subset).
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "diagnose_state.hpp"
#include "locate.hpp"

namespace sistr::diagnose {

struct Candidate {
    EffectParams params;  // which effect (EffectOf), and its fitted values
    FullModel model;
    std::map<std::string, double> stderr_;  // by parameter key (ParamValue::key)
    int parameters = 1;
    double delta_nll = 0.0;  // estimated for the whole recording; negative = better
    double seconds = 0.0;    // the fit's wall time (--verbose prints it); axis effects share theirs
    std::string
        veto;  // why the data contradict the effect's physics despite the gain ("": they do not)
};

// The effects in the model so far: the gantry effects once per axis.
using TakenEffects = std::set<std::pair<Effect, std::optional<Axis>>>;
inline bool IsTaken(const TakenEffects& taken, Effect effect, std::optional<Axis> axis = {}) {
    return taken.count({effect, axis}) > 0;
}

// Every effect not yet in the model.
std::vector<Candidate> FitCandidates(DiagnoseState& state, const FullModel& current,
                                     const TakenEffects& taken,
                                     const std::vector<ScanRegionStats>& regions);

// An effect already in `current` fitted again with everything else held: after a later effect
// joins, an earlier one that absorbed part of it is corrected. The range effects (range_bias,
// range_scale, warmup_drift, noise_level) and the continuous geometry ones (pose_latency,
// mount_misalignment); nullopt for the others.
std::optional<Candidate> RefitEffect(DiagnoseState& state, const FullModel& current, Effect effect);

// `current` without `effect` (its parameters back to nominal), for those RefitEffect takes.
FullModel WithoutEffect(const DiagnoseState& state, const FullModel& current, Effect effect);

}  // namespace sistr::diagnose
