#pragma once
// `sistr diagnose --report DIR`: the diagnosis shown. diagnosis.html (self-contained, figures
// embedded) with the effect table and each effect's sentence, and the figures as PNG: the
// residual images (time x beam) before and after the effects, the residual histograms with the
// fitted noise model overlaid, and the gantry tracking residuals per axis before and after.
#include <filesystem>
#include <string>

#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::reports {

// Writes into `out_dir` (created); returns the HTML page's path. Throws sistr::Error when a file
// cannot be written.
std::filesystem::path WriteDiagnosisReport(const diagnose::Diagnosis& diagnosis,
                                           const std::string& recording_name,
                                           const std::filesystem::path& out_dir);

}  // namespace sistr::reports
