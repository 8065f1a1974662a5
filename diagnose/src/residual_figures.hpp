#pragma once
// What the diagnosis report draws, computed from the residuals (m, scan-major, NaN where neither
// model nor reading has a return) and each reading's NLL.
#include <vector>

#include "diagnose_state.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

// Rows = time bins (at most 300), columns = beams; residual / sd clamped to +-10, a lost or
// unexpected improbable return as -10.
ResidualImage Image(const DiagnoseState& s, const std::vector<float>& residual_m,
                    const std::vector<float>& sample_nll, double sd);

// Every n-th finite residual, about 200,000 of them.
std::vector<float> Sampled(const std::vector<float>& residual_m);

}  // namespace sistr::diagnose
