#pragma once
// Spec 6.1's `empirical` effect: where a located scans region's strongest correlate explains at
// least diagnose.empirical.min_explained_fraction of its residual variance, the smooth function
// of that variable (smooth_fit.hpp: the one the correlate measured, refitted on both halves) is
// added to the mean range of the region's returns, a RangeOffsetTerm. Its change of the whole
// recording's likelihood is exact (one evaluation; the term is zero outside the region), and it
// has as many parameters as the function has basis functions. It competes with the named effects
// in the greedy selection by BIC: where a named effect is the truth it fits as well with fewer
// parameters, and where none is, the term is what explains the pattern (docs/diagnose.md 6.1).
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "effect_fits.hpp"
#include "sistr/diagnose/smooth_fit.hpp"

namespace sistr::diagnose {

// One candidate per region that qualifies; `current` is the evaluation of `cur` and
// `residual_m` its residuals (scan-major over every scan). `log` gets a line per region tried.
std::vector<Candidate> FitEmpirical(DiagnoseState& s, const FullModel& cur,
                                    const Evaluation& current, const std::vector<float>& residual_m,
                                    const std::vector<ScanRegionStats>& regions,
                                    const std::function<void(const std::string&)>& log);

// The term's value at every sample of `region` (its scans and beams, returns or not) for the
// function `g` of `variable`; NaN values of the variable (incidence off a plane) get no offset.
std::shared_ptr<const RangeOffsetTerm> MakeOffsetTerm(DiagnoseState& s, const FullModel& model,
                                                      const DiagnosisRegion& region,
                                                      ResidualVariable variable,
                                                      const SmoothFunction& g);

// For the report: the residual against the effect's variable, binned, with the term removed
// from `model` (before) and with `model` (after).
EmpiricalProfile MakeEmpiricalProfile(DiagnoseState& s, const FullModel& model,
                                      std::size_t effect_index, const EmpiricalParams& params,
                                      std::size_t term_index);

}  // namespace sistr::diagnose
