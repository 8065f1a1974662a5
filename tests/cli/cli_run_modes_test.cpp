// sistr run with the LMS200 in a measured-value mode (sensor.mean / subrange / partial_scans):
// the recording says which mode its scans were taken in (run.sensor.output) and its rows are
// what that mode delivers; the same recordings pass the independent checker of ../shared.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_support.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace run_modes_test {

// A 3 s hold 2.1 m above the floor of the mock urban scene, looking down, in `sensor_keys`.
std::string Hold(const std::string& sensor_keys) {
    return "name: modes\nkind: rig_sweep\nseed: 3\nscene: " +
           (std::filesystem::path(SISTR_SOURCE_DIR) / "experiments/scenes/sistr_mock_urban.json")
               .string() +
           "\nsensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 90, 0]}, " + sensor_keys +
           "}\npath:\n  start: {xyz: [0.6, 1.6, 2.1]}\n  hold_s: 3\n  waypoints: []\n";
}

nlohmann::json RunSensor(const std::filesystem::path& recording) {
    std::ifstream in(recording / "recording.json");
    return nlohmann::json::parse(in)["run"]["sensor"];
}

std::filesystem::path RunInMode(const TempDir& dir, const std::string& sensor_keys) {
    const auto file = dir.Write("modes.yaml", Hold(sensor_keys));
    const auto out = dir / "rec";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string(), "--no-store"});
    EXPECT_EQ(run.status, 0) << run.out << run.err;
    return out;
}

TEST(CliRunModes, AMeanSubRangeRunRecordsItsModeAndOnlyItsBeams) {
    const TempDir dir("run-mean-subrange");
    const auto out = RunInMode(dir, "mean: 4, subrange: [150, 210]");
    const auto sensor = RunSensor(out);
    EXPECT_EQ(
        sensor["output"],
        (nlohmann::json{{"mode", "mean_subrange"}, {"samples", 4}, {"first", 150}, {"last", 210}}));
    EXPECT_EQ(sensor["dropped_scans"], 0);
    const auto scans = recording::ReadScansCsv(out / "scans.csv", 361);
    // 3.5 s at 37.5 scans/s, one mean per 4 scans: about 30 rows.
    EXPECT_GE(scans.Scans(), 25u);
    for (std::size_t k = 0; k < scans.Scans(); ++k) {
        const auto row = scans.Row(k);
        for (int b = 0; b < 361; ++b) {
            // Values 150..210 are beams 149..209 (values count from 1); the rest not sent.
            if (b >= 149 && b <= 209) {
                ASSERT_GT(row[static_cast<std::size_t>(b)], 0) << k << " " << b;
            } else {
                ASSERT_EQ(row[static_cast<std::size_t>(b)], 0) << k << " " << b;
            }
        }
    }
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
}

TEST(CliRunModes, APartialScanRunMergesEverySweepAndSaysSo) {
    const TempDir dir("run-partial");
    const auto out =
        RunInMode(dir, "fov_deg: 100, res_deg: 0.25, baud: 500000, partial_scans: true");
    const auto sensor = RunSensor(out);
    EXPECT_EQ(sensor["output"], (nlohmann::json{{"mode", "partial_scans"}}));
    EXPECT_EQ(sensor["dropped_scans"], 0);
    const auto scans = recording::ReadScansCsv(out / "scans.csv", 401);
    // Four sweeps a scan at 75 Hz: 18.75 merged scans/s, 1/18.75 s apart.
    ASSERT_GE(scans.Scans(), 50u);
    for (std::size_t k = 1; k < scans.Scans(); ++k)
        EXPECT_NEAR(scans.t[k] - scans.t[k - 1], 4.0 / 75.0, 1e-9) << k;
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
}

// Ranges beyond 8.18 m in mm (issue 23): the experiment asks for the 32 m measuring mode, the
// logger sets it in the handshake, and the floor seen 10 deg below the horizon from 2.1 m
// (12.09 m / cos(azimuth)) is recorded in mm out to max_range_m 20, 0 beyond.
TEST(CliRunModes, A32mModeRunRecordsTheFloorFrom12To20MetresInMm) {
    const TempDir dir("run-32m");
    const auto file = dir.Write(
        "far.yaml",
        "name: far\nkind: rig_sweep\nseed: 3\nsensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 10, "
        "0]}, units: mm, max_range_m: 20, measuring_mode: 32m}\npath:\n  start: {xyz: [0.6, "
        "1.6, 2.1]}\n  hold_s: 2\n  waypoints: []\n");
    const auto out = dir / "rec";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string(), "--no-store"});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    const auto sensor = RunSensor(out);
    EXPECT_EQ(sensor["measuring_mode"]["code"], 6);
    EXPECT_EQ(sensor["measuring_mode"]["max_range"], 32758);
    std::ifstream in(out / "recording.json");
    const auto meta = nlohmann::json::parse(in);
    EXPECT_EQ(meta["sensor"]["units"], "mm");
    EXPECT_EQ(meta["sensor"]["max_range_m"], 20.0);
    const auto scans = recording::ReadScansCsv(out / "scans.csv", 361);
    ASSERT_GE(scans.Scans(), 20u);
    std::size_t beyond_12m = 0;
    for (std::size_t k = 0; k < scans.Scans(); ++k) {
        const auto row = scans.Row(k);
        // Straight ahead (beam 180): 2.1 m / sin 10 deg = 12.09 m, noise 11 mm.
        EXPECT_NEAR(row[180], 12093, 60) << k;
        for (const auto r : row) {
            ASSERT_TRUE(r == 0 || (r >= 12000 && r <= 20000)) << k << " " << r;
            if (r > 12100) ++beyond_12m;
        }
        // At 60 deg off the axis the floor is 24.2 m away: beyond max_range_m.
        EXPECT_EQ(row[60], 0) << k;
    }
    EXPECT_GT(beyond_12m, 50u * scans.Scans());
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
}

TEST(Conformance, MeasuredValueModeRecordingsPassTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    for (const char* keys : {"mean: 10", "subrange: [1, 10]", "mean: 3, subrange: [100, 260]",
                             "fov_deg: 100, res_deg: 0.25, baud: 500000, partial_scans: true"}) {
        const TempDir dir("conformance-modes");
        const auto out = RunInMode(dir, keys);
        const CommandResult check = CheckRecording(out, /*need_scans=*/true);
        EXPECT_EQ(check.status, 0) << keys << ": " << check.out << check.err;
    }
}

}  // namespace run_modes_test
}  // namespace sistr::testing
