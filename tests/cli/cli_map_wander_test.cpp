// `sistr map` against slowly wandering encoders (issue 21, docs/mapping.md "Proof against
// wandering encoders"): simulated rig flights (tests/mapping/wander_flight.hpp) whose truth lies
// beside the recording, never in it, mapped with the command's defaults and scored against that
// truth. Goals, centred RMS over the scans: position (y, z) at most 0.4 x the raw encoders and
// 0.6 x the commanded path, roll and pitch at most 0.5 x the raw encoders (printed, met or not;
// the bounds held today are asserted). The tuning flights may be tuned on; the held-out ones
// (other seeds, another layout of boxes) never. And the tool reads
// enc_* only: altering every cmd_* and removing the scene leaves the poses bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <string_view>

#include "cli_support.hpp"
#include "file_text.hpp"
#include "sistr/landing/landing_zone_result.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/recording.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "temp_dir.hpp"
#include "wander_flight.hpp"
#include "wander_score.hpp"

namespace sistr::testing {
namespace {

class CliMapWander : public ::testing::TestWithParam<NamedFlight> {};

void ReportGoal(std::string_view axis, const char* goal, bool met) {
    std::cout << "  goal " << axis << " <= " << goal << ": " << (met ? "met" : "NOT MET") << "\n";
}

const auto kFlightName = [](const ::testing::TestParamInfo<NamedFlight>& info) {
    return std::string(info.param.name);
};
INSTANTIATE_TEST_SUITE_P(Tuning, CliMapWander, ::testing::ValuesIn(TuningFlights()), kFlightName);
INSTANTIATE_TEST_SUITE_P(HeldOut, CliMapWander, ::testing::ValuesIn(HeldOutFlights()), kFlightName);

TEST_P(CliMapWander, MapsNearerTheTruthThanTheEncodersAndTheCommandedPath) {
    const NamedFlight& named = GetParam();
    const TempDir dir(std::string("cli-map-wander-") + named.name);
    const WanderFlight flight = GenerateWanderFlight(named.spec, dir / "flight");
    const CommandResult map =
        RunSistr({"map", flight.recording_dir.string(), "--out", (dir / "map").string()});
    ASSERT_EQ(map.status, 0) << map.err;
    const FlightScore score =
        ScoreFlight(flight.recording_dir, flight.truth_poses, dir / "map" / "poses.csv");
    const std::string title =
        std::string(::testing::UnitTest::GetInstance()->current_test_info()->test_suite_name()) +
        "/" + named.name + ": " + std::to_string(score.scans) + " scans";
    std::cout << ScoreTable(title, score) << std::flush;

    // Issue 21's goals, printed met or not; asserted are the bounds the consistent map holds
    // on every flight today (docs/mapping.md has the table and says which goals are open):
    // position within 0.4 x raw (the goal) and 0.75 x the commanded path (the goal is 0.6; the
    // open floor of tuning seed 2 leaves y at 0.69: there only the walls see y, and a y error
    // that grows along x turns them with it, which no scan sees), roll within 0.5 x raw (the
    // goal), pitch no worse than 1.1 x raw. The consecutive-only mapper gives 0.94-1.03 x raw.
    for (Axis axis : {Axis::kY, Axis::kZ}) {
        ReportGoal(AxisName(axis), "0.4 x raw", score.mapped[axis] <= 0.4 * score.raw[axis]);
        ReportGoal(AxisName(axis), "0.6 x cmd", score.mapped[axis] <= 0.6 * score.commanded[axis]);
        EXPECT_LE(score.mapped[axis], 0.4 * score.raw[axis]) << AxisName(axis) << " vs raw";
        EXPECT_LE(score.mapped[axis], 0.75 * score.commanded[axis]) << AxisName(axis) << " vs cmd";
    }
    ReportGoal("roll", "0.5 x raw", score.mapped[Axis::kRoll] <= 0.5 * score.raw[Axis::kRoll]);
    EXPECT_LE(score.mapped[Axis::kRoll], 0.5 * score.raw[Axis::kRoll]);
    // Pitch tilts the scan plane about its own in-plane y axis: over a floor and walls that are
    // flat along x, every return slides along its surface and its range changes by
    // 1 - cos(pitch) (5e-5 at 10 mrad, 0.1 mm at 2 m). Only a surface facing x could show it,
    // and the scan plane, parallel to those, meets one only at a box's end edge, whose place in
    // the map moves by (H - h) x pitch; the mapper has no edge term yet, so the encoders' pitch
    // is kept, not made worse.
    if (named.spec.floor == FlightFloor::kBoxes)
        ReportGoal("pitch", "0.5 x raw",
                   score.mapped[Axis::kPitch] <= 0.5 * score.raw[Axis::kPitch]);
    EXPECT_LE(score.mapped[Axis::kPitch], 1.1 * score.raw[Axis::kPitch]);
}

// gantry.csv with every cmd_* value moved by 0.1 (m or rad).
void AlterCommands(const std::filesystem::path& dir) {
    std::vector<GantrySample> gantry = recording::ReadGantryCsv(dir / "gantry.csv");
    recording::GantryCsvWriter out(dir / "gantry.csv");
    for (GantrySample sample : gantry) {
        for (double& v : sample.commanded.values) v += 0.1;
        out.Append(sample);
    }
    out.Flush();
}

TEST(CliMapWander, PosesAreBitIdenticalWithEveryCommandAlteredAndTheSceneRemoved) {
    const TempDir dir("cli-map-wander-blind");
    const NamedFlight named = TuningFlights().front();
    ASSERT_TRUE(named.spec.scene_in_recording);
    const WanderFlight flight = GenerateWanderFlight(named.spec, dir / "flight");
    const auto copy = dir / "altered";
    std::filesystem::copy(flight.recording_dir, copy);
    AlterCommands(copy);
    std::filesystem::remove(copy / "scene.json");
    recording::RecordingMetadata metadata = recording::ReadRecordingMetadata(copy);
    metadata.scene_path.clear();  // recording.json names no scene (a field recording)
    recording::WriteRecordingMetadata(copy, metadata);
    const recording::Recording altered = recording::ReadRecording(copy, {.need_scans = true});
    ASSERT_FALSE(altered.scene.has_value());
    const recording::Recording original = recording::ReadRecording(flight.recording_dir);
    ASSERT_NEAR(altered.gantry[7].commanded.values[1], original.gantry[7].commanded.values[1] + 0.1,
                1e-12);
    ASSERT_EQ(altered.gantry[7].encoder, original.gantry[7].encoder);

    for (const auto& [recording, out] : {std::pair{flight.recording_dir, dir / "map-original"},
                                         std::pair{copy, dir / "map-altered"}}) {
        const CommandResult map = RunSistr({"map", recording.string(), "--out", out.string()});
        ASSERT_EQ(map.status, 0) << map.err;
    }
    const std::string poses = FileText(dir / "map-original" / "poses.csv");
    EXPECT_GT(poses.size(), 100000u);
    EXPECT_EQ(FileText(dir / "map-altered" / "poses.csv"), poses);
    EXPECT_EQ(FileText(dir / "map-altered" / "map.ply"),
              FileText(dir / "map-original" / "map.ply"));
}

// Issue 21 point 4: a pad only a little larger than the rotor (2 m for 1.2 m: 0.4 m of margin
// to be had, a site anywhere on it 0.4 m from its middle), ringed by
// clutter, flown with wandering encoders and mapped from the recording (no scene): the site is
// the pad's middle, where the margin to the ring is largest, not just any safe cell of it.
TEST(CliLzWander, APadALittleLargerThanTheRotorGetsItsCentre) {
    const TempDir dir("cli-lz-wander-pad");
    const WanderFlight flight =
        GenerateWanderFlight({21, FlightFloor::kPad, 1, 60.0, false}, dir / "flight");
    const CommandResult lz = RunSistr({"lz", flight.recording_dir.string(), "--rotor-diameter",
                                       "1.2", "--out", (dir / "lz").string()});
    ASSERT_EQ(lz.status, 0) << lz.err;
    const landing::LandingZoneResult result =
        landing::ReadLandingZoneJson(dir / "lz" / "landing_zone.json");
    ASSERT_TRUE(result.site.found) << result.site.reason;
    const double off = std::hypot(result.site.x_m - kPadCentreX, result.site.y_m - kPadCentreY);
    std::cout << "site (" << result.site.x_m << ", " << result.site.y_m << "), " << off
              << " m off the pad's centre, margin " << result.site.margin_m << " m to "
              << result.site.margin_to << "\n";
    EXPECT_LE(off, 0.2);
}

TEST(Conformance, AFlightWithWanderingEncodersPassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-wander");
    for (const NamedFlight& named : {TuningFlights().front(), TuningFlights().back()}) {
        const WanderFlight flight = GenerateWanderFlight(named.spec, dir / named.name);
        const CommandResult check = CheckRecording(flight.recording_dir, /*need_scans=*/true);
        EXPECT_EQ(check.status, 0) << named.name << ": " << check.out << check.err;
        EXPECT_NE(check.out.find(std::to_string(flight.scans) + " scans of 361 beams"),
                  std::string::npos)
            << check.out;
    }
}

}  // namespace
}  // namespace sistr::testing
