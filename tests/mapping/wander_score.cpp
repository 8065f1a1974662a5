#include "wander_score.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "sistr/core/error.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/recording/gantry_csv.hpp"

namespace sistr::testing {
namespace {

double Wrapped(double angle) {
    return angle - 2.0 * std::numbers::pi * std::round(angle / (2.0 * std::numbers::pi));
}

}  // namespace

CentredRms CentredRmsError(const std::vector<Pose>& estimate, const std::vector<Pose>& truth) {
    if (estimate.size() != truth.size() || truth.empty()) {
        throw Error("centred RMS: " + std::to_string(estimate.size()) + " poses against " +
                    std::to_string(truth.size()) + " true ones");
    }
    CentredRms rms;
    const double n = static_cast<double>(truth.size());
    for (int k = 0; k < kAxisCount; ++k) {
        std::vector<double> error(truth.size());
        double mean = 0.0;
        for (std::size_t s = 0; s < truth.size(); ++s) {
            error[s] = estimate[s].values[k] - truth[s].values[k];
            if (k >= 3) error[s] = Wrapped(error[s]);
            mean += error[s] / n;
        }
        double sq = 0.0;
        for (double e : error) sq += (e - mean) * (e - mean);
        rms.values[k] = std::sqrt(sq / n);
    }
    return rms;
}

std::vector<Pose> GantryPosesAt(const std::vector<GantrySample>& gantry,
                                const std::vector<double>& t, GantryColumns columns) {
    if (gantry.empty()) throw Error("gantry poses: no samples");
    const auto pose = [&](std::size_t i) {
        return columns == GantryColumns::kEncoder ? gantry[i].encoder : gantry[i].commanded;
    };
    std::vector<Pose> out;
    out.reserve(t.size());
    std::size_t i = 0;
    for (double ts : t) {
        while (i + 1 < gantry.size() && gantry[i + 1].t <= ts) ++i;
        if (i + 1 == gantry.size() || ts <= gantry[i].t) {
            out.push_back(pose(i));
            continue;
        }
        const double u = (ts - gantry[i].t) / (gantry[i + 1].t - gantry[i].t);
        const Pose a = pose(i), b = pose(i + 1);
        Pose p;
        for (int k = 0; k < kAxisCount; ++k) {
            const double step =
                k >= 3 ? Wrapped(b.values[k] - a.values[k]) : b.values[k] - a.values[k];
            p.values[k] = a.values[k] + u * step;
        }
        out.push_back(p);
    }
    return out;
}

FlightScore ScoreFlight(const std::filesystem::path& recording_dir,
                        const std::filesystem::path& truth_poses,
                        const std::filesystem::path& mapped_poses) {
    std::vector<double> t, mapped_t;
    std::vector<Pose> truth, mapped;
    mapping::ReadPosesCsv(truth_poses, t, truth);
    mapping::ReadPosesCsv(mapped_poses, mapped_t, mapped);
    if (mapped_t != t) {
        throw Error(mapped_poses.string() + ": " + std::to_string(mapped_t.size()) +
                    " poses whose times are not the " + std::to_string(t.size()) +
                    " scan times of " + truth_poses.string());
    }
    const auto gantry = recording::ReadGantryCsv(recording_dir / "gantry.csv");
    FlightScore score;
    score.scans = t.size();
    score.raw = CentredRmsError(GantryPosesAt(gantry, t, GantryColumns::kEncoder), truth);
    score.commanded = CentredRmsError(GantryPosesAt(gantry, t, GantryColumns::kCommanded), truth);
    score.mapped = CentredRmsError(mapped, truth);
    return score;
}

std::string ScoreTable(const std::string& title, const FlightScore& score) {
    std::string table = title + "\n";
    char line[160];
    std::snprintf(line, sizeof line, "  %-14s %8s %8s %11s %12s\n", "centred RMS", "y (mm)",
                  "z (mm)", "roll (mrad)", "pitch (mrad)");
    table += line;
    const auto row = [&](const char* name, const CentredRms& r) {
        std::snprintf(line, sizeof line, "  %-14s %8.1f %8.1f %11.2f %12.2f\n", name,
                      1e3 * r[Axis::kY], 1e3 * r[Axis::kZ], 1e3 * r[Axis::kRoll],
                      1e3 * r[Axis::kPitch]);
        table += line;
    };
    row("raw encoders", score.raw);
    row("commanded", score.commanded);
    row("mapped", score.mapped);
    return table;
}

}  // namespace sistr::testing
