// `sistr run` end to end: the real binary, the gantry emulator in-process or in another process,
// the recording read back whole by recording/'s reader (the independent checker reads the same
// kinds of recording in cli_conformance_test.cpp).
#include <gtest/gtest.h>
#include <signal.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_support.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

// A one-second sweep: short enough to fly on the wall clock in a test.
constexpr const char* kShortSweep = R"(name: short-sweep
kind: rig_sweep
seed: 3
path:
  start: {xyz: [1.0, 1.0, 2.0]}
  acceleration: 1.0
  waypoints:
    - {xyz: [1.3, 1.0, 2.0], speed: 0.4}
)";

TEST(CliRun, TheRigSweepExampleRecordsACompleteRecording) {
    const TempDir dir("run-sweep");
    const auto out = dir / "rec";
    const CommandResult run =
        RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_NE(run.out.find("recording: " + out.string()), std::string::npos) << run.out;
    EXPECT_NE(run.out.find("report: "), std::string::npos) << run.out;
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    EXPECT_EQ(RunField(out, "status"), "completed");

    // Encoders follow the setpoints with the nominal encoder noise (sd 1 mm) and no lag.
    const auto samples = recording::ReadGantryCsv(out / "gantry.csv");
    double sum_sq = 0.0;
    for (const auto& s : samples) {
        const double e = s.encoder[Axis::kX] - s.commanded[Axis::kX];
        sum_sq += e * e;
    }
    EXPECT_NEAR(std::sqrt(sum_sq / static_cast<double>(samples.size())), 0.001, 0.0002);
    EXPECT_TRUE(std::filesystem::exists(out / "report/summary.txt"));
}

TEST(CliRun, TheFlightExampleRecordsTheAircraftsGeodeticTrack) {
    const TempDir dir("run-flight");
    const auto out = dir / "rec";
    const CommandResult run =
        RunSistr({"run", ExamplePath("flight_urban.yaml").string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_EQ(RecordingError(out), "");
    // The clipped setpoints are flyable: the drives follow them to within the encoder noise
    // (6 sd of 1 mm / 1 mrad) on every axis, holds and minimum-speed catch-ups included.
    for (const auto& s : recording::ReadGantryCsv(out / "gantry.csv")) {
        for (Axis axis : kAllAxes) {
            ASSERT_LT(std::abs(s.encoder[axis] - s.commanded[axis]), 0.006)
                << "t=" << s.t << " axis " << AxisName(axis);
        }
    }
    std::ifstream track(out / "aircraft.csv");
    std::string header;
    std::getline(track, header);
    EXPECT_EQ(header, "t,x,y,z,roll,pitch,yaw,lat_deg,lon_deg,height_m");
}

TEST(CliRun, WallAndAcceleratedClocksGiveTheSameRecording) {
    const TempDir dir("run-clocks");
    const auto file = dir.Write("short.yaml", kShortSweep);
    ASSERT_EQ(RunSistr({"run", file.string(), "--out", (dir / "fast").string()}).status, 0);
    ASSERT_EQ(RunSistr({"run", file.string(), "--out", (dir / "wall").string(), "--clock", "wall"})
                  .status,
              0);
    for (const char* file : {"gantry.csv", "scans.csv"}) {
        std::ifstream fast(dir / "fast" / file), wall(dir / "wall" / file);
        const std::string a((std::istreambuf_iterator<char>(fast)), {});
        const std::string b((std::istreambuf_iterator<char>(wall)), {});
        EXPECT_GT(a.size(), 1000u) << file;
        EXPECT_EQ(a, b) << file;
    }
}

// The port from `sistr rig-emulator`'s banner ("... listening on 127.0.0.1:P (Modbus TCP...").
std::string BannerPort(const std::string& banner) {
    const auto colon = banner.rfind(':', banner.find(" (Modbus"));
    return banner.substr(colon + 1, banner.find(' ', colon) - colon - 1);
}

TEST(CliRun, AFileNamingTheRigsRegisterMapFliesOnAnEmulatorServingThatMap) {
    const TempDir dir("run-register-map");
    ChildProcess emulator({SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--home", "1.0", "1.0",
                           "2.0", "0", "0", "0", "--command-base", "1000", "--status-base", "2000",
                           "--position-unit-m", "1e-5"});
    const auto banner = emulator.ReadLine(seconds(10));
    ASSERT_TRUE(banner.has_value());
    EXPECT_NE(banner->find("command block at 1000, status block at 2000, 1e-05 m per count"),
              std::string::npos)
        << *banner;
    const std::string rig = "rig: {host: 127.0.0.1, port: " + BannerPort(*banner);
    const auto mapped =
        dir.Write("mapped.yaml", std::string(kShortSweep) + rig +
                                     ", register_map: {command_base: 1000, status_base: 2000, "
                                     "position_unit_m: 1.0e-5}}\n");
    const CommandResult run = RunSistr({"run", mapped.string(), "--out", (dir / "rec").string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    EXPECT_EQ(RunField(dir / "rec", "status"), "completed");
    const auto samples = recording::ReadGantryCsv(dir / "rec" / "gantry.csv");
    ASSERT_GT(samples.size(), 50u);  // the 1 s sweep at 100 Hz
    double worst_off_count = 0.0;    // the setpoints were sent in whole 10 um counts
    for (const auto& sample : samples) {
        const double x_counts = sample.commanded[Axis::kX] / 1e-5;
        worst_off_count = std::max(worst_off_count, std::abs(x_counts - std::round(x_counts)));
    }
    EXPECT_LT(worst_off_count, 1e-3);

    // The same rig without the file's register map: refused, and told where to look.
    const auto unmapped = dir.Write("unmapped.yaml", std::string(kShortSweep) + rig + "}\n");
    const CommandResult refused =
        RunSistr({"run", unmapped.string(), "--out", (dir / "rec2").string()});
    EXPECT_EQ(refused.status, 3) << refused.out << refused.err;
    EXPECT_NE(refused.err.find("Illegal data address"), std::string::npos) << refused.err;
    EXPECT_NE(refused.err.find("check rig.register_map"), std::string::npos) << refused.err;
}

TEST(CliRun, ConnectionRefusedSaysWhereAndExitsNonZero) {
    const TempDir dir("run-refused");
    const auto file = dir.Write("short.yaml", kShortSweep);
    const int port = ClosedPort();
    const CommandResult run = RunSistr({"run", file.string(), "--out", (dir / "rec").string(),
                                        "--rig", "127.0.0.1:" + std::to_string(port)});
    EXPECT_EQ(run.status, 3) << run.out << run.err;
    EXPECT_NE(run.err.find("127.0.0.1:" + std::to_string(port)), std::string::npos) << run.err;
}

TEST(CliRun, LinkLostMidRunKeepsEverySampleReceivedAndExitsNonZero) {
    const TempDir dir("run-lost");
    // The sweep on the wall clock against an emulator in another process.
    const auto file = dir.Write("long.yaml", kLongSweep);
    ChildProcess emulator({SISTR_CLI_PATH, "rig-emulator", "--port", "0", "--home", "1.0", "1.0",
                           "2.0", "0", "0", "0"});
    const auto banner = emulator.ReadLine(seconds(10));
    ASSERT_TRUE(banner.has_value());
    const std::string port = BannerPort(*banner);

    const auto out = dir / "rec";
    ChildProcess run({SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--rig",
                      "127.0.0.1:" + port});
    // Wait (bounded) until the run has recorded half a second, then pull the plug.
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (GantryRows(out) < 50 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(10));
    }
    ASSERT_GE(GantryRows(out), 50u);
    emulator.Signal(SIGKILL);
    const auto status = run.Wait(seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 3) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out, "status"), "connection_lost");
    EXPECT_EQ(RecordingError(out), "");
    EXPECT_EQ(RunField(out, "cycles"), std::to_string(GantryRows(out)));
}

TEST(CliRun, CtrlCStopsTheRigInAControlledWayAndKeepsTheDataMarkedInterrupted) {
    const TempDir dir("run-sigint");
    const auto file = dir.Write("long.yaml", kLongSweep);
    const auto out = dir / "rec";
    ChildProcess run(
        {SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--clock", "wall"});
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (GantryRows(out) < 50 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(10));
    }
    ASSERT_GE(GantryRows(out), 50u);
    run.Signal(SIGINT);
    const auto status = run.Wait(seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 4) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out, "status"), "interrupted");
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    EXPECT_LT(GantryRows(out), 1000u);  // stopped long before the 10 s sweep's end
}

}  // namespace
}  // namespace sistr::testing

namespace sistr::testing {
namespace {

TEST(CliRun, SmokeSwitchedOnMidRunBlindsTheScansFromThenOnAndIsLoggedAsAnEvent) {
    const TempDir dir("run-steps");
    const auto file = dir.Write("steps.yaml", std::string(R"(name: smoke-on
kind: rig_sweep
scene: )") + SISTR_SOURCE_DIR + R"(/experiments/scenes/characterisation_sheet.json
sensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  waypoints:
    - {scans: 10}
    - obscurant: {type: uniform, visibility_m: 15}
    - {scans: 10}
)");
    const auto out = dir / "rec";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    const auto scans = recording::ReadScansCsv(out / "scans.csv", 361);
    const double switch_t = 11 * 2.0 / 75.0;
    int clear = 0, blinded = 0;
    for (std::size_t s = 0; s < scans.Scans(); ++s) {
        const int middle_mm = scans.Row(s)[180];
        if (scans.t[s] < switch_t - 1e-9) {
            EXPECT_NEAR(middle_mm, 3000, 60) << "t=" << scans.t[s];  // the sheet
            ++clear;
        } else {
            EXPECT_NEAR(middle_mm, 965, 150) << "t=" << scans.t[s];  // the smoke itself
            ++blinded;
        }
    }
    EXPECT_GE(clear, 9);
    EXPECT_GE(blinded, 9);
    std::ifstream meta(out / "recording.json");
    const auto events = nlohmann::json::parse(meta)["run"]["events"];
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[1]["kind"], "obscurant");
    EXPECT_NEAR(events[1]["t"].get<double>(), switch_t, 1e-9);
    EXPECT_EQ(events[1]["visibility_m"], 15.0);
}

}  // namespace
}  // namespace sistr::testing
