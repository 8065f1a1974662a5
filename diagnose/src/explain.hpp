#pragma once
// One sentence per effect that a lab operator understands: where, what the readings did, the
// physics the nominal model left out, the fitted values and how much the fit improved.
#include <string>

#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

std::string Explain(const DiagnosedEffect& effect, const ModelFit& before,
                    const DiagnosisRegion* region);

}  // namespace sistr::diagnose
