// `sistr run` records into the native store beside its recording directory.
#include <gtest/gtest.h>
#include <signal.h>

#include <fstream>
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

TEST(CliStoreRun, ARecorderKilledMidRunLeavesAStoreThatOpensWithTheSamplesCommittedBeforeTheKill) {
    const TempDir dir("store-kill");
    const auto file = dir.Write("long.yaml", kLongSweep);
    const auto out = dir / "rec";
    ChildProcess run(
        {SISTR_CLI_PATH, "run", file.string(), "--out", out.string(), "--clock", "wall"});
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    while (GantryRows(out) < 100 && std::chrono::steady_clock::now() < deadline) {
        std::this_thread::sleep_for(milliseconds(10));
    }
    ASSERT_GE(GantryRows(out), 100u);
    run.Signal(SIGKILL);
    ASSERT_TRUE(run.Wait(seconds(10)).has_value());
    const auto store = dir / "runs.sqlite";
    const CommandResult runs = RunSistr({"runs", "--store", store.string()});
    ASSERT_EQ(runs.status, 0) << runs.out << runs.err;  // opens cleanly (quick_check passes)
    EXPECT_NE(runs.out.find("long-sweep"), std::string::npos) << runs.out;
    const auto exported = dir / "exported";
    ASSERT_EQ(
        RunSistr({"export", "1", "--store", store.string(), "--out", exported.string()}).status, 0);
    // At 100 Hz, commits every 100 ms: at least the samples older than one commit interval are
    // there, and none that the directory (flushed every 10 samples) does not have.
    const std::size_t stored = GantryRows(exported);
    EXPECT_GE(stored + 20, GantryRows(out));
    EXPECT_GE(stored, 80u);
    EXPECT_EQ(RecordingError(exported), "");
}

}  // namespace
}  // namespace sistr::testing
