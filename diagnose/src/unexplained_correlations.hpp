#pragma once
// Pearson correlations of a scan region's residuals (residual_m: scan-major, NaN where there is
// none) with range, beam angle, speed and time, keyed by those names; empty for a gantry region.
#include <map>
#include <string>
#include <vector>

#include "diagnose_state.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

std::map<std::string, double> Correlations(DiagnoseState& s, const FullModel& model,
                                           const std::vector<float>& residual_m,
                                           const DiagnosisRegion& r);

}  // namespace sistr::diagnose
