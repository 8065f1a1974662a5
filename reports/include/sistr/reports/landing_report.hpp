#pragma once
// landing_zone.html: one self-contained page for `sistr lz`: per section (the whole input, or
// one pass of a recording) a table of facts and its figures embedded as data: URIs.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sistr::reports {

struct LandingReportSection {
    std::string heading;
    std::vector<std::pair<std::string, std::string>> facts;    // label, value
    std::vector<std::string> notes;                            // sentences shown under the table
    std::vector<std::pair<std::string, std::string>> figures;  // PNG relative to the page, caption
};

// Writes `html` (its directory must hold the figures). Throws sistr::Error when a figure cannot
// be read or the page cannot be written.
void WriteLandingReportHtml(const std::filesystem::path& html, const std::string& title,
                            const std::vector<LandingReportSection>& sections);

}  // namespace sistr::reports
