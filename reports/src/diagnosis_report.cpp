#include "sistr/reports/diagnosis_report.hpp"

#include <fstream>

#include "html_report.hpp"
#include "sistr/core/error.hpp"

namespace sistr::reports {

std::filesystem::path WriteDiagnosisReport(const experiments::Diagnosis& d, const std::string& name,
                                           const std::filesystem::path& out_dir) {
    std::filesystem::create_directories(out_dir);
    std::ofstream json(out_dir / "diagnosis.json");
    json << experiments::DiagnosisJson(d);
    const auto page = out_dir / "diagnosis.html";
    std::ofstream html(page);
    html << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>Diagnosis of "
         << EscapeHtml(name) << "</title></head><body><h1>Diagnosis of " << EscapeHtml(name) << "</h1><p>Mismatch: "
         << (d.mismatch ? "yes" : "no") << "</p><table><tr><th>effect</th><th>delta BIC</th><th>explanation</th></tr>";
    for (const auto& e : d.effects) {
        html << "<tr><td>" << EscapeHtml(e.name) << "</td><td>" << e.delta_bic << "</td><td>"
             << EscapeHtml(e.explanation) << "</td></tr>";
    }
    html << "</table><pre>" << EscapeHtml(experiments::FormatDiagnosis(d)) << "</pre></body></html>\n";
    if (!html.flush() || !json.flush()) throw Error(out_dir.string() + ": cannot write the diagnosis report");
    return page;
}

}  // namespace sistr::reports
