#pragma once
// One self-contained HTML page of sections (`sistr lz`'s landing_zone.html, `sistr map`'s
// map.html): per section a table of facts, tables, sentences, and figures embedded as data: URIs.
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

namespace sistr::reports {

struct PageTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  // each as long as the header
};

struct PageSection {
    std::string heading;
    std::vector<std::pair<std::string, std::string>> facts;    // label, value
    std::vector<PageTable> tables;                             // under the facts
    std::vector<std::string> notes;                            // sentences shown under the tables
    std::vector<std::pair<std::string, std::string>> figures;  // PNG relative to the page, caption
};

// Writes `html` (its directory must hold the figures). `what` names the page in errors, e.g.
// "landing-zone report". Throws sistr::Error when a figure cannot be read or the page cannot be
// written.
void WriteSectionPage(const std::filesystem::path& html, const std::string& title,
                      const std::vector<PageSection>& sections, const std::string& what);

}  // namespace sistr::reports
