#include "sistr/reports/landing_report.hpp"

#include <fstream>
#include <iterator>

#include "html_report.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {

const std::string kLandingStyle =
    std::string(kReportStyle) + "figure{display:inline-block;width:48%;margin:0.5%;vertical-align:top}";

}  // namespace

void WriteLandingReportHtml(const std::filesystem::path& html, const std::string& title,
                            const std::vector<LandingReportSection>& sections) {
    const std::filesystem::path dir = html.parent_path();
    std::ofstream out(html);
    if (!out) throw Error(html.string() + ": cannot write the landing-zone report");
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
        << EscapeHtml(title) << "</title><style>" << kLandingStyle << "</style></head><body>\n<h1>"
        << EscapeHtml(title) << "</h1>\n";
    for (const LandingReportSection& section : sections) {
        out << "<h2>" << EscapeHtml(section.heading) << "</h2>\n<table><tbody>\n";
        for (const auto& [label, value] : section.facts) {
            out << "<tr><th>" << EscapeHtml(label) << "</th><td>" << EscapeHtml(value)
                << "</td></tr>\n";
        }
        out << "</tbody></table>\n";
        for (const std::string& note : section.notes) out << "<p>" << EscapeHtml(note) << "</p>\n";
        for (const auto& [png, caption] : section.figures) {
            out << "<figure><img src=\"data:image/png;base64," << EncodeBase64(ReadFigureBytes(dir / png))
                << "\" alt=\"" << EscapeHtml(caption) << "\"><figcaption>" << EscapeHtml(caption)
                << " (<a href=\"" << EscapeHtml(png) << "\">" << EscapeHtml(png)
                << "</a>)</figcaption></figure>\n";
        }
    }
    out << "</body></html>\n";
    if (!out) throw Error(html.string() + ": writing the landing-zone report failed");
}

}  // namespace sistr::reports
