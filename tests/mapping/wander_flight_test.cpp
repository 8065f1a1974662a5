// The wandering-encoder flights (wander_flight.hpp) have the properties issue 21 asks of its
// proof material, measured from the files they write: wander and command deviation of the
// stated size per axis, 75 Hz scans over 60-180 s, passes that cross and revisit, ranges cast
// from the truth, a recording the project's reader takes whole, the truth outside it; and the
// score (wander_score.hpp) against formulas of its own.
#include "wander_flight.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "file_text.hpp"
#include "sistr/core/error.hpp"
#include "sistr/mapping/mapping_outputs.hpp"
#include "sistr/recording/recording.hpp"
#include "temp_dir.hpp"
#include "wander_score.hpp"

namespace sistr::testing {
namespace {

std::vector<NamedFlight> AllFlights() {
    std::vector<NamedFlight> all = TuningFlights();
    for (const NamedFlight& f : HeldOutFlights()) all.push_back(f);
    return all;
}

class WanderFlightProperties : public ::testing::TestWithParam<NamedFlight> {};

INSTANTIATE_TEST_SUITE_P(Flights, WanderFlightProperties, ::testing::ValuesIn(AllFlights()),
                         [](const auto& info) { return std::string(info.param.name); });

TEST_P(WanderFlightProperties, HasTheWanderDeviationScansAndPassesItPromises) {
    const WanderFlightSpec& spec = GetParam().spec;
    const TempDir dir(std::string("wander-") + GetParam().name);
    const WanderFlight flight = GenerateWanderFlight(spec, dir / "flight");
    EXPECT_EQ(flight.truth_poses.parent_path(), flight.recording_dir.parent_path());

    const recording::Recording rec =
        recording::ReadRecording(flight.recording_dir, {.need_scans = true});
    EXPECT_EQ(rec.scene.has_value(), spec.scene_in_recording);
    EXPECT_EQ(std::filesystem::exists(flight.recording_dir / "scene.json"),
              spec.scene_in_recording);
    EXPECT_EQ(rec.metadata.sensor.BeamCount(), 361);
    EXPECT_DOUBLE_EQ(rec.metadata.sensor.mount.values[4], std::numbers::pi / 2);

    std::vector<double> t;
    std::vector<Pose> truth;
    mapping::ReadPosesCsv(flight.truth_poses, t, truth);
    ASSERT_EQ(t, rec.scans.t);
    const double span_s = rec.gantry.back().t - rec.gantry.front().t;
    EXPECT_GE(span_s, 60.0);
    EXPECT_LE(span_s, 180.0);
    // 75 Hz from 0.2 s after gantry.csv's first sample (t = 0) to 0.2 s before its last.
    for (std::size_t s = 0; s < t.size(); ++s) {
        ASSERT_NEAR(t[s], 0.2 + static_cast<double>(s) / 75.0, 1e-9) << s;
    }
    EXPECT_GT(t.back(), rec.gantry.back().t - 0.2 - 1.0 / 75.0);
    EXPECT_LE(t.back(), rec.gantry.back().t - 0.2 + 1e-9);
    for (std::size_t k = 0; k < rec.gantry.size(); ++k) {  // the rig's 100 Hz loop
        ASSERT_NEAR(rec.gantry[k].t, static_cast<double>(k) / 100.0, 1e-9) << k;
    }

    const CentredRms wander =
        CentredRmsError(GantryPosesAt(rec.gantry, t, GantryColumns::kEncoder), truth);
    for (Axis axis : {Axis::kY, Axis::kZ}) {
        EXPECT_GE(wander[axis], 0.020) << AxisName(axis);
        EXPECT_LE(wander[axis], 0.040) << AxisName(axis);
    }
    for (Axis axis : {Axis::kRoll, Axis::kPitch}) {
        EXPECT_GE(wander[axis], 0.008) << AxisName(axis);
        EXPECT_LE(wander[axis], 0.013) << AxisName(axis);
    }
    EXPECT_LE(wander[Axis::kX], 0.006);  // a few mm and mrad: a scan line does not see them
    EXPECT_LE(wander[Axis::kYaw], 0.004);
    const CentredRms deviation =
        CentredRmsError(GantryPosesAt(rec.gantry, t, GantryColumns::kCommanded), truth);
    for (Axis axis : {Axis::kX, Axis::kY, Axis::kZ}) {
        EXPECT_GE(deviation[axis], 0.010) << AxisName(axis);
        EXPECT_LE(deviation[axis], 0.020) << AxisName(axis);
    }

    // Passes along x and along y (2.5 m within 10 s, the other axis within 10 cm), and ground
    // flown over again a minute or more later: some scan more than 45 s after another within
    // 5 cm of it (x and y).
    bool along_x = false, along_y = false;
    for (std::size_t a = 0; a + 750 < truth.size(); a += 15) {
        const double dx = std::abs(truth[a + 750].values[0] - truth[a].values[0]);
        const double dy = std::abs(truth[a + 750].values[1] - truth[a].values[1]);
        along_x = along_x || (dx > 2.5 && dy < 0.1);
        along_y = along_y || (dy > 2.5 && dx < 0.1);
    }
    EXPECT_TRUE(along_x);
    EXPECT_TRUE(along_y);
    bool revisited = false;
    for (std::size_t a = 0; a < truth.size() && !revisited; a += 15) {
        for (std::size_t b = a; b < truth.size() && !revisited; b += 15) {
            revisited =
                t[b] - t[a] > 45.0 && std::hypot(truth[b].values[0] - truth[a].values[0],
                                                 truth[b].values[1] - truth[a].values[1]) < 0.05;
        }
    }
    EXPECT_TRUE(revisited);
}

// Over the open floor the middle beam looks straight down: its range is the true height over
// cos(roll) cos(pitch) (the third row of R's third column), plus the LMS200's 1.11 cm of noise.
// The encoders' height misses it by their wander.
TEST(WanderFlight, TheTruthDrivesTheScansNotTheEncoders) {
    const TempDir dir("wander-nadir");
    const WanderFlight flight =
        GenerateWanderFlight({.seed = 5, .floor = FlightFloor::kOpen}, dir / "flight");
    const recording::Recording rec =
        recording::ReadRecording(flight.recording_dir, {.need_scans = true});
    std::vector<double> t;
    std::vector<Pose> truth;
    mapping::ReadPosesCsv(flight.truth_poses, t, truth);
    const std::vector<Pose> encoder = GantryPosesAt(rec.gantry, t, GantryColumns::kEncoder);
    double sum_truth = 0.0, sq_truth = 0.0, sq_encoder = 0.0;
    for (std::size_t s = 0; s < t.size(); ++s) {
        const double r_m = 0.001 * rec.scans.Row(s)[180];
        const auto height = [](const Pose& p) {
            return p.values[2] / (std::cos(p.values[3]) * std::cos(p.values[4]));
        };
        sum_truth += r_m - height(truth[s]);
        sq_truth += std::pow(r_m - height(truth[s]), 2);
        sq_encoder += std::pow(r_m - height(encoder[s]), 2);
    }
    const double n = static_cast<double>(t.size());
    EXPECT_NEAR(sum_truth / n, 0.0, 0.001);
    EXPECT_NEAR(std::sqrt(sq_truth / n), 0.0111, 0.0015);
    EXPECT_GT(std::sqrt(sq_encoder / n), 0.022);
}

TEST(WanderFlight, TheSameSeedWritesTheSameFilesAndAnotherSeedOthers) {
    const TempDir dir("wander-seeds");
    const auto a = GenerateWanderFlight({.seed = 3}, dir / "a");
    const auto b = GenerateWanderFlight({.seed = 3}, dir / "b");
    const auto c = GenerateWanderFlight({.seed = 4}, dir / "c");
    for (const char* file : {"gantry.csv", "scans.csv", "recording.json", "scene.json"}) {
        EXPECT_EQ(FileText(a.recording_dir / file), FileText(b.recording_dir / file)) << file;
    }
    EXPECT_EQ(FileText(a.truth_poses), FileText(b.truth_poses));
    EXPECT_NE(FileText(a.recording_dir / "gantry.csv"), FileText(c.recording_dir / "gantry.csv"));
    EXPECT_NE(FileText(a.recording_dir / "scans.csv"), FileText(c.recording_dir / "scans.csv"));
    // The layout is its own seed's: the same boxes under another flight.
    EXPECT_EQ(FileText(a.recording_dir / "scene.json"), FileText(c.recording_dir / "scene.json"));
}

TEST(WanderFlight, LayoutsHoldSixToEightBoxesApartInsideTheEnclosure) {
    const recording::Scene open = FlightScene(FlightFloor::kOpen, 1);
    EXPECT_EQ(open.boxes.size(), 4u);  // the walls
    const recording::Scene one = FlightScene(FlightFloor::kBoxes, 1);
    const recording::Scene two = FlightScene(FlightFloor::kBoxes, 2);
    EXPECT_NE(recording::SceneToJson(one), recording::SceneToJson(two));
    for (const recording::Scene* scene : {&one, &two}) {
        const std::size_t boxes = scene->boxes.size() - 4;
        EXPECT_GE(boxes, 6u);
        EXPECT_LE(boxes, 8u);
        double lowest = 1e9, highest = 0.0;
        for (std::size_t i = 4; i < scene->boxes.size(); ++i) {
            const auto& box = scene->boxes[i];
            EXPECT_GE(box.min.x(), 0.3);
            EXPECT_LE(box.max.x(), 5.49);
            EXPECT_GE(box.min.y(), 0.3);
            EXPECT_LE(box.max.y(), 5.19);
            EXPECT_EQ(box.min.z(), 0.0);
            lowest = std::min(lowest, box.max.z());
            highest = std::max(highest, box.max.z());
            for (std::size_t j = 4; j < i; ++j) {
                const auto& other = scene->boxes[j];
                const double gap_x =
                    std::max(box.min.x() - other.max.x(), other.min.x() - box.max.x());
                const double gap_y =
                    std::max(box.min.y() - other.max.y(), other.min.y() - box.max.y());
                EXPECT_GE(std::max(gap_x, gap_y), 0.2) << i << " " << j;
            }
        }
        EXPECT_LT(lowest, highest - 0.2);  // different heights
    }
}

// error = c + A sin(2 pi t / P) over whole periods: centred RMS A / sqrt(2), whatever c.
TEST(WanderScore, TheCentredRmsOfAnOffsetSineIsItsAmplitudeOverRootTwo) {
    std::vector<Pose> truth, estimate;
    for (int s = 0; s < 1000; ++s) {
        const double phase = 2.0 * std::numbers::pi * s / 250.0;  // four periods
        truth.push_back(Pose::FromXyzRpy(s * 0.01, 1.0, 2.0, 0.0, 0.0, std::numbers::pi - 0.001));
        estimate.push_back(Pose::FromXyzRpy(s * 0.01, 1.5 + 0.03 * std::sin(phase), 2.0, 0.0,
                                            0.004 * std::cos(phase), -std::numbers::pi + 0.001));
    }
    const CentredRms rms = CentredRmsError(estimate, truth);
    EXPECT_NEAR(rms[Axis::kY], 0.03 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(rms[Axis::kPitch], 0.004 / std::sqrt(2.0), 1e-12);
    EXPECT_NEAR(rms[Axis::kX], 0.0, 1e-12);
    EXPECT_NEAR(rms[Axis::kYaw], 0.0, 1e-9);  // 0.002 across +-pi every time: a constant
    EXPECT_THROW(CentredRmsError(estimate, {}), Error);
}

TEST(WanderScore, GantryPosesAreInterpolatedLinearlyAndHeldOutsideTheSamples) {
    std::vector<GantrySample> gantry = {
        {0.0, Pose::FromXyzRpy(0, 0, 0, 0, 0, 0), Pose::FromXyzRpy(1, 2, 3, 0.1, 0, 3.1)},
        {0.1, Pose::FromXyzRpy(1, 0, 0, 0, 0, 0), Pose::FromXyzRpy(2, 2, 3, 0.3, 0, -3.1)}};
    const auto enc = GantryPosesAt(gantry, {-1.0, 0.025, 5.0}, GantryColumns::kEncoder);
    EXPECT_DOUBLE_EQ(enc[0].values[0], 1.0);
    EXPECT_NEAR(enc[1].values[0], 1.25, 1e-12);
    EXPECT_NEAR(enc[1].values[3], 0.15, 1e-12);
    // 3.1 -> -3.1 is a step of 2 pi - 6.2 through pi, not -6.2.
    EXPECT_NEAR(enc[1].values[5], 3.1 + 0.25 * (2.0 * std::numbers::pi - 6.2), 1e-12);
    EXPECT_DOUBLE_EQ(enc[2].values[0], 2.0);
    EXPECT_NEAR(GantryPosesAt(gantry, {0.05}, GantryColumns::kCommanded)[0].values[0], 0.5, 1e-12);
}

TEST(WanderScore, RefusesMappedPosesAtOtherTimesThanTheScans) {
    const TempDir dir("wander-score-times");
    const WanderFlight flight = GenerateWanderFlight(
        {.seed = 6, .floor = FlightFloor::kOpen, .min_duration_s = 1.0}, dir / "flight");
    std::vector<double> t;
    std::vector<Pose> truth;
    mapping::ReadPosesCsv(flight.truth_poses, t, truth);
    t.pop_back();
    truth.pop_back();
    mapping::WritePosesCsv(dir / "short.csv", t, truth);
    EXPECT_THROW(ScoreFlight(flight.recording_dir, flight.truth_poses, dir / "short.csv"), Error);
    // The truth scored as the map: no error left.
    const FlightScore self =
        ScoreFlight(flight.recording_dir, flight.truth_poses, flight.truth_poses);
    EXPECT_EQ(self.mapped[Axis::kZ], 0.0);
    EXPECT_GT(self.raw[Axis::kZ], 0.02);
}

}  // namespace
}  // namespace sistr::testing
