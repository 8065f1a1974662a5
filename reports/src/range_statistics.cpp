#include "sistr/reports/range_statistics.hpp"

#include <cmath>

#include "sistr/core/error.hpp"
#include "sistr/recording/json_fields.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"

namespace sistr::reports {

BeamSpan ParseBeamSpan(const std::string& text) {
    BeamSpan span;
    try {
        const auto dash = text.find('-');
        std::size_t used = 0;
        span.first = std::stoi(text.substr(0, dash), &used);
        span.last = dash == std::string::npos ? span.first : std::stoi(text.substr(dash + 1));
    } catch (const std::exception&) {
        throw Error("--beams: expected FIRST-LAST or BEAM (beam numbers), got '" + text + "'");
    }
    if (span.first < 0 || span.last < span.first) {
        throw Error("--beams: expected 0 <= FIRST <= LAST, got '" + text + "'");
    }
    return span;
}

RangeStatistics ComputeRangeStatistics(const std::filesystem::path& dir, BeamSpan span) {
    const recording::RecordingMetadata meta = recording::ReadRecordingMetadata(dir);
    if (!std::filesystem::exists(dir / "scans.csv")) {
        throw Error((dir / "scans.csv").string() + ": missing (a gantry-only run has no ranges)");
    }
    const recording::ScanTable scans =
        recording::ReadScansCsv(dir / "scans.csv", meta.sensor.BeamCount());
    return ComputeRangeStatistics(meta, scans, dir, span);
}

RangeStatistics ComputeRangeStatistics(const recording::RecordingMetadata& meta,
                                       const recording::ScanTable& scans,
                                       const std::filesystem::path& dir, BeamSpan span) {
    const int beams = meta.sensor.BeamCount();
    if (span.first < 0) {
        // Within 1 deg of the middle beam (the characterisation target's beams).
        const int middle = (beams - 1) / 2;
        const int half = static_cast<int>(std::floor(1.0 / meta.sensor.res_deg + 1e-9));
        span = {middle - half, middle + half};
    }
    if (span.last >= beams) {
        throw Error("--beams: beam " + std::to_string(span.last) + " does not exist; " +
                    (dir / "recording.json").string() + " declares " + std::to_string(beams) +
                    " beams (0-" + std::to_string(beams - 1) + ")");
    }
    const double metres = recording::MetresPerUnit(meta.sensor.units);
    RangeStatistics stats;
    stats.name = meta.name;
    stats.recording = dir;
    stats.beam_first = span.first;
    stats.beam_last = span.last;
    for (std::size_t s = 0; s < scans.Scans(); ++s) {
        const auto row = scans.Row(s);
        for (int b = span.first; b <= span.last; ++b) {
            ++stats.samples;
            if (row[static_cast<std::size_t>(b)] == 0) {
                ++stats.no_returns;
            } else {
                stats.ranges_m.push_back(row[static_cast<std::size_t>(b)] * metres);
            }
        }
    }
    const auto n = static_cast<double>(stats.ranges_m.size());
    if (n > 0) {
        double sum = 0.0;
        for (double r : stats.ranges_m) sum += r;
        stats.mean_m = sum / n;
        double sq = 0.0;
        for (double r : stats.ranges_m) sq += (r - stats.mean_m) * (r - stats.mean_m);
        stats.sd_m = n > 1 ? std::sqrt(sq / (n - 1)) : 0.0;
    }
    return stats;
}

}  // namespace sistr::reports

#include <fstream>
#include <nlohmann/json.hpp>

#include "sistr/recording/csv_fields.hpp"
#include "sistr/recording/csv_writer.hpp"

namespace sistr::reports {

void WriteRangeStatisticsJson(const std::vector<RangeStatistics>& runs,
                              const std::filesystem::path& json_file) {
    nlohmann::ordered_json root;
    root["runs"] = nlohmann::ordered_json::array();
    for (const RangeStatistics& r : runs) {
        root["runs"].push_back({{"name", r.name},
                                {"recording", r.recording.string()},
                                {"beams", {r.beam_first, r.beam_last}},
                                {"samples", r.samples},
                                {"returns", r.ranges_m.size()},
                                {"no_returns", r.no_returns},
                                {"no_return_fraction", r.NoReturnFraction()},
                                {"mean_m", r.mean_m},
                                {"sd_m", r.sd_m}});
    }
    recording::WriteJsonFile(json_file, root);
}

void WriteRangeStatisticsCsv(const std::vector<RangeStatistics>& runs,
                             const std::filesystem::path& csv_file) {
    recording::CsvWriter csv(
        csv_file,
        "name,beam_first,beam_last,samples,returns,no_returns,no_return_fraction,mean_m,sd_m");
    for (const RangeStatistics& r : runs) {
        csv.Write(recording::CsvRow()
                      .Text(r.name)
                      .Integer(static_cast<long long>(r.beam_first))
                      .Integer(static_cast<long long>(r.beam_last))
                      .Integer(static_cast<long long>(r.samples))
                      .Integer(static_cast<long long>(r.ranges_m.size()))
                      .Integer(static_cast<long long>(r.no_returns))
                      .Number(r.NoReturnFraction())
                      .Number(r.mean_m)
                      .Number(r.sd_m));
    }
    csv.Close();
}

}  // namespace sistr::reports
