#include "sistr/mapping/mapping_recording.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "sistr/core/error.hpp"

namespace sistr::mapping {
namespace {

std::vector<double> UnwrappedYaw(const std::vector<GantrySample>& gantry) {
    std::vector<double> yaw(gantry.size());
    for (std::size_t k = 0; k < gantry.size(); ++k) {
        yaw[k] = gantry[k].encoder.values[5];
        if (k == 0) continue;
        double step = yaw[k] - yaw[k - 1];
        step -= 2.0 * std::numbers::pi * std::round(step / (2.0 * std::numbers::pi));
        yaw[k] = yaw[k - 1] + step;
    }
    return yaw;
}

bool Level(const Pose& pose) {
    return std::abs(pose.values[3]) < 1e-9 && std::abs(pose.values[4]) < 1e-9;
}

}  // namespace

std::vector<Pose> EncoderPosesAt(const std::vector<GantrySample>& gantry,
                                 const std::vector<double>& t) {
    if (gantry.empty()) throw Error("mapping: gantry.csv has no samples");
    const std::vector<double> yaw = UnwrappedYaw(gantry);
    std::vector<Pose> poses(t.size());
    std::size_t k = 0;
    for (std::size_t s = 0; s < t.size(); ++s) {
        while (k + 1 < gantry.size() && gantry[k + 1].t < t[s]) ++k;
        const std::size_t j = std::min(k + 1, gantry.size() - 1);
        Pose a = gantry[k].encoder, b = gantry[j].encoder;
        a.values[5] = yaw[k];
        b.values[5] = yaw[j];
        const double span = gantry[j].t - gantry[k].t;
        const double u = span > 0.0 ? std::clamp((t[s] - gantry[k].t) / span, 0.0, 1.0) : 0.0;
        poses[s] = Interpolate(a, b, u);
    }
    return poses;
}

RecordingMappingInput MappingInputFromRecording(const recording::Recording& recording) {
    if (!recording.has_scans || recording.scans.Scans() == 0) {
        throw Error(recording.dir.string() + ": no scans.csv rows: nothing to map");
    }
    const recording::SensorInfo& sensor = recording.metadata.sensor;
    const recording::ScanTable& scans = recording.scans;
    RecordingMappingInput out;
    out.input.t = scans.t;
    out.input.mount = sensor.mount;
    out.input.measured = EncoderPosesAt(recording.gantry, scans.t);

    std::vector<Eigen::Vector2d> directions(static_cast<std::size_t>(scans.beams));
    for (int b = 0; b < scans.beams; ++b) directions[b] = sensor.BeamDirection(b).head<2>();
    const double metres_per_unit = recording::MetresPerUnit(sensor.units);
    out.input.points_s.resize(scans.Scans());
    for (std::size_t s = 0; s < scans.Scans(); ++s) {
        const auto row = scans.Row(s);
        auto& points = out.input.points_s[s];
        points.reserve(row.size());
        for (int b = 0; b < scans.beams; ++b) {
            if (row[b] > 0) points.push_back(directions[b] * (row[b] * metres_per_unit));
        }
    }

    // Scans the encoders do not bracket, or bracket across a gap, have a held or long-interpolated
    // pose measurement.
    const auto& gantry = recording.gantry;
    std::size_t outside = 0, in_gap = 0;
    double widest_gap = 0.0;
    std::size_t k = 0;
    for (double t : scans.t) {
        if (t < gantry.front().t || t > gantry.back().t) {
            ++outside;
            continue;
        }
        while (k + 1 < gantry.size() && gantry[k + 1].t < t) ++k;
        const double span = gantry[std::min(k + 1, gantry.size() - 1)].t - gantry[k].t;
        if (span > 1.0) {
            ++in_gap;
            widest_gap = std::max(widest_gap, span);
        }
    }
    char text[256];
    if (outside > 0) {
        std::snprintf(text, sizeof text,
                      "%zu scans lie outside gantry.csv's time span (%.3f-%.3f s): their pose "
                      "measurement is held at the nearest sample",
                      outside, gantry.front().t, gantry.back().t);
        out.warnings.push_back(text);
    }
    if (in_gap > 0) {
        std::snprintf(text, sizeof text,
                      "%zu scans fall in gaps of gantry.csv longer than 1 s (widest %.3f s): their "
                      "pose measurement is interpolated across the gap",
                      in_gap, widest_gap);
        out.warnings.push_back(text);
    }

    const bool level_mount = Level(sensor.mount);
    const bool level_carriage =
        std::all_of(gantry.begin(), gantry.end(), [&](const GantrySample& g) {
            return Level(g.encoder) &&
                   std::abs(g.encoder.values[2] - gantry.front().encoder.values[2]) < 1e-9;
        });
    out.dof = level_mount && level_carriage ? MappingDof::kPlanar : MappingDof::kSixDof;
    return out;
}

void AddPositionNoise(std::vector<GantrySample>& gantry, double sigma_m, double tau_s,
                      std::uint64_t seed) {
    if (!(sigma_m >= 0.0) || !(tau_s >= 0.0)) {
        throw Error("pose noise: sigma " + std::to_string(sigma_m) + " m and tau " +
                    std::to_string(tau_s) + " s must be >= 0");
    }
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    double noise[3] = {0.0, 0.0, 0.0};
    for (std::size_t k = 0; k < gantry.size(); ++k) {
        // Stationary Gauss-Markov: n_k = phi n_{k-1} + sqrt(1 - phi^2) sigma w_k.
        const double phi =
            (k == 0 || tau_s == 0.0) ? 0.0 : std::exp(-(gantry[k].t - gantry[k - 1].t) / tau_s);
        for (int axis = 0; axis < 3; ++axis) {
            noise[axis] = phi * noise[axis] + std::sqrt(1.0 - phi * phi) * sigma_m * normal(rng);
            gantry[k].encoder.values[axis] += noise[axis];
        }
    }
}

}  // namespace sistr::mapping
