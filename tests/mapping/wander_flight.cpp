#include "wander_flight.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

#include "sistr/core/gantry_sample.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/sensor/measurement_model.hpp"

namespace sistr::testing {
namespace {

// The enclosure (recording format, section 1: 19 x 18 ft), the rig's 100 Hz loop
// (rig_sweep.yaml) and the LMS200's 75 Hz scans.
constexpr double kRoomX = 5.79, kRoomY = 5.49;
constexpr double kGantryRateHz = 100.0;
constexpr double kScanRateHz = 75.0;
constexpr double kHeightM = 2.1;
constexpr double kAccelerationMps2 = 0.5;  // along the path, as rig_sweep.yaml
constexpr double kScanMarginS = 0.2;       // scans start and end this far inside gantry.csv

// Portable draws (the standard's distributions differ between libraries): 53-bit uniforms and
// Box-Muller normals from mt19937_64, one generator per purpose.
class Draw {
  public:
    Draw(std::uint64_t seed, std::uint64_t stream) : rng_(seed * 0x9E3779B97F4A7C15ull + stream) {}
    double Uniform(double lo, double hi) {
        return lo + (hi - lo) * static_cast<double>(rng_() >> 11) * 0x1.0p-53;
    }
    double LogUniform(double lo, double hi) {
        return std::exp(Uniform(std::log(lo), std::log(hi)));
    }
    double Normal() {
        const double u = 1.0 - Uniform(0.0, 1.0);  // (0, 1]
        return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * Uniform(0, 1));
    }
    std::mt19937_64& Engine() { return rng_; }

  private:
    std::mt19937_64 rng_;
};

enum Stream : std::uint64_t { kPath = 1, kWander, kDeviation, kJitter, kRanges, kLayout };

// Straight moves of the carriage's position with the rig planner's trapezoidal speed profile,
// and holds; attitude level, yaw 0 (the LMS200's scan plane stays the y-z plane).
class PlannedPath {
  public:
    explicit PlannedPath(const Eigen::Vector3d& start) : end_(start) {}

    void MoveTo(const Eigen::Vector3d& to, double speed_mps) {
        Leg leg{Duration(), 0.0, end_, to, (to - end_).norm(), speed_mps, 0.0};
        // The two ramps cover speed^2 / acceleration; a shorter move never reaches the speed.
        if (leg.length_m < speed_mps * speed_mps / kAccelerationMps2) {
            leg.speed_mps = std::sqrt(leg.length_m * kAccelerationMps2);
        }
        leg.ramp_s = leg.speed_mps / kAccelerationMps2;
        if (leg.length_m > 0.0) {
            const double cruise_m = leg.length_m - leg.speed_mps * leg.ramp_s;
            leg.duration_s = 2.0 * leg.ramp_s + cruise_m / leg.speed_mps;
        }
        legs_.push_back(leg);
        end_ = to;
    }
    void Hold(double s) { legs_.push_back({Duration(), s, end_, end_, 0.0, 0.0, 0.0}); }

    Eigen::Vector3d At(double t) const {
        for (const Leg& leg : legs_) {
            if (t > leg.t0_s + leg.duration_s) continue;
            if (leg.length_m == 0.0) return leg.from;
            const double tau = std::max(0.0, t - leg.t0_s);
            const double a = kAccelerationMps2;
            double s = 0.0;
            if (tau < leg.ramp_s) {
                s = 0.5 * a * tau * tau;
            } else if (tau < leg.duration_s - leg.ramp_s) {
                s = 0.5 * a * leg.ramp_s * leg.ramp_s + leg.speed_mps * (tau - leg.ramp_s);
            } else {
                const double left = leg.duration_s - tau;
                s = leg.length_m - 0.5 * a * left * left;
            }
            return leg.from + (leg.to - leg.from) * (s / leg.length_m);
        }
        return end_;
    }
    double Duration() const {
        return legs_.empty() ? 0.0 : legs_.back().t0_s + legs_.back().duration_s;
    }
    const Eigen::Vector3d& End() const { return end_; }

  private:
    struct Leg {
        double t0_s, duration_s;
        Eigen::Vector3d from, to;
        double length_m, speed_mps, ramp_s;
    };
    std::vector<Leg> legs_;
    Eigen::Vector3d end_;
};

// Passes along x (the scan line sweeps the floor) on two lines of y, and along y (the scan line
// slides along itself) on two lines of x, in the order that keeps the transits short; each line
// is flown again every fourth pass, a minute or more later.
PlannedPath PlanFlight(Draw& draw, double min_duration_s, int& along_x, int& along_y) {
    const double y_lines[2] = {draw.Uniform(1.0, 1.8), draw.Uniform(3.4, 4.4)};
    const double x_lines[2] = {draw.Uniform(1.2, 2.2), draw.Uniform(3.4, 4.4)};
    PlannedPath path({0.6, y_lines[0], kHeightM});
    path.Hold(1.0);
    along_x = along_y = 0;
    for (int pass = 0; path.Duration() < min_duration_s || pass < 5; ++pass) {
        Eigen::Vector3d a, b;
        switch (pass % 4) {  // x at y_lines[0], y at x_lines[1], x at y_lines[1], y at x_lines[0]
            case 0:
            case 2:
                a = {0.6, y_lines[pass % 4 / 2], kHeightM};
                b = {5.2, y_lines[pass % 4 / 2], kHeightM};
                ++along_x;
                break;
            default:
                a = {x_lines[pass % 4 == 1 ? 1 : 0], 0.6, kHeightM};
                b = {x_lines[pass % 4 == 1 ? 1 : 0], 4.9, kHeightM};
                ++along_y;
        }
        if ((b - path.End()).norm() < (a - path.End()).norm()) std::swap(a, b);
        if ((a - path.End()).norm() > 1e-9) {
            path.MoveTo(a, 0.4);
            path.Hold(0.5);
        }
        path.MoveTo(b, draw.Uniform(0.3, 0.4));
        path.Hold(0.5);
    }
    return path;
}

// 3-4 (wander) or 3 (deviation) sinusoids with periods log-uniform in [shortest, longest] and
// random phases, scaled so that their centred RMS over the samples is `rms`.
AxisSignal SlowSignal(Draw& draw, int terms, double shortest_s, double longest_s, double rms,
                      const std::vector<double>& t) {
    AxisSignal signal;
    for (int k = 0; k < terms; ++k) {
        signal.terms.push_back({draw.Uniform(0.5, 1.5), draw.LogUniform(shortest_s, longest_s),
                                draw.Uniform(0.0, 2.0 * std::numbers::pi)});
    }
    double sum = 0.0, sq = 0.0;
    for (double ti : t) {
        const double v = signal.At(ti);
        sum += v;
        sq += v * v;
    }
    const double n = static_cast<double>(t.size());
    const double centred = std::sqrt(std::max(sq / n - (sum / n) * (sum / n), 1e-30));
    for (Sinusoid& term : signal.terms) term.amplitude *= rms / centred;
    return signal;
}

Pose Offset(const Pose& pose, const std::array<AxisSignal, kAxisCount>& signal, double t,
            double sign) {
    Pose out = pose;
    for (int k = 0; k < kAxisCount; ++k) out.values[k] += sign * signal[k].At(t);
    return out;
}

}  // namespace

double AxisSignal::At(double t_s) const {
    double v = 0.0;
    for (const Sinusoid& s : terms) {
        v += s.amplitude * std::sin(2.0 * std::numbers::pi * t_s / s.period_s + s.phase_rad);
    }
    return v;
}

std::vector<NamedFlight> TuningFlights() {
    return {{"Seed1BoxesLayout1WithScene", {1, FlightFloor::kBoxes, 1, 75.0, true}},
            {"Seed2OpenFloorNoScene", {2, FlightFloor::kOpen, 1, 75.0, false}}};
}

std::vector<NamedFlight> HeldOutFlights() {
    return {{"Seed11BoxesLayout2NoScene", {11, FlightFloor::kBoxes, 2, 100.0, false}},
            {"Seed12OpenFloorWithScene", {12, FlightFloor::kOpen, 1, 100.0, true}}};
}

recording::Scene FlightScene(FlightFloor floor, std::uint64_t layout_seed) {
    recording::Scene scene;
    const auto wall = [&](Eigen::Vector3d lo, Eigen::Vector3d hi) {
        scene.boxes.push_back({lo, hi, "concrete"});
    };
    wall({-0.1, 0.0, 0.0}, {0.0, kRoomY, 6.1});
    wall({kRoomX, 0.0, 0.0}, {kRoomX + 0.1, kRoomY, 6.1});
    wall({-0.1, -0.1, 0.0}, {kRoomX + 0.1, 0.0, 6.1});
    wall({-0.1, kRoomY, 0.0}, {kRoomX + 0.1, kRoomY + 0.1, 6.1});
    if (floor == FlightFloor::kOpen) return scene;
    Draw draw(layout_seed, kLayout);
    if (floor == FlightFloor::kPad) {
        // A ring of boxes along the pad's four sides, 3 cm off its edges and a few cm apart, so
        // that the clear area is the pad itself; beyond the ring, clutter on a 0.7 m lattice.
        const double half = 0.5 * kPadSideM, gap = 0.03, ring = 0.45;
        const double px0 = kPadCentreX - half - gap, px1 = kPadCentreX + half + gap;
        const double py0 = kPadCentreY - half - gap, py1 = kPadCentreY + half + gap;
        const auto row = [&](bool along_x, double fixed_lo, double fixed_hi, double from,
                             double to) {
            for (double at = from; at < to - 0.1;) {
                const double length = std::min(draw.Uniform(0.3, 0.5), to - at);
                const double height = draw.Uniform(0.15, 0.5);
                if (along_x) {
                    scene.boxes.push_back(
                        {{at, fixed_lo, 0.0}, {at + length, fixed_hi, height}, "plywood"});
                } else {
                    scene.boxes.push_back(
                        {{fixed_lo, at, 0.0}, {fixed_hi, at + length, height}, "plywood"});
                }
                at += length + draw.Uniform(0.02, 0.06);
            }
        };
        row(true, py0 - ring, py0, px0 - ring, px1 + ring);  // below the pad, corners included
        row(true, py1, py1 + ring, px0 - ring, px1 + ring);  // above
        row(false, px0 - ring, px0, py0, py1);               // left
        row(false, px1, px1 + ring, py0, py1);               // right
        for (double x = kPadCentreX - 2.1; x <= kPadCentreX + 2.11; x += 0.7) {
            for (double y = kPadCentreY - 2.1; y <= kPadCentreY + 2.11; y += 0.7) {
                const Eigen::Vector3d size(draw.Uniform(0.2, 0.5), draw.Uniform(0.2, 0.5),
                                           draw.Uniform(0.15, 0.5));
                const Eigen::Vector3d lo(x + draw.Uniform(-0.1, 0.1), y + draw.Uniform(-0.1, 0.1),
                                         0.0);
                const Eigen::Vector3d hi = lo + size;
                const bool clear_of_ring = lo.x() > px1 + ring + 0.05 ||
                                           hi.x() < px0 - ring - 0.05 ||
                                           lo.y() > py1 + ring + 0.05 || hi.y() < py0 - ring - 0.05;
                const bool in_room =
                    lo.x() > 0.2 && lo.y() > 0.2 && hi.x() < kRoomX - 0.2 && hi.y() < kRoomY - 0.2;
                if (clear_of_ring && in_room) scene.boxes.push_back({lo, hi, "plywood"});
            }
        }
        return scene;
    }
    const char* materials[] = {"plywood", "brick", "cinder_block", "concrete"};
    const int count = 6 + static_cast<int>(draw.Uniform(0.0, 3.0));
    const std::size_t walls = scene.boxes.size();
    for (int tries = 0; tries < 2000 && scene.boxes.size() < walls + count; ++tries) {
        const Eigen::Vector3d size(draw.Uniform(0.3, 1.2), draw.Uniform(0.3, 1.2),
                                   draw.Uniform(0.1, 1.0));
        const Eigen::Vector3d lo(draw.Uniform(0.3, kRoomX - 0.3 - size.x()),
                                 draw.Uniform(0.3, kRoomY - 0.3 - size.y()), 0.0);
        const Eigen::Vector3d hi = lo + size;
        const bool apart = std::all_of(
            scene.boxes.begin() + walls, scene.boxes.end(), [&](const recording::SceneBox& other) {
                return lo.x() > other.max.x() + 0.2 || hi.x() < other.min.x() - 0.2 ||
                       lo.y() > other.max.y() + 0.2 || hi.y() < other.min.y() - 0.2;
            });
        if (apart) {
            scene.boxes.push_back({lo, hi, materials[scene.boxes.size() % 4]});
        }
    }
    return scene;
}

WanderFlight GenerateWanderFlight(const WanderFlightSpec& spec, const std::filesystem::path& out) {
    WanderFlight flight;
    Draw path_draw(spec.seed, kPath);
    const PlannedPath path =
        PlanFlight(path_draw, spec.min_duration_s, flight.passes_along_x, flight.passes_along_y);
    std::vector<double> gantry_t;
    for (int i = 0; i / kGantryRateHz <= path.Duration(); ++i)
        gantry_t.push_back(i / kGantryRateHz);
    flight.duration_s = gantry_t.back();

    // Target centred RMS per axis (x, y, z, roll, pitch, yaw).
    Draw wander_draw(spec.seed, kWander), deviation_draw(spec.seed, kDeviation);
    const double wander_lo[kAxisCount] = {0.002, 0.022, 0.022, 0.0085, 0.0085, 0.001};
    const double wander_hi[kAxisCount] = {0.005, 0.038, 0.038, 0.0125, 0.0125, 0.003};
    const double deviation_lo[kAxisCount] = {0.011, 0.011, 0.011, 0.001, 0.001, 0.001};
    const double deviation_hi[kAxisCount] = {0.019, 0.019, 0.019, 0.003, 0.003, 0.003};
    for (int k = 0; k < kAxisCount; ++k) {
        const int terms = wander_draw.Uniform(0.0, 1.0) < 0.5 ? 3 : 4;
        const double rms = wander_draw.Uniform(wander_lo[k], wander_hi[k]);
        flight.wander[k] = SlowSignal(wander_draw, terms, 5.0, 60.0, rms, gantry_t);
        const double dev_rms = deviation_draw.Uniform(deviation_lo[k], deviation_hi[k]);
        flight.deviation[k] = SlowSignal(deviation_draw, 3, 2.0, 20.0, dev_rms, gantry_t);
    }
    const auto planned = [&](double t) {
        const Eigen::Vector3d p = path.At(t);
        return Pose::FromXyzRpy(p.x(), p.y(), p.z(), 0.0, 0.0, 0.0);
    };
    const auto truth = [&](double t) { return Offset(planned(t), flight.deviation, t, -1.0); };

    flight.recording_dir = out / "recording";
    flight.truth_poses = out / "truth_poses.csv";
    std::filesystem::create_directories(flight.recording_dir);
    const recording::Scene scene = FlightScene(spec.floor, spec.layout_seed);
    recording::RecordingMetadata metadata;
    metadata.name = std::string("wander-") +
                    (spec.floor == FlightFloor::kBoxes ? "boxes"
                     : spec.floor == FlightFloor::kPad ? "pad"
                                                       : "open") +
                    "-seed" + std::to_string(spec.seed);
    metadata.notes =
        "simulated rig flight with slowly wandering encoders (tests/mapping/wander_flight.hpp), "
        "seed " +
        std::to_string(spec.seed);
    if (spec.scene_in_recording) {
        metadata.scene_path = "scene.json";
        recording::WriteScene(flight.recording_dir / metadata.scene_path, scene);
    }
    recording::WriteRecordingMetadata(flight.recording_dir, metadata);

    Draw jitter(spec.seed, kJitter);
    recording::GantryCsvWriter gantry(flight.recording_dir / "gantry.csv");
    for (double t : gantry_t) {
        Pose encoder = Offset(truth(t), flight.wander, t, 1.0);
        for (int k = 0; k < kAxisCount; ++k) {
            encoder.values[k] += (k < 3 ? 0.0005 : 0.0003) * jitter.Normal();
        }
        gantry.Append({t, planned(t), encoder});
    }
    gantry.Flush();
    flight.gantry_samples = gantry.Rows();

    const sensor::MeasurementModel model(scene, metadata.sensor);
    Draw range_draw(spec.seed, kRanges);
    recording::ScansCsvWriter scans(flight.recording_dir / "scans.csv", model.BeamCount());
    std::vector<std::uint16_t> ranges(static_cast<std::size_t>(model.BeamCount()));
    std::vector<double> scan_t;
    std::vector<Pose> scan_truth;
    for (int k = 0; kScanMarginS + k / kScanRateHz <= gantry_t.back() - kScanMarginS; ++k) {
        const double t = kScanMarginS + k / kScanRateHz;
        scan_t.push_back(t);
        scan_truth.push_back(truth(t));
        model.SimulateScan(scan_truth.back(), t, range_draw.Engine(), ranges);
        scans.Append(t, std::span<const std::uint16_t>(ranges));
    }
    scans.Flush();
    flight.scans = scans.Rows();
    mapping::WritePosesCsv(flight.truth_poses, scan_t, scan_truth);
    return flight;
}

}  // namespace sistr::testing
