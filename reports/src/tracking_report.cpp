#include "sistr/reports/tracking_report.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "sistr/core/error.hpp"
#include "sistr/recording/csv_fields.hpp"
#include "sistr/recording/csv_writer.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/json_fields.hpp"
#include "sistr/recording/recording_metadata.hpp"

namespace sistr::reports {

TrackingReport ComputeTrackingReport(const std::filesystem::path& dir) {
    const recording::RecordingMetadata meta = recording::ReadRecordingMetadata(dir);
    const auto unknown = nlohmann::json::parse(meta.unknown_json);
    std::string status;
    if (unknown.contains("run") && unknown["run"].contains("status")) {
        status = unknown["run"]["status"].get<std::string>();
    }
    return ComputeTrackingReport(meta.name, status, recording::ReadGantryCsv(dir / "gantry.csv"));
}

TrackingReport ComputeTrackingReport(const std::string& name, const std::string& run_status,
                                     const std::vector<GantrySample>& samples) {
    TrackingReport report;
    report.name = name;
    report.run_status = run_status;
    report.samples = samples.size();
    report.duration_s = samples.back().t - samples.front().t;
    for (Axis axis : kAllAxes) {
        AxisTracking& a = report.axes[Index(axis)];
        double sum = 0.0, sum_sq = 0.0;
        for (const GantrySample& s : samples) {
            const double e = s.encoder[axis] - s.commanded[axis];
            sum += e;
            sum_sq += e * e;
            a.max_abs = std::max(a.max_abs, std::abs(e));
        }
        const auto n = static_cast<double>(samples.size());
        a.mean = sum / n;
        a.rms = std::sqrt(sum_sq / n);
    }
    return report;
}

std::string FormatTrackingSummary(const TrackingReport& r) {
    std::string out = "recording '" + r.name + "'" +
                      (r.run_status.empty() ? "" : " (" + r.run_status + ")") + ": " +
                      std::to_string(r.samples) + " gantry samples over ";
    char line[160];
    std::snprintf(line, sizeof(line),
                  "%.2f s\n  axis   encoder - commanded:  mean      rms       max\n", r.duration_s);
    out += line;
    for (Axis axis : kAllAxes) {
        const AxisTracking& a = r.axes[Index(axis)];
        const double k = 1000.0;  // shown in mm and mrad
        std::snprintf(line, sizeof(line), "  %-6s %26.3f %9.3f %9.3f %s\n",
                      std::string(AxisName(axis)).c_str(), a.mean * k, a.rms * k, a.max_abs * k,
                      IsAngular(axis) ? "mrad" : "mm");
        out += line;
    }
    return out;
}

void WriteTrackingReport(const TrackingReport& r, const std::filesystem::path& out_dir) {
    std::error_code ec;
    std::filesystem::create_directories(out_dir, ec);
    if (ec) throw Error(out_dir.string() + ": cannot create: " + ec.message());
    nlohmann::ordered_json json;
    json["name"] = r.name;
    json["run_status"] = r.run_status;
    json["samples"] = r.samples;
    json["duration_s"] = r.duration_s;
    for (Axis axis : kAllAxes) {
        const AxisTracking& a = r.axes[Index(axis)];
        json["tracking"][std::string(AxisName(axis))] = {
            {"unit", AxisUnit(axis)}, {"mean", a.mean}, {"rms", a.rms}, {"max_abs", a.max_abs}};
    }
    recording::WriteJsonFile(out_dir / "tracking.json", json);
    std::ofstream summary(out_dir / "summary.txt");
    summary << FormatTrackingSummary(r);
    if (!summary.flush()) throw Error((out_dir / "summary.txt").string() + ": write failed");
}

}  // namespace sistr::reports

namespace sistr::reports {

void WriteTrackingCsv(const TrackingReport& r, const std::filesystem::path& csv_file) {
    recording::CsvWriter csv(csv_file, "axis,unit,mean,rms,max_abs");
    for (Axis axis : kAllAxes) {
        const AxisTracking& a = r.axes[Index(axis)];
        constexpr double kMilli = 1000.0;
        csv.Write(recording::CsvRow()
                      .Text(AxisName(axis))
                      .Text(IsAngular(axis) ? "mrad" : "mm")
                      .Number(a.mean * kMilli)
                      .Number(a.rms * kMilli)
                      .Number(a.max_abs * kMilli));
    }
    csv.Close();
}

}  // namespace sistr::reports
