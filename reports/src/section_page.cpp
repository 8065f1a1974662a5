#include "sistr/reports/section_page.hpp"

#include <fstream>

#include "html_report.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {
namespace {

const std::string kPageStyle =
    std::string(kReportStyle) +
    "figure{display:inline-block;width:48%;margin:0.5%;vertical-align:top}";

void WriteTable(std::ostream& out, const PageTable& table) {
    out << "<table><thead><tr>";
    for (const std::string& cell : table.header) out << "<th>" << EscapeHtml(cell) << "</th>";
    out << "</tr></thead><tbody>\n";
    for (const auto& row : table.rows) {
        out << "<tr>";
        for (std::size_t c = 0; c < row.size(); ++c) {
            // The first column names the row; the others are figures, right-aligned.
            out << (c == 0 ? "<th>" : "<td class=\"n\">") << EscapeHtml(row[c])
                << (c == 0 ? "</th>" : "</td>");
        }
        out << "</tr>\n";
    }
    out << "</tbody></table>\n";
}

}  // namespace

void WriteSectionPage(const std::filesystem::path& html, const std::string& title,
                      const std::vector<PageSection>& sections, const std::string& what) {
    const std::filesystem::path dir = html.parent_path();
    std::ofstream out(html);
    if (!out) throw Error(html.string() + ": cannot write the " + what);
    out << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>"
        << EscapeHtml(title) << "</title><style>" << kPageStyle << "</style></head><body>\n<h1>"
        << EscapeHtml(title) << "</h1>\n";
    for (const PageSection& section : sections) {
        out << "<h2>" << EscapeHtml(section.heading) << "</h2>\n";
        if (!section.facts.empty()) {
            out << "<table><tbody>\n";
            for (const auto& [label, value] : section.facts) {
                out << "<tr><th>" << EscapeHtml(label) << "</th><td>" << EscapeHtml(value)
                    << "</td></tr>\n";
            }
            out << "</tbody></table>\n";
        }
        for (const PageTable& table : section.tables) WriteTable(out, table);
        for (const std::string& note : section.notes) out << "<p>" << EscapeHtml(note) << "</p>\n";
        for (const auto& [png, caption] : section.figures) {
            out << "<figure><img src=\"data:image/png;base64,"
                << EncodeBase64(ReadFigureBytes(dir / png)) << "\" alt=\"" << EscapeHtml(caption)
                << "\"><figcaption>" << EscapeHtml(caption) << " (<a href=\"" << EscapeHtml(png)
                << "\">" << EscapeHtml(png) << "</a>)</figcaption></figure>\n";
        }
    }
    out << "</body></html>\n";
    if (!out) throw Error(html.string() + ": writing the " + what + " failed");
}

}  // namespace sistr::reports
