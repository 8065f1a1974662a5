#include "html_report.hpp"

#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <vector>

#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"
#include "sistr/reports/run_conditions.hpp"

namespace sistr::reports {
namespace {

const std::string kRunReportStyle = std::string(kReportStyle) + "p.note{color:#8a4b00}";

void Figure(std::ostream& html, const std::filesystem::path& out, const std::string& png,
            const std::string& caption) {
    html << "<figure><img src=\"data:image/png;base64," << EncodeBase64(ReadFigureBytes(out / png))
         << "\" alt=\"" << EscapeHtml(caption) << "\"><figcaption>" << EscapeHtml(caption)
         << " (<a href=\"" << EscapeHtml(png) << "\">" << EscapeHtml(png)
         << "</a>)</figcaption></figure>\n";
}

void Link(std::ostream& html, const std::string& file) {
    if (!file.empty())
        html << "<li><a href=\"" << EscapeHtml(file) << "\">" << EscapeHtml(file) << "</a></li>\n";
}

void Conditions(std::ostream& html, const RunConditions& c) {
    html << "<table><tbody>\n";
    for (const auto& [label, value] : c.rows) {
        html << "<tr><th>" << EscapeHtml(label) << "</th><td>" << EscapeHtml(value)
             << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

// run.events as a table: an operator reads when the air changed or the path was clipped.
void Events(std::ostream& html, const std::vector<RunEvent>& events) {
    if (events.empty()) return;
    html << "<h3>Events</h3>\n<table class=\"events\"><thead><tr><th>time (s)</th><th>kind</th>"
            "<th>text</th></tr></thead><tbody>\n";
    for (const RunEvent& e : events) {
        html << "<tr><td class=\"n\">" << EscapeHtml(e.t_s) << "</td><td>" << EscapeHtml(e.kind)
             << "</td><td>" << EscapeHtml(e.text) << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

void Tracking(std::ostream& html, const TrackingReport& t) {
    html << "<p>" << t.samples << " gantry samples over " << Fixed(t.duration_s, 2)
         << " s; encoder minus commanded:</p>\n<table><thead><tr><th>axis</th><th>unit</th>"
            "<th>mean</th><th>rms</th><th>max |e|</th></tr></thead><tbody>\n";
    for (Axis axis : kAllAxes) {
        const AxisTracking& a = t.axes[Index(axis)];
        html << "<tr><td>" << AxisName(axis) << "</td><td>" << (IsAngular(axis) ? "mrad" : "mm")
             << "</td><td class=\"n\">" << Fixed(a.mean * 1000.0, 3) << "</td><td class=\"n\">"
             << Fixed(a.rms * 1000.0, 3) << "</td><td class=\"n\">" << Fixed(a.max_abs * 1000.0, 3)
             << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

void Statistics(std::ostream& html, const Report& report) {
    html << "<table><thead><tr><th>run</th><th>beams</th><th>n (returns)</th><th>mean (cm)</th>"
            "<th>sd (cm)</th><th>no returns</th></tr></thead><tbody>\n";
    for (const RunReport& run : report.runs) {
        if (!run.ranges) continue;
        const RangeStatistics& r = *run.ranges;
        html << "<tr><td>" << EscapeHtml(r.name) << "</td><td>" << r.beam_first << "-"
             << r.beam_last << "</td><td class=\"n\">" << r.ranges_m.size()
             << "</td><td class=\"n\">" << Fixed(r.mean_m * 100.0, 2) << "</td><td class=\"n\">"
             << Fixed(r.sd_m * 100.0, 2) << "</td><td class=\"n\">"
             << Fixed(100.0 * r.NoReturnFraction(), 1) << " % of " << r.samples << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

}  // namespace

std::string ReadFigureBytes(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error(file.string() + ": cannot read the figure to embed it");
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string EncodeBase64(std::string_view bytes) {
    static constexpr char kAlphabet[] =
        "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::size_t n = std::min<std::size_t>(3, bytes.size() - i);
        std::uint32_t word = 0;
        for (std::size_t k = 0; k < 3; ++k) {
            word = (word << 8) | (k < n ? static_cast<unsigned char>(bytes[i + k]) : 0u);
        }
        for (std::size_t k = 0; k < 4; ++k) {
            out += k <= n ? kAlphabet[(word >> (18 - 6 * k)) & 0x3f] : '=';
        }
    }
    return out;
}

std::string EscapeHtml(std::string_view text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&':
                out += "&amp;";
                break;
            case '<':
                out += "&lt;";
                break;
            case '>':
                out += "&gt;";
                break;
            case '"':
                out += "&quot;";
                break;
            case '\'':
                out += "&#39;";
                break;
            default:
                out += c;
        }
    }
    return out;
}

void WriteHtmlReport(const Report& report, const std::filesystem::path& out) {
    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n"
            "<title>sistr report</title>\n<style>"
         << kRunReportStyle
         << "</style>\n</head>\n<body>\n"
            "<h1>sistr report</h1>\n<p>"
         << report.runs.size() << " run(s).</p>\n";
    html << "<h2>Ranges (seed paper Fig. 6)</h2>\n";
    if (report.histogram_png.empty()) {
        html << "<p class=\"note\">No run has scans: no range statistics.</p>\n";
    } else {
        Statistics(html, report);
        Figure(html, out, report.histogram_png,
               "Range histograms of the runs overlaid, each with its fitted normal curve (dashed)");
    }
    for (const RunReport& run : report.runs) {
        html << "<h2>Run " << EscapeHtml(run.conditions.name) << "</h2>\n<h3>Conditions</h3>\n";
        Conditions(html, run.conditions);
        Events(html, run.conditions.events);
        for (const std::string& note : run.notes)
            html << "<p class=\"note\">" << EscapeHtml(note) << "</p>\n";
        if (run.tracking) {
            html << "<h3>Gantry tracking</h3>\n";
            Tracking(html, *run.tracking);
            Figure(html, out, run.tracking_png,
                   "Commanded and encoder pose per axis, and their difference");
        }
        if (!run.range_time_png.empty()) {
            html << "<h3>Scans</h3>\n";
            Figure(html, out, run.range_time_png,
                   "Range against time and beam angle (grey: no return)");
        }
    }
    html << "<h2>Files</h2>\n<ul>\n";
    for (const std::string& file : report.files) Link(html, file);
    html << "</ul>\n</body>\n</html>\n";
    std::ofstream file(out / report.html);
    file << html.str();
    if (!file.flush()) throw Error((out / report.html).string() + ": cannot write");
}

}  // namespace sistr::reports
