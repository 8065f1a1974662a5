#include "sistr/reports/diagnosis_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <utility>
#include <vector>

#include "diagnosis_figures.hpp"
#include "html_report.hpp"
#include "sistr/core/error.hpp"
#include "sistr/core/number_format.hpp"

namespace sistr::reports {
namespace {

using diagnose::Diagnosis;

const std::string kDiagnosisStyle =
    std::string(kReportStyle) + "p.verdict{font-size:1.2em;font-weight:bold}";

struct FigureFile {
    std::string png, caption;
};

// printf's %.Ng: N significant digits, the exponent form for very large or small values.
std::string Significant(double v, int digits) {
    char text[64];
    std::snprintf(text, sizeof(text), "%.*g", digits, v);
    return text;
}

// The final model's sd is all the Diagnosis keeps; it is still the nominal one unless the
// noise_level effect was accepted, and then the built-in nominal model's is drawn.
double NominalRangeSd(const Diagnosis& d) {
    for (const auto& e : d.effects)
        if (std::holds_alternative<diagnose::NoiseLevelParams>(e.params))
            return diagnose::BuiltInNominalModel().range_sd_m;
    return d.fitted_range_sd_m;
}

void WriteText(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file);
    out << text;
    if (!out.flush()) throw Error(file.string() + ": cannot write the diagnosis report");
}

std::string Where(const diagnose::DiagnosisRegion& r) {
    std::string where = Fixed(r.t0, 1) + "-" + Fixed(r.t1, 1) + " s";
    if (r.beam0 && r.beam1)
        where += ", beams " + std::to_string(*r.beam0) + "-" + std::to_string(*r.beam1);
    if (r.axis) where += ", axis " + *r.axis;
    return where;
}

void FitRows(std::ostream& html, const std::string& label, const diagnose::ModelFit& f) {
    if (f.has_scans) {
        html << "<tr><td>" << EscapeHtml(label) << "</td><td>scans</td><td class=\"n\">"
             << f.scans.n << "</td><td class=\"n\">" << Fixed(f.scans.rms_m, 4)
             << "</td><td class=\"n\">" << Fixed(f.scans.nll_per_sample, 3) << "</td></tr>\n";
    }
    html << "<tr><td>" << EscapeHtml(label) << "</td><td>gantry</td><td class=\"n\">" << f.gantry.n
         << "</td><td class=\"n\">" << Fixed(f.gantry.rms_m, 5) << "</td><td class=\"n\">"
         << Fixed(f.gantry.nll_per_sample, 3) << "</td></tr>\n";
}

void Baseline(std::ostream& html, const Diagnosis& d) {
    html << "<h2>Fit of the nominal model</h2>\n<table><thead><tr><th>model</th><th>channel</th>"
            "<th>n</th><th>rms (m; gantry m or rad)</th><th>nll per "
            "sample</th></tr></thead><tbody>\n";
    FitRows(html, "nominal", d.baseline);
    if (!d.effects.empty()) FitRows(html, "with all the effects", d.effects.back().after);
    html << "</tbody></table>\n";
}

void Regions(std::ostream& html, const Diagnosis& d) {
    html << "<h2>Where the recording departs from the nominal model</h2>\n";
    if (d.regions.empty()) {
        html << "<p>No region.</p>\n";
        return;
    }
    html << "<table><thead><tr><th>#</th><th>channel</th><th>where</th><th>what</th></tr></"
            "thead><tbody>\n";
    for (std::size_t i = 0; i < d.regions.size(); ++i) {
        const auto& r = d.regions[i];
        html << "<tr><td class=\"n\">" << i << "</td><td>" << diagnose::ChannelName(r.channel)
             << "</td><td>" << EscapeHtml(Where(r)) << "</td><td>" << EscapeHtml(r.what)
             << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

std::string Parameters(const diagnose::DiagnosedEffect& e) {
    const std::optional<Axis> axis = diagnose::AxisOf(e.params);
    std::string text = axis ? "axis = " + std::string(AxisName(*axis)) : "";
    for (const diagnose::TextValue& v : diagnose::TextValues(e.params))
        text += (text.empty() ? "" : "; ") + std::string(v.key) + " = " + v.value;
    for (const diagnose::ParamValue& p : diagnose::ParamValues(e.params)) {
        const std::string key(p.key);
        if (!text.empty()) text += "; ";
        text += key + " = " + Significant(p.value, 4);
        const auto err = e.stderr_.find(key);
        // A parameter found by search, or at a bound, has no standard error (NaN): said so.
        if (err != e.stderr_.end()) {
            text += std::isfinite(err->second) ? " \xC2\xB1 " + Significant(err->second, 2)
                                               : " (no standard error)";
        }
    }
    return text;
}

// The spec's names are plain words: no HTML to escape.
std::string_view EffectName(const diagnose::DiagnosedEffect& e) {
    return diagnose::EffectName(diagnose::EffectOf(e.params));
}

std::string After(const diagnose::ChannelFit& c, int rms_digits) {
    return Fixed(c.rms_m, rms_digits) + " / " + Fixed(c.nll_per_sample, 3);
}

void Effects(std::ostream& html, const Diagnosis& d) {
    html << "<h2>Effects (most important first)</h2>\n";
    if (d.effects.empty()) {
        html << "<p>No effect improves the fit enough to be accepted (BIC).</p>\n";
        return;
    }
    html << "<table><thead><tr><th>#</th><th>effect</th><th>parameters \xC2\xB1 standard error</th>"
            "<th>region</th><th>delta BIC</th><th>after: scans rms (m) / nll</th>"
            "<th>after: gantry rms / nll</th></tr></thead><tbody>\n";
    for (std::size_t i = 0; i < d.effects.size(); ++i) {
        const auto& e = d.effects[i];
        html << "<tr><td class=\"n\">" << i + 1 << "</td><td>" << EffectName(e) << "</td><td>"
             << EscapeHtml(Parameters(e)) << "</td><td>"
             << (e.region ? std::string("#").append(std::to_string(*e.region)) : "-")
             << "</td><td class=\"n\">" << Fixed(e.delta_bic, 1) << "</td><td class=\"n\">"
             << (e.after.has_scans ? After(e.after.scans, 4) : "-") << "</td><td class=\"n\">"
             << After(e.after.gantry, 5) << "</td></tr>\n";
    }
    html << "</tbody></table>\n<ol>\n";
    for (const auto& e : d.effects) {
        html << "<li><b>" << EffectName(e) << "</b>: " << EscapeHtml(e.explanation) << "</li>\n";
    }
    html << "</ol>\n";
}

void Unexplained(std::ostream& html, const Diagnosis& d) {
    html << "<h2>Left unexplained</h2>\n";
    if (d.unexplained.empty()) {
        html << "<p>Nothing: the final model accounts for every region.</p>\n";
        return;
    }
    html << "<table><thead><tr><th>channel</th><th>where</th><th>what</th><th>share of the "
            "residual variance a smooth function of each variable explains (held out)</th>"
            "</tr></thead><tbody>\n";
    for (const auto& u : d.unexplained) {
        std::string correlations;
        for (const auto& c : u.correlates) {
            correlations += (correlations.empty() ? "" : ", ") +
                            std::string(diagnose::VariableName(c.variable)) + " " +
                            Fixed(c.explained_fraction, 2);
        }
        html << "<tr><td>" << diagnose::ChannelName(u.region.channel) << "</td><td>"
             << EscapeHtml(Where(u.region)) << "</td><td>" << EscapeHtml(u.what) << "</td><td>"
             << EscapeHtml(correlations.empty() ? "-" : correlations) << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

// Issue 22 part 1: the candidates whose fit would have been accepted but that the recording
// cannot show, each with why.
void NotNamed(std::ostream& html, const Diagnosis& d) {
    if (d.not_named.empty()) return;
    html << "<h2>Candidates not named: the recording cannot show them</h2>\n<table><thead><tr>"
            "<th>candidate</th><th>estimated delta BIC</th><th>why not</th></tr></thead>"
            "<tbody>\n";
    for (const auto& n : d.not_named) {
        html << "<tr><td>" << EscapeHtml(n.candidate) << "</td><td class=\"n\">"
             << Fixed(n.estimated_delta_bic, 1) << "</td><td>" << EscapeHtml(n.why)
             << "</td></tr>\n";
    }
    html << "</tbody></table>\n";
}

void Timings(std::ostream& html, const Diagnosis& d) {
    html << "<h2>Time per "
            "stage</h2>\n<table><thead><tr><th>stage</th><th>s</th></tr></thead><tbody>\n";
    double total = 0.0;
    for (const auto& t : d.timings) {
        html << "<tr><td>" << EscapeHtml(t.stage) << "</td><td class=\"n\">" << Fixed(t.seconds, 2)
             << "</td></tr>\n";
        total += t.seconds;
    }
    html << "<tr><th>total</th><th class=\"n\">" << Fixed(total, 2)
         << "</th></tr>\n</tbody></table>\n";
}

void Figures(std::ostream& html, const std::filesystem::path& dir,
             const std::vector<FigureFile>& figures, const std::vector<std::string>& notes) {
    html << "<h2>Figures</h2>\n";
    for (const std::string& note : notes) html << "<p>" << EscapeHtml(note) << "</p>\n";
    for (const FigureFile& f : figures) {
        html << "<figure><img src=\"data:image/png;base64,"
             << EncodeBase64(ReadFigureBytes(dir / f.png)) << "\" alt=\"" << EscapeHtml(f.caption)
             << "\"><figcaption>" << EscapeHtml(f.caption) << " (<a href=\"" << EscapeHtml(f.png)
             << "\">" << EscapeHtml(f.png) << "</a>)</figcaption></figure>\n";
    }
}

}  // namespace

std::filesystem::path WriteDiagnosisReport(const Diagnosis& d, const std::string& name,
                                           const std::filesystem::path& out_dir) {
    std::filesystem::create_directories(out_dir);
    WriteText(out_dir / "diagnosis.json", diagnose::DiagnosisJson(d));

    std::vector<FigureFile> figures;
    std::vector<std::string> notes;
    const double nominal_sd = NominalRangeSd(d);
    if (d.residual_before.rows > 0 && d.residual_after.rows > 0) {
        WriteResidualImage(d.residual_before, name + ": residual / sd, nominal model",
                           out_dir / "residuals_before.png");
        WriteResidualImage(d.residual_after, name + ": residual / sd, with the effects",
                           out_dir / "residuals_after.png");
        figures.push_back({"residuals_before.png",
                           "Scan residual against time and beam before the effects, in units of "
                           "the nominal range "
                           "sd " +
                               Fixed(nominal_sd, 4) +
                               " m (blue: reading short of the model; grey: no value)"});
        figures.push_back({"residuals_after.png",
                           "The same after the effects, in units of the final model's range sd " +
                               Fixed(d.fitted_range_sd_m, 4) + " m"});
    } else {
        notes.push_back("The recording has no scans: no residual images.");
    }
    if (!d.scan_residuals_before.empty() || !d.scan_residuals_after.empty()) {
        WriteResidualHistogram(d.scan_residuals_before, d.scan_residuals_after, nominal_sd,
                               d.fitted_range_sd_m, out_dir / "residual_histogram.png");
        figures.push_back(
            {"residual_histogram.png",
             "Histograms of the scan residuals before and after (log counts), with N(0, sd) of the "
             "nominal and of the final model dashed and dotted"});
    } else {
        notes.push_back("No scan residual: no residual histogram.");
    }
    const std::vector<std::string> axes = GantryAxesWithResiduals(d);
    if (!axes.empty()) {
        WriteGantryResiduals(d, out_dir / "gantry_residuals.png");
        std::string drawn;
        for (const std::string& a : axes) drawn += (drawn.empty() ? "" : ", ") + a;
        const bool all_drawn = axes.size() == d.gantry_axes.size();
        figures.push_back(
            {"gantry_residuals.png",
             "Gantry tracking residual (encoder minus predicted) before and after, axes " + drawn +
                 (all_drawn ? "" : "; the other axes have no residual")});
    } else {
        notes.push_back("No gantry axis has a nonzero residual: no gantry figure.");
    }

    for (const diagnose::EmpiricalProfile& p : d.empirical_profiles) {
        if (p.v.size() < 2) continue;
        const std::string variable(diagnose::VariableName(p.variable));
        const std::string png =
            "empirical_" + std::to_string(p.effect + 1) + "_" + variable + ".png";
        WriteEmpiricalProfile(p,
                              name + ": residual against " + variable + ", effect " +
                                  std::to_string(p.effect + 1) + " (empirical)",
                              out_dir / png);
        figures.push_back({png, "Effect " + std::to_string(p.effect + 1) +
                                    " (empirical): the scan residual in its region against " +
                                    variable +
                                    ", in equal-count bins, mean and +-1 sd, without "
                                    "the fitted term and with it, and the term itself"});
    }

    std::ostringstream html;
    html << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta "
            "charset=\"utf-8\">\n<title>Diagnosis of "
         << EscapeHtml(name) << "</title>\n<style>" << kDiagnosisStyle
         << "</style>\n</head>\n<body>\n<h1>Diagnosis of " << EscapeHtml(name)
         << "</h1>\n<p class=\"verdict\">Mismatch: "
         << (d.mismatch
                 ? "yes. The recording departs from the nominal model: " +
                       std::to_string(d.effects.size()) + " effect(s) accepted, " +
                       std::to_string(d.unexplained.size()) + " region(s) left unexplained."
                 : std::string("no. The recording follows the nominal model within its noise."))
         << "</p>\n";
    Baseline(html, d);
    Regions(html, d);
    Effects(html, d);
    NotNamed(html, d);
    Unexplained(html, d);
    Figures(html, out_dir, figures, notes);
    Timings(html, d);
    html << "<h2>Files</h2>\n<ul>\n<li><a href=\"diagnosis.json\">diagnosis.json</a> (spec section "
            "6)</li>\n";
    for (const FigureFile& f : figures)
        html << "<li><a href=\"" << f.png << "\">" << f.png << "</a></li>\n";
    html << "</ul>\n</body>\n</html>\n";
    const auto page = out_dir / "diagnosis.html";
    WriteText(page, html.str());
    return page;
}

}  // namespace sistr::reports
