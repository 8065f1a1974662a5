// Conformance: every kind of recording the project writes passes the independent recording
// checker of ../shared (tools/check-recording.py, a reader of the spec that shares no code with
// the project): a completed run with scans, a flight, a run stopped by Ctrl-C, a campaign's runs,
// a CARMEN import, a run exported from the store, and the stored rig logs the tests read. Where
// ../shared is absent these show in ctest as skipped, with the reason; the same recordings are
// read back whole by recording/'s reader in the tests of each command.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

void ExpectTheCheckerAccepts(const std::filesystem::path& recording, bool need_scans) {
    const CommandResult check = CheckRecording(recording, need_scans);
    EXPECT_EQ(check.status, 0) << recording << ": " << check.out << check.err;
}

TEST(Conformance, ACompletedRigSweepWithScansPassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-sweep");
    const CommandResult run = RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out",
                                        (dir / "rec").string(), "--no-store"});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    ExpectTheCheckerAccepts(dir / "rec", /*need_scans=*/true);
}

TEST(Conformance, AFlightOverTheMockUrbanScenePassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-flight");
    const CommandResult run = RunSistr({"run", ExamplePath("flight_urban.yaml").string(), "--out",
                                        (dir / "rec").string(), "--no-store"});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    ExpectTheCheckerAccepts(dir / "rec", /*need_scans=*/true);
}

TEST(Conformance, ARunStoppedByCtrlCPassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-sigint");
    const auto file = dir.Write("long.yaml", kLongSweep);
    const auto out = dir / "rec";
    ChildProcess run({SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--clock",
                      "wall", "--no-store"});
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (GantryRows(out) < 50 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ASSERT_GE(GantryRows(out), 50u);
    run.Signal(SIGINT);
    const auto status = run.Wait(std::chrono::seconds(10));
    ASSERT_TRUE(status.has_value());
    EXPECT_EQ(*status, 4) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out, "status"), "interrupted");
    ExpectTheCheckerAccepts(out, /*need_scans=*/true);
}

TEST(Conformance, EveryRunOfACampaignPassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-campaign");
    dir.Write("base.yaml", R"(name: base
kind: rig_sweep
scans: 10
sensor: {mount: {xyz: [0, 0, 0], rpy_deg: [0, 0, 0]}}
path:
  start: {xyz: [1.5, 2.7, 1.0]}
  hold_s: 0.5
  waypoints: []
)");
    const auto file = dir.Write("units.yaml",
                                "campaign: units\nexperiment: base.yaml\n"
                                "sweep: {key: sensor.units, values: [mm, cm]}\n");
    const auto out = dir / "out";
    const CommandResult run = RunSistr({"run", file.string(), "--out", out.string(), "--no-store"});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    std::ifstream in(out / "campaign.json");
    const auto index = nlohmann::json::parse(in);
    ASSERT_EQ(index["runs"].size(), 2u);
    for (const auto& r : index["runs"])
        ExpectTheCheckerAccepts(out / r["recording"].get<std::string>(), true);
}

TEST(Conformance, ACarmenImportPassesTheIndependentCheckerWithEveryScan) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-carmen");
    const CommandResult import =
        RunSistr({"import-carmen", TestData("lms-public/intel-lab/intel-corrected.log.gz").string(),
                  "--out", (dir / "rec").string()});
    ASSERT_EQ(import.status, 0) << import.err;
    const CommandResult check = CheckRecording(dir / "rec", /*need_scans=*/true);
    EXPECT_EQ(check.status, 0) << check.out << check.err;
    EXPECT_NE(check.out.find("910 scans of 180 beams"), std::string::npos) << check.out;
}

TEST(Conformance, ARunExportedFromTheStorePassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("conformance-export");
    const auto store = dir / "runs.sqlite";
    const CommandResult run = RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out",
                                        (dir / "rec").string(), "--store", store.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    ASSERT_EQ(
        RunSistr({"export", "1", "--store", store.string(), "--out", (dir / "exported").string()})
            .status,
        0);
    ExpectTheCheckerAccepts(dir / "exported", /*need_scans=*/true);
}

TEST(Conformance, TheStoredRigLogsTheTestsReadPassTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    for (const char* name : {"clear", "smoke", "sweep"})
        ExpectTheCheckerAccepts(StoredLog(name), true);
}

}  // namespace
}  // namespace sistr::testing
