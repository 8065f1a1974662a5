#include "sistr/reports/regression.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/reports/range_statistics.hpp"
#include "sistr/reports/tracking_report.hpp"

namespace sistr::reports {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kExpectedFile = "expected.json";
constexpr const char* kExpectedFormat = "sistr-expected/1";

// Tolerances blessed into expected.json: the analyses are deterministic, so these only absorb
// floating-point differences between builds and platforms.
Json DefaultTolerances() {
    return {{"count", 0.0},
            {"mean_m", 1e-6},
            {"sd_m", 1e-6},
            {"fraction", 1e-9},
            {"tracking_m_or_rad", 1e-9}};
}

// What the analyses give now, as expected.json's "results".
Json Analyse(const std::filesystem::path& recording) {
    Json results;
    const TrackingReport tracking = ComputeTrackingReport(recording);
    results["gantry_samples"] = tracking.samples;
    for (Axis axis : kAllAxes) {
        const AxisTracking& a = tracking.axes[Index(axis)];
        results["tracking"][std::string(AxisName(axis))] = {{"rms", a.rms}, {"max_abs", a.max_abs}};
    }
    if (std::filesystem::exists(recording / "scans.csv")) {
        const RangeStatistics r = ComputeRangeStatistics(recording, BeamSpan{});
        results["range"] = {{"beams", {r.beam_first, r.beam_last}},
                            {"samples", r.samples},
                            {"returns", r.ranges_m.size()},
                            {"mean_m", r.mean_m},
                            {"sd_m", r.sd_m},
                            {"no_return_fraction", r.NoReturnFraction()}};
    }
    return results;
}

void Compare(const std::filesystem::path& rec, const std::string& quantity, const Json& expected,
             const Json& actual, double tolerance, RegressionResult& out) {
    RegressionCheck check{rec,       quantity, expected.get<double>(), actual.get<double>(),
                          tolerance, false};
    check.passed = std::abs(check.actual - check.expected) <= tolerance;
    out.checks.push_back(check);
}

}  // namespace

bool RegressionResult::Passed() const {
    return problems.empty() && !checks.empty() &&
           std::all_of(checks.begin(), checks.end(),
                       [](const RegressionCheck& c) { return c.passed; });
}

std::vector<std::filesystem::path> FindRecordings(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir)) throw Error(dir.string() + ": not a directory");
    if (std::filesystem::exists(dir / "recording.json")) return {dir};
    std::vector<std::filesystem::path> found;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (entry.is_regular_file() && entry.path().filename() == "recording.json") {
            found.push_back(entry.path().parent_path());
        }
    }
    std::sort(found.begin(), found.end());
    return found;
}

RegressionResult RunRegression(const std::filesystem::path& dir) {
    RegressionResult result;
    result.recordings = FindRecordings(dir);
    if (result.recordings.empty())
        result.problems.push_back(dir.string() + ": no recording below it");
    for (const auto& rec : result.recordings) {
        std::ifstream in(rec / kExpectedFile);
        if (!in) {
            result.problems.push_back((rec / kExpectedFile).string() +
                                      ": missing (run with --bless to record it)");
            continue;
        }
        Json expected;
        try {
            expected = Json::parse(in);
        } catch (const Json::exception&
                     e) {  // parse_error, or out_of_range for a number beyond a double
            result.problems.push_back((rec / kExpectedFile).string() +
                                      ": not valid JSON: " + e.what());
            continue;
        }
        if (!expected.is_object() || !expected.contains("format") ||
            expected["format"] != kExpectedFormat) {
            result.problems.push_back((rec / kExpectedFile).string() + ": format is not " +
                                      kExpectedFormat);
            continue;
        }
        Json actual;
        try {
            actual = Analyse(rec);
        } catch (const Error& e) {
            result.problems.push_back(e.what());
            continue;
        }
        // A field missing or of the wrong type is that file's problem, named; the other
        // recordings are still compared.
        try {
            const Json& want = expected.at("results");
            const Json& tol = expected.at("tolerances");
            Compare(rec, "gantry samples", want.at("gantry_samples"), actual.at("gantry_samples"),
                    tol.at("count"), result);
            for (Axis axis : kAllAxes) {
                const std::string name(AxisName(axis));
                for (const char* q : {"rms", "max_abs"}) {
                    Compare(rec, "tracking " + name + " " + q, want.at("tracking").at(name).at(q),
                            actual.at("tracking").at(name).at(q), tol.at("tracking_m_or_rad"),
                            result);
                }
            }
            if (want.contains("range") != actual.contains("range")) {
                result.problems.push_back(
                    rec.string() + ": scans.csv " +
                    (want.contains("range") ? "expected but missing" : "present but not expected"));
                continue;
            }
            if (want.contains("range")) {
                const Json& w = want.at("range");
                const Json& a = actual.at("range");
                Compare(rec, "range samples", w.at("samples"), a.at("samples"), tol.at("count"),
                        result);
                Compare(rec, "range returns", w.at("returns"), a.at("returns"), tol.at("count"),
                        result);
                Compare(rec, "range mean_m", w.at("mean_m"), a.at("mean_m"), tol.at("mean_m"),
                        result);
                Compare(rec, "range sd_m", w.at("sd_m"), a.at("sd_m"), tol.at("sd_m"), result);
                Compare(rec, "range no_return_fraction", w.at("no_return_fraction"),
                        a.at("no_return_fraction"), tol.at("fraction"), result);
            }
        } catch (const Json::exception& e) {
            result.problems.push_back((rec / kExpectedFile).string() + ": " + e.what());
        }
    }
    return result;
}

std::vector<std::filesystem::path> BlessRegression(const std::filesystem::path& dir) {
    std::vector<std::filesystem::path> written;
    for (const auto& rec : FindRecordings(dir)) {
        Json expected;
        expected["format"] = kExpectedFormat;
        expected["tolerances"] = DefaultTolerances();
        expected["results"] = Analyse(rec);
        std::ofstream out(rec / kExpectedFile);
        out << expected.dump(2) << '\n';
        if (!out.flush()) throw Error((rec / kExpectedFile).string() + ": cannot write");
        written.push_back(rec / kExpectedFile);
    }
    return written;
}

std::string FormatRegression(const RegressionResult& result, bool only_failures) {
    std::string out;
    char line[400];
    std::snprintf(line, sizeof(line), "%-40s %-28s %16s %16s %10s  %s\n", "recording", "quantity",
                  "expected", "actual", "tolerance", "");
    out += line;
    for (const RegressionCheck& c : result.checks) {
        if (only_failures && c.passed) continue;
        std::snprintf(line, sizeof(line), "%-40s %-28s %16.9g %16.9g %10.3g  %s\n",
                      c.recording.filename().string().c_str(), c.quantity.c_str(), c.expected,
                      c.actual, c.tolerance, c.passed ? "ok" : "REGRESSION");
        out += line;
    }
    for (const std::string& p : result.problems) out += "problem: " + p + "\n";
    std::size_t failed = 0;
    for (const RegressionCheck& c : result.checks) failed += c.passed ? 0 : 1;
    std::snprintf(line, sizeof(line), "%zu recordings, %zu checks, %zu regressions, %zu problems\n",
                  result.recordings.size(), result.checks.size(), failed, result.problems.size());
    out += line;
    return out;
}

}  // namespace sistr::reports
