#pragma once
// Spec 6.1's correlates of a region: for each variable, the share of the region's residual
// variance a smooth function of it alone explains (smooth_fit.hpp), strongest first. Scans
// regions: the returns with a residual in the region's time span and beams, against all eleven
// variables; gantry regions: the region axis's encoder residual against those a gantry sample has
// (time_s, speed_mps and the six encoder coordinates). The samples are whole scans (or gantry
// samples) evenly spaced over the region, at most kMaxCorrelateSamples; alternate ones are the two
// halves the smooth fit holds out in turn, so the encoder noise a scan's beams share stays in one.
#include <cstdint>
#include <span>
#include <vector>

#include "diagnose_state.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "sistr/diagnose/smooth_fit.hpp"

namespace sistr::diagnose {

inline constexpr std::size_t kMaxCorrelateSamples = 16000;

// Samples of a scans region (index scan * beams + beam) and the half each is in.
struct RegionSamples {
    std::vector<std::uint32_t> sample;
    std::vector<std::uint8_t> fold;
};
// The region's returns with a residual (residual_m finite: scan-major over every scan) within 5
// of `model`'s range sd (gross outliers are no pattern), from scans evenly spaced, at most
// max_samples of them (0: all).
RegionSamples SampleScanRegion(const DiagnoseState& s, const FullModel& model,
                               const std::vector<float>& residual_m, const DiagnosisRegion& region,
                               std::size_t max_samples);

// `variable` at each sample under `model`'s geometry (the pose at the scan time less its
// latency); NaN where it has no value (incidence_deg off any plane).
std::vector<double> VariableAt(DiagnoseState& s, const FullModel& model, ResidualVariable variable,
                               std::span<const std::uint32_t> samples);

// Correlates of a scans region's residuals (residual_m as SampleScanRegion's) or of a gantry
// region's axis residuals (axis_residuals[axis] per gantry sample).
std::vector<Correlate> ScanCorrelates(DiagnoseState& s, const FullModel& model,
                                      const std::vector<float>& residual_m,
                                      const DiagnosisRegion& region);
std::vector<Correlate> GantryCorrelates(const DiagnoseState& s,
                                        const std::vector<std::vector<float>>& axis_residuals,
                                        const DiagnosisRegion& region);

// The smooth fit's options for `variable` (a periodic basis for beams).
SmoothFitOptions SmoothOptionsFor(ResidualVariable variable);

}  // namespace sistr::diagnose
