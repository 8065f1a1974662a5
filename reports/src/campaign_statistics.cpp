#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "sistr/core/error.hpp"
#include "sistr/reports/campaign_report.hpp"

namespace sistr::reports {
namespace {

using Json = nlohmann::ordered_json;

Json ReadCampaignIndex(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) throw Error(file.string() + ": cannot read (is this a campaign's --out directory?)");
    Json index = Json::parse(in, nullptr, false);
    if (index.is_discarded() || !index.is_object())
        throw Error(file.string() + ": not a JSON object");
    for (const char* key : {"campaign", "runs"}) {
        if (!index.contains(key)) throw Error(file.string() + ": no key '" + key + "'");
    }
    if (!index["runs"].is_array()) throw Error(file.string() + ": 'runs' is not a list");
    return index;
}

std::string StringField(const Json& run, const char* key, const std::filesystem::path& file,
                        std::size_t i) {
    if (!run.contains(key) || !run[key].is_string()) {
        throw Error(file.string() + ": runs[" + std::to_string(i) + "]." + key +
                    ": expected a string (campaign.json of an older sistr? run the campaign "
                    "again)");
    }
    return run[key].get<std::string>();
}

// "{type: uniform, visibility_m: 15}" -> "uniform, 15": the values without their keys.
std::string ShortValue(const std::string& flow) {
    std::string out;
    std::size_t word_start = 0;
    for (char c : flow) {
        if (c == '{' || c == '}' || c == '[' || c == ']') continue;
        if (c == ':') {
            out.resize(word_start);  // drop the key just read
            continue;
        }
        out += c;
        if (c == ',') word_start = out.size();
    }
    const auto first = out.find_first_not_of(' ');
    const auto last = out.find_last_not_of(' ');
    return first == std::string::npos ? std::string() : out.substr(first, last - first + 1);
}

// The text as a number when all of it is one ("15", "2.5e1"), else nothing.
std::optional<double> WholeNumber(const std::string& text) {
    if (text.empty()) return std::nullopt;
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (end != text.c_str() + text.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::optional<AcrossRuns> Spread(const std::vector<double>& values) {
    if (values.empty()) return std::nullopt;
    AcrossRuns a;
    a.runs = values.size();
    for (double v : values) a.mean += v;
    a.mean /= static_cast<double>(values.size());
    if (values.size() > 1) {
        double sum_sq = 0.0;
        for (double v : values) sum_sq += (v - a.mean) * (v - a.mean);
        a.sd = std::sqrt(sum_sq / static_cast<double>(values.size() - 1));
    }
    return a;
}

struct PointRuns {
    CampaignPoint point;
    std::vector<double> means, sds, no_returns;
};

}  // namespace

CampaignStatistics ComputeCampaignStatistics(const std::filesystem::path& dir, BeamSpan beams) {
    const std::filesystem::path file = dir / "campaign.json";
    const Json index = ReadCampaignIndex(file);
    CampaignStatistics stats;
    stats.campaign = index["campaign"].is_string() ? index["campaign"].get<std::string>() : "";
    std::vector<PointRuns> points;
    std::map<std::string, std::size_t> point_of;
    for (std::size_t i = 0; i < index["runs"].size(); ++i) {
        const Json& run = index["runs"][i];
        const std::string name = StringField(run, "name", file, i);
        if (!run.contains("swept") || !run["swept"].is_object()) {
            throw Error(file.string() + ": runs[" + std::to_string(i) +
                        "].swept: expected an object of the swept keys' values (campaign.json "
                        "of an older sistr? run the campaign again)");
        }
        std::string swept, label, keys;
        std::optional<double> numeric;
        for (const auto& [key, value] : run["swept"].items()) {
            const std::string text = value.is_string() ? value.get<std::string>() : value.dump();
            swept += (swept.empty() ? "" : ", ") + key + "=" + text;
            label += (label.empty() ? "" : "; ") + ShortValue(text);
            keys += (keys.empty() ? "" : ", ") + key;
            numeric = run["swept"].size() == 1 ? WholeNumber(text) : std::nullopt;
        }
        if (stats.swept_keys.empty()) stats.swept_keys = keys.empty() ? "(nothing swept)" : keys;
        if (!run.contains("exit_status") || run["exit_status"] != 0) {
            stats.notes.push_back(name + " left out: it did not complete (exit status " +
                                  (run.contains("exit_status") ? run["exit_status"].dump() : "?") +
                                  ")");
            continue;
        }
        const std::filesystem::path recording = dir / StringField(run, "recording", file, i);
        if (!std::filesystem::exists(recording / "scans.csv")) {
            stats.notes.push_back(name + " left out: no scans.csv (a gantry-only run)");
            continue;
        }
        const RangeStatistics r = ComputeRangeStatistics(recording, beams);
        stats.beam_first = r.beam_first;
        stats.beam_last = r.beam_last;
        auto [at, added] = point_of.emplace(swept, points.size());
        if (added) {
            points.push_back({});
            points.back().point.swept = swept;
            points.back().point.label = label.empty() ? "(all)" : label;
            points.back().point.numeric_value = numeric;
        }
        PointRuns& p = points[at->second];
        p.point.runs.push_back(name);
        if (!r.ranges_m.empty()) p.means.push_back(r.mean_m);
        if (r.ranges_m.size() > 1) p.sds.push_back(r.sd_m);
        p.no_returns.push_back(r.NoReturnFraction());
    }
    if (points.empty()) {
        throw Error(file.string() + ": no completed run with scans to report" +
                    (stats.notes.empty() ? "" : " (" + stats.notes.front() + ")"));
    }
    for (PointRuns& p : points) {
        p.point.mean_range_m = Spread(p.means);
        p.point.range_sd_m = Spread(p.sds);
        p.point.no_return_fraction = *Spread(p.no_returns);
        stats.points.push_back(std::move(p.point));
    }
    return stats;
}

}  // namespace sistr::reports
