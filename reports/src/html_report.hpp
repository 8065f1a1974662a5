#pragma once
// report.html: one self-contained HTML5 page (no external resources, no script) with the
// figures embedded as data: URIs and links to the files beside it.
#include <filesystem>
#include <string>
#include <string_view>

#include "sistr/reports/report.hpp"

namespace sistr::reports {

// The pages' common look (no external resources); each page appends its own rules.
inline constexpr const char* kReportStyle =
    "body{font-family:sans-serif;margin:2em;max-width:1250px;color:#111;background:#fff}"
    "table{border-collapse:collapse;margin:0.5em 0 1em}"
    "td,th{border:1px solid #bbb;padding:0.2em 0.6em;text-align:left;vertical-align:top}"
    "td.n{text-align:right;font-variant-numeric:tabular-nums}"
    "img{max-width:100%;height:auto;border:1px solid #ddd}";

// RFC 4648 section 4 base64, with '=' padding.
std::string EncodeBase64(std::string_view bytes);

// Text made safe for HTML element content and attribute values.
std::string EscapeHtml(std::string_view text);

// The bytes of a figure to embed; an Error naming the file when it cannot be read.
std::string ReadFigureBytes(const std::filesystem::path& file);

// Writes OUT/report.html, embedding the PNGs `report` names from OUT.
void WriteHtmlReport(const Report& report, const std::filesystem::path& out_dir);

}  // namespace sistr::reports
