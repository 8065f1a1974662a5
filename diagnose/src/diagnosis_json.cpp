// The diagnosis as spec section 6's (and 6.1's) JSON (and that written to a file), and as the
// terminal summary. diagnosis_json_reader.cpp reads the JSON back.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/diagnose/diagnosis.hpp"

namespace sistr::diagnose {
namespace {

using Json = nlohmann::ordered_json;

Json Number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json ChannelJson(const ChannelFit& c) {
    return Json{
        {"n", c.n}, {"rms_m", Number(c.rms_m)}, {"nll_per_sample", Number(c.nll_per_sample)}};
}

Json Fit(const ModelFit& f) {
    Json j = Json::object();
    if (f.has_scans) j["scans"] = ChannelJson(f.scans);
    j["gantry"] = ChannelJson(f.gantry);
    return j;
}

Json Region(const DiagnosisRegion& r) {
    return Json{{"channel", std::string(ChannelName(r.channel))},
                {"t0", r.t0},
                {"t1", r.t1},
                {"beam0", r.beam0 ? Json(*r.beam0) : Json(nullptr)},
                {"beam1", r.beam1 ? Json(*r.beam1) : Json(nullptr)},
                {"axis", r.axis ? Json(*r.axis) : Json(nullptr)},
                {"what", r.what}};
}

// The parameters under their JSON keys: the axis first, then the text ones (empirical's variable
// and form), then the numbers in the field table's order; integer-valued ones (beams) as integers.
Json Params(const EffectParams& p) {
    Json params = Json::object();
    if (const std::optional<Axis> axis = AxisOf(p))
        params["axis"] = std::string(sistr::AxisName(*axis));
    for (const TextValue& v : TextValues(p)) params[std::string(v.key)] = v.value;
    for (const ParamValue& v : ParamValues(p)) {
        params[std::string(v.key)] =
            v.integer ? Json(static_cast<long long>(std::llround(v.value))) : Number(v.value);
    }
    return params;
}

std::string Fixed(const char* format, double v) {
    char text[64];
    std::snprintf(text, sizeof(text), format, v);
    return text;
}

}  // namespace

std::string DiagnosisJson(const Diagnosis& d) {
    Json j;
    j["format"] = "sistr-diagnosis/1";
    j["mismatch"] = d.mismatch;
    j["baseline"] = Fit(d.baseline);
    j["regions"] = Json::array();
    for (const DiagnosisRegion& r : d.regions) j["regions"].push_back(Region(r));
    j["effects"] = Json::array();
    for (const DiagnosedEffect& e : d.effects) {
        Json err = Json::object();
        for (const auto& [k, v] : e.stderr_) err[k] = Number(v);
        j["effects"].push_back(Json{{"name", std::string(EffectName(EffectOf(e.params)))},
                                    {"params", Params(e.params)},
                                    {"stderr", err},
                                    {"region", e.region ? Json(*e.region) : Json(nullptr)},
                                    {"delta_bic", Number(e.delta_bic)},
                                    {"after", Fit(e.after)},
                                    {"explanation", e.explanation}});
    }
    j["unexplained"] = Json::array();
    for (const UnexplainedRegion& u : d.unexplained) {
        Json entry = Region(u.region);
        Json correlates = Json::array();
        for (const Correlate& c : u.correlates) {
            correlates.push_back(Json{{"variable", std::string(VariableName(c.variable))},
                                      {"explained_fraction", Number(c.explained_fraction)}});
        }
        entry["correlates"] = correlates;
        j["unexplained"].push_back(entry);
    }
    Json timing = Json::object();
    for (const StageTime& t : d.timings) timing[t.stage] = t.seconds;
    j["timing_s"] = timing;
    return j.dump(2) + "\n";
}

void WriteDiagnosisJson(const Diagnosis& diagnosis, const std::filesystem::path& file) {
    const std::string text = DiagnosisJson(diagnosis);
    std::ofstream out(file, std::ios::binary);
    out << text;
    out.close();
    if (!out) throw Error(file.string() + ": cannot write");
}

std::string FormatDiagnosis(const Diagnosis& d) {
    std::string out;
    auto line = [&](const std::string& s) { out += s + "\n"; };
    line(std::string("mismatch: ") + (d.mismatch ? "yes" : "no"));
    line("                      n      rms (m)   nll/sample");
    if (d.baseline.has_scans) {
        line("  scans (nominal) " + Fixed("%9.0f", static_cast<double>(d.baseline.scans.n)) +
             Fixed("  %10.4f", d.baseline.scans.rms_m) +
             Fixed("  %10.3f", d.baseline.scans.nll_per_sample));
    }
    line("  gantry (nominal)" + Fixed("%9.0f", static_cast<double>(d.baseline.gantry.n)) +
         Fixed("  %10.5f", d.baseline.gantry.rms_m) +
         Fixed("  %10.3f", d.baseline.gantry.nll_per_sample));
    if (!d.regions.empty()) {
        line("regions where the recording departs from the nominal model:");
        for (const DiagnosisRegion& r : d.regions) {
            std::string where = "  " + std::string(ChannelName(r.channel)) + " " +
                                Fixed("%.1f", r.t0) + "-" + Fixed("%.1f", r.t1) + " s";
            if (r.beam0)
                where += ", beams " + std::to_string(*r.beam0) + "-" + std::to_string(*r.beam1);
            if (r.axis) where += ", axis " + *r.axis;
            line(where + ": " + r.what);
        }
    }
    if (!d.effects.empty()) {
        line("effects (most important first):       delta BIC   nll/sample after (scans, gantry)");
        for (const DiagnosedEffect& e : d.effects) {
            std::string name(EffectName(EffectOf(e.params)));
            if (const std::optional<Axis> axis = AxisOf(e.params))
                name += " (" + std::string(sistr::AxisName(*axis)) + ")";
            name.resize(std::max<std::size_t>(name.size(), 36), ' ');
            line("  " + name + Fixed("%12.0f", e.delta_bic) + "   " +
                 (e.after.has_scans ? Fixed("%.3f", e.after.scans.nll_per_sample)
                                    : std::string("-")) +
                 ", " + Fixed("%.3f", e.after.gantry.nll_per_sample));
        }
        for (const DiagnosedEffect& e : d.effects) line("- " + e.explanation);
    }
    for (const UnexplainedRegion& u : d.unexplained) {
        std::string where = "unexplained: " + std::string(ChannelName(u.region.channel)) + " " +
                            Fixed("%.1f", u.region.t0) + "-" + Fixed("%.1f", u.region.t1) + " s";
        if (u.region.beam0)
            where += ", beams " + std::to_string(*u.region.beam0) + "-" +
                     std::to_string(*u.region.beam1);
        if (u.region.axis) where += ", axis " + *u.region.axis;
        where += ": " + u.what;
        // The three strongest: the rest explain less still.
        for (std::size_t k = 0; k < u.correlates.size() && k < 3; ++k) {
            where += ", " + std::string(VariableName(u.correlates[k].variable)) + " explains " +
                     Fixed("%.2f", u.correlates[k].explained_fraction);
        }
        line(where);
    }
    for (const CandidateNotNamed& n : d.not_named)
        line("not named: " + n.candidate + " (estimated delta BIC " +
             Fixed("%.0f", n.estimated_delta_bic) + "): " + n.why);
    std::string timing = "time per stage:";
    for (const StageTime& t : d.timings)
        timing += " " + t.stage + " " + Fixed("%.2f", t.seconds) + " s;";
    line(timing);
    return out;
}

}  // namespace sistr::diagnose
