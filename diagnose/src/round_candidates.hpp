#pragma once
// One round of the greedy search (diagnose.cpp): the contenders for the next effect, best first.
#include <functional>
#include <string>
#include <vector>

#include "effect_fits.hpp"

namespace sistr::diagnose {

// "servo_lag:x", "empirical:beam": a candidate's name in the log and in `not_named`.
std::string CandidateName(const Candidate& c);

// Every effect not yet taken, fitted against `model` (whose evaluation is `current` and whose
// scan residuals are `residual_m`), each the recording cannot show vetoed with the reason why
// (issue 22's identifiability gates), then spec 6.1's empirical terms where no named effect
// explains as much; sorted by estimated delta BIC. `log` gets a line per candidate.
std::vector<Candidate> RoundCandidates(DiagnoseState& s, const FullModel& model,
                                       const Evaluation& current, const TakenEffects& taken,
                                       const std::vector<ScanRegionStats>& scan_regions,
                                       const std::vector<float>& residual_m, double log_n,
                                       const std::function<void(const std::string&)>& log);

}  // namespace sistr::diagnose
