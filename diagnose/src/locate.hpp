#pragma once
// Where a recording departs from a model, robust to the noise and to isolated outliers: scans are
// cut into blocks of time x beams, a block is flagged when it holds more improbable readings than
// the model allows (binomial), or its residuals' mean or spread departs at six sigma; flagged
// blocks joined by adjacency are a region unless it is one block of a few odd readings. Gantry
// axes likewise, in half-second windows of encoder residuals beyond five sigma. The numbers are
// the nominal model file's diagnose.locate.
#include <vector>

#include "gantry_model.hpp"
#include "scan_likelihood.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {

struct ScanRegionStats {
    DiagnosisRegion region;
    double mean_residual_m = 0.0;  // of readings with a return on both sides
    double lost_fraction = 0.0;    // readings 0 where the model expects a return
    double short_fraction = 0.0;   // readings more than 5 sigma short
    double median_short_m = 0.0;   // where the short readings sit
    double mad_short_m = 0.0;
    double area = 0.0;  // s x beams
};

// `sample_nll` and `residual_m` per sample of `prediction` (all scans, in order).
std::vector<ScanRegionStats> LocateScanRegions(const ScanObservations& obs,
                                               const ScanPrediction& prediction,
                                               const std::vector<float>& sample_nll,
                                               const std::vector<float>& residual_m, double sd_m,
                                               const NominalModel::Locate& thresholds);

// Per axis, from the encoder residuals (m or rad) under the model.
std::vector<DiagnosisRegion> LocateGantryRegions(const GantrySeries& g, int axis,
                                                 const std::vector<float>& residuals, double sd,
                                                 const NominalModel::Locate& thresholds);

}  // namespace sistr::diagnose
