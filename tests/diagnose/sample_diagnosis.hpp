#pragma once
// A diagnosis with every member DiagnosisJson writes filled, each kind at least once: a baseline
// without scans, a scans and a gantry region, effects of six kinds (whole-number beams, an axis,
// a NaN standard error and delta BIC, no region, spec 6.1's empirical with its text parameters),
// a scans region left unexplained with its correlates and a gantry one without, and stages out of
// alphabetical order. The report's
// members are filled too, so a reader that is shown to leave them empty is shown that by a test.
#include <cmath>

#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose::testing {

inline Diagnosis SampleDiagnosis() {
    Diagnosis d;
    d.mismatch = true;
    d.baseline.has_scans = false;
    d.baseline.gantry = {3000, 0.0021, -4.1};
    d.regions.push_back({Channel::kScans, 12.0, 19.5, 120, 240, std::nullopt, "ranges short"});
    d.regions.push_back({Channel::kGantry, 3.25, 7.0, std::nullopt, std::nullopt, "pitch", "lag"});

    DiagnosedEffect smoke;
    smoke.params = ObscurantParams{14.2, 12.1, 19.4, 122, 238};
    smoke.stderr_ = {{"visibility_m", 1.1}, {"t0", 0.05}};
    smoke.region = 0;
    smoke.delta_bic = -51234.0;
    smoke.after.has_scans = true;
    smoke.after.scans = {180500, 0.012, -2.9};
    smoke.after.gantry = {3000, 0.0021, -4.1};
    smoke.explanation = "Smoke of 14 m visibility from 12.1 s to 19.4 s.";
    DiagnosedEffect bias;
    bias.params = RangeBiasParams{0.1 + 0.2};  // not a short decimal: every digit must survive
    bias.stderr_ = {{"bias_m", 1.0e-4}};
    bias.delta_bic = -812.5;
    bias.after = smoke.after;
    bias.explanation = "Every range reads 30 cm long.";
    DiagnosedEffect lag;
    lag.params = ServoLagParams{Axis::kPitch, 0.125};
    lag.stderr_ = {{"time_constant_s", 0.003}};
    lag.region = 1;
    lag.delta_bic = -400.0;
    lag.after = bias.after;
    lag.after.gantry = {3000, 0.001, -5.2};
    lag.explanation = "Pitch follows its setpoint 125 ms late.";
    DiagnosedEffect mount;
    mount.params = MountMisalignmentParams{0.001, -0.002, 0.0035};
    mount.stderr_ = {{"pitch", NAN}, {"roll", 2e-4}, {"yaw", 3e-4}};
    mount.delta_bic = NAN;
    mount.after = lag.after;
    mount.explanation = "The scanner is mounted 3.5 mrad off in yaw.";
    DiagnosedEffect stiction;
    stiction.params = StictionParams{Axis::kY, 0.031};
    stiction.after = lag.after;
    stiction.after.has_scans = false;
    stiction.explanation = "y does not move below 31 mm/s.";
    DiagnosedEffect empirical;
    empirical.params = EmpiricalParams{ResidualVariable::kBeam,
                                       "Fourier series in beam, period 20.03, 1 harmonic",
                                       3,
                                       0.8125,
                                       0.0141,
                                       40.0,
                                       42.5,
                                       8,
                                       15};
    empirical.region = 0;
    empirical.delta_bic = -2048.5;
    empirical.after = lag.after;
    empirical.explanation = "A term fitted on beam, not a named cause.";
    d.effects = {smoke, bias, lag, mount, stiction, empirical};

    UnexplainedRegion scans;
    scans.region = {Channel::kScans, 40.0, 42.5, 8, 15, std::nullopt, "a pattern across beams"};
    scans.correlates = {{ResidualVariable::kBeam, 0.8125},
                        {ResidualVariable::kRangeM, 0.25},
                        {ResidualVariable::kIncidenceDeg, 0.0}};
    scans.what = scans.region.what;
    UnexplainedRegion gantry;
    gantry.region = {Channel::kGantry, 50.0, 51.0, std::nullopt, std::nullopt, "yaw", "jumps"};
    gantry.what = gantry.region.what;
    d.unexplained = {scans, gantry};

    d.timings = {{"predict and compare", 1.5},
                 {"locate", 0.25},
                 {"explain", 3.0},
                 {"unexplained and figures", 0.125}};

    d.residual_before = {2, 2, 0.0, 1.0, {0.5F, -1.0F, 2.0F, NAN}};
    d.scan_residuals_before = {0.01F, -0.02F};
    d.gantry_axes = {"x"};
    d.gantry_t = {0.0, 0.01};
    d.fitted_range_sd_m = 0.02;
    return d;
}

}  // namespace sistr::diagnose::testing
