// `sistr run` records into the native store beside its recording directory.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
#include <functional>
#include <thread>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

std::string Text(const std::filesystem::path& file) {
    std::ifstream in(file);
    return std::string((std::istreambuf_iterator<char>(in)), {});
}

TEST(CliStoreRun, ARunIsStoredBesideItsDirectoryAndExportsToTheSameFiles) {
    const TempDir dir("store-run");
    const auto out = dir / "runs/sweep";
    const CommandResult run =
        RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out", out.string()});
    ASSERT_EQ(run.status, 0) << run.out << run.err;
    const auto store = dir / "runs/runs.sqlite";
    ASSERT_TRUE(std::filesystem::exists(store)) << run.out;
    const CommandResult runs = RunSistr({"runs", "--store", store.string()});
    EXPECT_NE(runs.out.find("rig-sweep"), std::string::npos) << runs.out;
    EXPECT_NE(runs.out.find("completed"), std::string::npos) << runs.out;
    EXPECT_FALSE(std::filesystem::exists(out / "recorder.lock"));  // removed once finished
    const auto exported = dir / "exported";
    ASSERT_EQ(
        RunSistr({"export", "1", "--store", store.string(), "--out", exported.string()}).status, 0);
    EXPECT_EQ(Text(exported / "gantry.csv"), Text(out / "gantry.csv"));
    EXPECT_EQ(Text(exported / "scans.csv"), Text(out / "scans.csv"));
    EXPECT_EQ(RecordingError(exported, /*need_scans=*/true), "");

    // An analysis takes the stored run by its id or name as it takes a directory.
    const CommandResult by_id =
        RunSistr({"report", "1", "--store", store.string(), "--out", (dir / "r1").string()});
    ASSERT_EQ(by_id.status, 0) << by_id.out << by_id.err;
    const CommandResult by_dir = RunSistr({"report", out.string(), "--out", (dir / "r2").string()});
    ASSERT_EQ(by_dir.status, 0);
    EXPECT_EQ(Text(dir / "r1/range_statistics.csv"), Text(dir / "r2/range_statistics.csv"));
    const CommandResult unknown = RunSistr(
        {"report", "no-such-run", "--store", store.string(), "--out", (dir / "r3").string()});
    EXPECT_EQ(unknown.status, 1);
    EXPECT_NE(unknown.err.find("'no-such-run' is neither a recording directory nor a run of"),
              std::string::npos)
        << unknown.err;
}

TEST(CliStoreRun, NoStoreWritesTheDirectoryOnly) {
    const TempDir dir("store-none");
    ASSERT_EQ(RunSistr({"run", ExamplePath("rig_sweep.yaml").string(), "--out",
                        (dir / "sweep").string(), "--no-store"})
                  .status,
              0);
    EXPECT_FALSE(std::filesystem::exists(dir / "runs.sqlite"));
}

// `sistr run` of the ten-second sweep on the wall clock into DIR/rec and DIR/runs.sqlite,
// SIGKILLed once it has recorded 100 samples; `while_live` is called just before the kill.
void KillRecorderMidRun(const TempDir& dir, const std::function<void()>& while_live) {
    const auto file = dir.Write("long.yaml", kLongSweep);
    const auto out = dir / "rec";
    ChildProcess run(
        {SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--clock", "wall"});
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (GantryRows(out) < 100 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(10));
    }
    ASSERT_GE(GantryRows(out), 100u);
    while_live();
    run.Signal(SIGKILL);
    ASSERT_EQ(run.Wait(seconds(10)), -SIGKILL);
}

TEST(CliStoreRun, ARecorderKilledMidRunLeavesAStoreThatOpensWithTheSamplesCommittedBeforeTheKill) {
    const TempDir dir("store-kill");
    const auto store = dir / "runs.sqlite";
    std::string live_runs;
    KillRecorderMidRun(dir, [&] {
        live_runs = RunSistr({"runs", "--store", store.string()}).out;
        ASSERT_EQ(
            RunSistr({"report", (dir / "rec").string(), "--out", (dir / "live").string()}).status,
            0);
    });
    // The directory's report while it recorded: running, its recorder holding recorder.lock.
    EXPECT_NE(ReadText(dir / "live/report.html").find("<th>run.status</th><td>running</td>"),
              std::string::npos);
    // While the recorder lived, its run was left alone: it holds its writer lock.
    EXPECT_NE(live_runs.find("recording"), std::string::npos) << live_runs;
    EXPECT_EQ(live_runs.find("interrupted"), std::string::npos) << live_runs;
    const CommandResult runs = RunSistr({"runs", "--store", store.string()});
    ASSERT_EQ(runs.status, 0) << runs.out << runs.err;  // opens cleanly (quick_check passes)
    EXPECT_NE(runs.out.find("long-sweep"), std::string::npos) << runs.out;
    // The kernel dropped the dead recorder's lock: the store says what happened.
    EXPECT_NE(runs.out.find("interrupted"), std::string::npos) << runs.out;
    EXPECT_EQ(runs.out.find("recording"), std::string::npos) << runs.out;
    const auto exported = dir / "exported";
    ASSERT_EQ(
        RunSistr({"export", "1", "--store", store.string(), "--out", exported.string()}).status, 0);
    EXPECT_EQ(RunField(exported, "status"), "interrupted");
    // At 100 Hz, commits every 100 ms: at least the samples older than one commit interval are
    // there, and none that the directory (flushed every 10 samples) does not have.
    const auto out = dir / "rec";
    const std::size_t stored = GantryRows(exported);
    EXPECT_GE(stored + 20, GantryRows(out));
    EXPECT_GE(stored, 80u);
    EXPECT_EQ(RecordingError(exported), "");
    // The directory the recorder wrote is whole rows to its last byte.
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");

    // The report of the stored run shows its status in the conditions table.
    const CommandResult report =
        RunSistr({"report", "1", "--store", store.string(), "--out", (dir / "report").string()});
    ASSERT_EQ(report.status, 0) << report.out << report.err;
    EXPECT_NE(ReadText(dir / "report/report.html").find("<th>run.status</th><td>interrupted</td>"),
              std::string::npos);
    // So does the report of the directory, whose recording.json nobody could rewrite: its
    // recorder.lock is there and no process holds it.
    EXPECT_EQ(RunField(out, "status"), "running");
    const CommandResult of_dir =
        RunSistr({"report", out.string(), "--out", (dir / "report-dir").string()});
    ASSERT_EQ(of_dir.status, 0) << of_dir.out << of_dir.err;
    EXPECT_NE(ReadText(dir / "report-dir/report.html")
                  .find("<th>run.status</th><td>interrupted (recording.json says running"),
              std::string::npos);
    // And an import of the directory into another store.
    const auto other = (dir / "other.sqlite").string();
    ASSERT_EQ(RunSistr({"import", out.string(), "--store", other}).status, 0);
    const std::string imported = RunSistr({"runs", "--store", other}).out;
    EXPECT_NE(imported.find("interrupted"), std::string::npos) << imported;
}

// Conformance: what a killed recorder leaves behind is a recording by the independent checker.
TEST(CliStoreRun, TheDirectoryOfARecorderKilledMidRunPassesTheIndependentChecker) {
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    const TempDir dir("store-kill-checker");
    KillRecorderMidRun(dir, [] {});
    const CommandResult check = CheckRecording(dir / "rec", /*need_scans=*/true);
    EXPECT_EQ(check.status, 0) << check.out;
    const CommandResult exported_run = RunSistr(
        {"export", "1", "--store", (dir / "runs.sqlite").string(), "--out", (dir / "x").string()});
    ASSERT_EQ(exported_run.status, 0) << exported_run.err;
    const CommandResult check_exported = CheckRecording(dir / "x", /*need_scans=*/true);
    EXPECT_EQ(check_exported.status, 0) << check_exported.out;
}

}  // namespace
}  // namespace sistr::testing
