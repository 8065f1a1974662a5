// Agreement with recordings written by an independent implementation of the recording format
// (../shared/examples/independent; conformance tests, skipped where ../shared is absent): the
// same nominal model, so the prediction from the encoder
// pose must match the recorded scans within the range noise and the encoders' 1 mm / 1 mrad.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "shared_material.hpp"
#include "sistr/recording/csv_fields.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scene.hpp"
#include "sistr/sensor/measurement_model.hpp"

namespace sistr::sensor {
namespace {

namespace fs = std::filesystem;

struct Scan {
    double t_s = 0.0;
    std::vector<std::uint16_t> ranges;
};

// scans.csv (spec section 3): header t,r0..r{N-1}, then t and N integer ranges per row.
std::vector<Scan> ReadScans(const fs::path& file, int beams) {
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) throw std::runtime_error(file.string() + ": empty");
    EXPECT_EQ(recording::SplitCsvLine(line).size(), static_cast<std::size_t>(beams + 1));
    std::vector<Scan> scans;
    std::size_t line_no = 1;
    while (std::getline(in, line)) {
        ++line_no;
        const auto fields = recording::SplitCsvLine(line);
        if (fields.size() != static_cast<std::size_t>(beams + 1)) {
            throw std::runtime_error(file.string() + " line " + std::to_string(line_no));
        }
        Scan scan{recording::ParseFiniteNumber(fields[0], file.string(), line_no, "t"), {}};
        for (std::size_t i = 1; i < fields.size(); ++i) {
            scan.ranges.push_back(static_cast<std::uint16_t>(
                recording::ParseFiniteNumber(fields[i], file.string(), line_no, "r")));
        }
        scans.push_back(std::move(scan));
    }
    return scans;
}

// Spec section 2: the encoder pose linearly interpolated at the scan's time.
Pose EncoderPoseAt(const std::vector<GantrySample>& samples, double t_s) {
    const auto after = std::lower_bound(samples.begin(), samples.end(), t_s,
                                        [](const GantrySample& s, double t) { return s.t < t; });
    if (after == samples.begin()) return samples.front().encoder;
    if (after == samples.end()) return samples.back().encoder;
    const GantrySample& a = *(after - 1);
    return Interpolate(a.encoder, after->encoder, (t_s - a.t) / (after->t - a.t));
}

struct Recording {
    recording::RecordingMetadata metadata;
    recording::Scene scene;
    std::vector<GantrySample> gantry;
    std::vector<Scan> scans;
};

Recording ReadIndependent(const std::string& name) {
    const fs::path dir = sistr::testing::SharedPath("examples/independent/" + name);
    Recording r;
    r.metadata = recording::ReadRecordingMetadata(dir);
    r.scene = recording::ReadScene(dir / r.metadata.scene_path);
    r.gantry = recording::ReadGantryCsv(dir / "gantry.csv");
    r.scans = ReadScans(dir / "scans.csv", r.metadata.sensor.BeamCount());
    return r;
}

double Median(std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
}

TEST(MeasurementModelIndependent, NullBoxesRecordingAgreesBeamByBeamWithinTheNoise) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-boxes-x");
    const Recording rec = ReadIndependent("null-boxes-x");
    const MeasurementModel model(rec.scene, rec.metadata.sensor, nullptr,
                                 {.range_noise_sd_m = 0.0});
    const std::size_t beams = static_cast<std::size_t>(model.BeamCount());
    std::mt19937_64 rng(1);
    std::vector<std::uint16_t> predicted(beams);
    std::vector<double> abs_residual_m;
    std::vector<std::vector<double>> per_beam(beams);
    double residual_sum_m = 0.0;
    std::size_t return_mismatches = 0;
    for (const Scan& scan : rec.scans) {
        model.SimulateScan(EncoderPoseAt(rec.gantry, scan.t_s), scan.t_s, rng, predicted);
        for (std::size_t i = 0; i < beams; ++i) {
            const bool recorded = scan.ranges[i] != 0;
            if (recorded != (predicted[i] != 0)) ++return_mismatches;
            if (!recorded || predicted[i] == 0) continue;
            const double residual_m = (scan.ranges[i] - predicted[i]) * 0.001;
            residual_sum_m += residual_m;
            abs_residual_m.push_back(std::fabs(residual_m));
            per_beam[i].push_back(std::fabs(residual_m));
        }
    }
    ASSERT_GT(abs_residual_m.size(), rec.scans.size() * 200);  // most beams see the floor or boxes
    double worst_beam_median_m = 0.0;
    for (const auto& b : per_beam) {
        if (b.size() >= 20) worst_beam_median_m = std::max(worst_beam_median_m, Median(b));
    }
    const double median_m = Median(abs_residual_m);
    const double bias_m = residual_sum_m / static_cast<double>(abs_residual_m.size());
    const double mismatch =
        static_cast<double>(return_mismatches) / static_cast<double>(rec.scans.size() * beams);
    std::cout << "null-boxes-x: " << rec.scans.size() << " scans, " << abs_residual_m.size()
              << " returns; median |residual| " << median_m * 1000 << " mm, worst per-beam median "
              << worst_beam_median_m * 1000 << " mm, mean residual " << bias_m * 1000
              << " mm, return/no-return disagreement " << mismatch * 100 << " %\n";
    // Noise alone: median |N(0, 11.1 mm)| = 7.5 mm; the encoder noise adds a little.
    EXPECT_LT(median_m, 0.03);
    EXPECT_LT(worst_beam_median_m, 0.03);
    EXPECT_LT(mismatch, 0.01);
    EXPECT_LT(std::fabs(bias_m), 0.002);
}

TEST(MeasurementModelIndependent, CharacterisationBoardReadsThreeMetresWithTheSeedPapersSpread) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-characterisation-3m");
    const Recording rec = ReadIndependent("null-characterisation-3m");
    const MeasurementModel model(rec.scene, rec.metadata.sensor);
    const MeasurementModel noiseless(rec.scene, rec.metadata.sensor, nullptr,
                                     {.range_noise_sd_m = 0.0});
    std::mt19937_64 rng(5);
    std::vector<std::uint16_t> simulated(static_cast<std::size_t>(model.BeamCount()));
    std::vector<std::uint16_t> truth(simulated.size());
    double rec_sum = 0, rec_sum2 = 0, sim_sum = 0, sim_sum2 = 0, res_sum = 0;
    int n = 0;
    for (const Scan& scan : rec.scans) {
        const Pose pose = EncoderPoseAt(rec.gantry, scan.t_s);
        model.SimulateScan(pose, scan.t_s, rng, simulated);
        noiseless.SimulateScan(pose, scan.t_s, rng, truth);
        for (std::size_t i = 178; i <= 182; ++i) {  // within 1 deg of the middle beam
            ASSERT_NE(scan.ranges[i], 0);
            const double r = scan.ranges[i] * 0.001;
            const double s = simulated[i] * 0.001;
            rec_sum += r;
            rec_sum2 += r * r;
            sim_sum += s;
            sim_sum2 += s * s;
            res_sum += r - truth[i] * 0.001;
            ++n;
        }
    }
    const double rec_mean = rec_sum / n;
    const double sim_mean = sim_sum / n;
    const double rec_sd = std::sqrt(rec_sum2 / n - rec_mean * rec_mean);
    const double sim_sd = std::sqrt(sim_sum2 / n - sim_mean * sim_mean);
    std::cout << "null-characterisation-3m: " << n << " returns; recorded mean " << rec_mean
              << " m sd " << rec_sd * 100 << " cm; simulated mean " << sim_mean << " m sd "
              << sim_sd * 100 << " cm; mean residual against the noiseless prediction "
              << res_sum / n * 1000 << " mm\n";
    // 5 beams x 500 scans; the beams of one scan share the encoder error, so allow 5 SE.
    const double se = 0.0111 / std::sqrt(n / 5.0);
    EXPECT_NEAR(rec_mean, 3.0, 5.0 * se);
    EXPECT_NEAR(sim_mean, 3.0, 5.0 * se);
    EXPECT_NEAR(res_sum / n, 0.0, 5.0 * se);
    EXPECT_NEAR(rec_sd, 0.0111, 0.0012);
    EXPECT_NEAR(sim_sd, 0.0111, 0.0012);
}

}  // namespace
}  // namespace sistr::sensor
