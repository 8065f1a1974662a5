#pragma once
// sistr diagnose: predict a recording with the nominal model, compare per channel as a
// likelihood, locate where it departs, explain the departure with the effects of spec section 6
// chosen greedily by BIC (with spec 6.1's empirical terms where a region's residual has structure
// no named effect explains), and say what is left unexplained. The result is the JSON of spec
// section 6 and 6.1 (DiagnosisJson) plus what the report draws (residual images before and
// after, each empirical term's residual against its variable).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sistr/diagnose/effect.hpp"
#include "sistr/diagnose/nominal_model.hpp"
#include "sistr/recording/recording.hpp"

namespace sistr::diagnose {

struct ChannelFit {
    std::size_t n = 0;
    double rms_m = 0.0;
    double nll_per_sample = 0.0;
};

struct ModelFit {
    ChannelFit scans;
    ChannelFit gantry;
    bool has_scans = false;
};

struct DiagnosisRegion {
    Channel channel = Channel::kScans;
    double t0 = 0.0, t1 = 0.0;
    std::optional<int> beam0, beam1;  // scans
    std::optional<std::string> axis;  // gantry
    std::string what;
};

struct DiagnosedEffect {
    EffectParams params;                    // which effect (EffectOf), and its fitted values
    std::map<std::string, double> stderr_;  // by parameter key (ParamValue::key); NaN: none
    std::optional<int> region;
    double delta_bic = 0.0;
    ModelFit after;
    std::string explanation;
};

// Spec 6.1: the share of a region's residual variance a smooth function of `variable` alone
// explains (smooth_fit.hpp), held out, in [0, 1].
struct Correlate {
    ResidualVariable variable = ResidualVariable::kRangeM;
    double explained_fraction = 0.0;
    bool operator==(const Correlate&) const = default;
};

struct UnexplainedRegion {
    DiagnosisRegion region;
    std::vector<Correlate> correlates;  // strongest first
    std::string what;
};

// For the report: an empirical effect's residual against its variable, binned (equal-count
// bins over the region's returns), without the term and with the final model.
struct EmpiricalProfile {
    std::size_t effect = 0;  // index into effects
    ResidualVariable variable = ResidualVariable::kRangeM;
    std::vector<double> v;  // bin centres (mean of the variable)
    std::vector<double> before_mean_m, before_sd_m, after_mean_m, after_sd_m, term_m;
};

// Time x beam images of the residual in sigma units (clamped), before and after the effects:
// rows = time bins, columns = beams; NaN where neither model nor reading has a return.
struct ResidualImage {
    int rows = 0, cols = 0;
    double t0 = 0.0, t1 = 0.0;
    std::vector<float> values;
};

// Issue 22 part 1: a candidate that would have been named (its estimated delta BIC clears the
// margin) but that the recording cannot show, and why (docs/diagnose.md section 4b). For the
// terminal and the report; not in the JSON (spec section 6 has no place for it).
struct CandidateNotNamed {
    std::string candidate;  // "noise_level", "stiction:x", "empirical:beam"
    double estimated_delta_bic = 0.0;
    std::string why;
};

struct StageTime {
    std::string stage;
    double seconds = 0.0;
};

struct Diagnosis {
    bool mismatch = false;
    ModelFit baseline;
    std::vector<DiagnosisRegion> regions;
    std::vector<DiagnosedEffect> effects;
    std::vector<UnexplainedRegion> unexplained;
    std::vector<CandidateNotNamed> not_named;  // in the order the rounds met them
    std::vector<StageTime> timings;
    // For the report: residuals before and after, as images and as samples for histograms.
    ResidualImage residual_before, residual_after;
    std::vector<float> scan_residuals_before, scan_residuals_after;  // m, returns only (subsample)
    std::vector<std::string> gantry_axes;                            // per axis, residual series
    std::vector<std::vector<float>> gantry_residual_before, gantry_residual_after;  // m or rad
    std::vector<double> gantry_t;
    std::vector<EmpiricalProfile> empirical_profiles;
    double fitted_range_sd_m = 0.0111;
};

struct DiagnoseOptions {
    NominalModel model = BuiltInNominalModel();
    std::function<void(const std::string&)> log;  // progress lines; may be empty
    // Fit every effect even when nothing departs from the nominal model (the benchmark's
    // worst case; the result is the same, only slower).
    bool always_try_effects = false;
};

// Throws sistr::Error when the recording cannot be diagnosed: no scene while it has scans
// (nothing to predict from), too short to decide (the model's diagnose.min_duration_s and
// diagnose.min_scans).
Diagnosis Diagnose(const recording::Recording& recording, const DiagnoseOptions& options);

std::string DiagnosisJson(const Diagnosis& diagnosis);  // spec section 6
// DiagnosisJson's text written to `file`; throws sistr::Error naming the file when it cannot be.
void WriteDiagnosisJson(const Diagnosis& diagnosis, const std::filesystem::path& file);
// What DiagnosisJson wrote, read back ("sistr-diagnosis/1"): DiagnosisJson of the result is the
// file's text again. The report's members (residual images and samples, fitted_range_sd_m) are
// not in the file and keep their defaults. Throws sistr::Error naming the file and the field
// (a JSON pointer) for a missing field, a value of the wrong type, a name outside the one table
// (effect, channel, axis), another format, or a key the Diagnosis has no place for
// (docs/diagnose.md, "Reading a diagnosis back").
Diagnosis ReadDiagnosisJson(const std::filesystem::path& file);
// The terminal summary: a short table, one sentence per effect, the unexplained.
std::string FormatDiagnosis(const Diagnosis& diagnosis);

}  // namespace sistr::diagnose
