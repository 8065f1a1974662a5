#pragma once
// The figures of `sistr diagnose --report`: the residual image (time x beam, in sigma units),
// the residual histograms with the noise model overlaid, the gantry tracking residuals per
// axis, and each empirical term's residual against its variable, each before and after.
#include <filesystem>
#include <string>
#include <vector>

#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::reports {

inline constexpr int kResidualImageWidthPx = 1000;
inline constexpr int kResidualImageHeightPx = 700;
inline constexpr int kResidualHistogramWidthPx = 1000;
inline constexpr int kResidualHistogramHeightPx = 620;
inline constexpr int kGantryResidualWidthPx = 1200;
inline constexpr int kGantryResidualPanelHeightPx = 230;  // one panel per axis drawn, plus a margin
inline constexpr int kEmpiricalProfileWidthPx = 1000;
inline constexpr int kEmpiricalProfileHeightPx = 560;
inline constexpr double kResidualClampSigma = 5.0;

// Beams across, time up, colour the residual (reading minus model) over the model's range sd on
// a diverging map clamped at +-kResidualClampSigma, cells without a value in grey. `image` must
// have rows * cols values and at least one row.
void WriteResidualImage(const diagnose::ResidualImage& image, const std::string& title,
                        const std::filesystem::path& png);

// The scan residuals (m, shown in cm) before and after, overlaid on a log count axis, with the
// normal curves N(0, nominal_sd_m) scaled to `before` and N(0, final_sd_m) scaled to `after`;
// the x axis spans the central 99 % of the residuals and at least +-6 sd.
// At least one of the two sets must hold a residual.
void WriteResidualHistogram(const std::vector<float>& before_m, const std::vector<float>& after_m,
                            double nominal_sd_m, double final_sd_m,
                            const std::filesystem::path& png);

// The axes with a nonzero residual before or after (the only ones drawn), in the diagnosis'
// order.
std::vector<std::string> GantryAxesWithResiduals(const diagnose::Diagnosis& diagnosis);

// Encoder minus predicted against time, one panel per axis of GantryAxesWithResiduals (mm or
// mrad), before and after; the height is kGantryResidualPanelHeightPx per panel plus 60 px.
// Throws sistr::Error when no axis has a residual or a series' length is not gantry_t's.
void WriteGantryResiduals(const diagnose::Diagnosis& diagnosis, const std::filesystem::path& png);

// Spec 6.1: an empirical effect's residual (cm) against its variable, binned, before the term
// and after, mean and +-1 sd, with the fitted term. Throws sistr::Error for fewer than two bins or
// series of unequal length. diagnosis_empirical_figure.cpp.
void WriteEmpiricalProfile(const diagnose::EmpiricalProfile& profile, const std::string& title,
                           const std::filesystem::path& png);

}  // namespace sistr::reports
