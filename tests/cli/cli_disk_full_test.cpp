// The disk fills up during a run (here: a file-size limit, RLIMIT_FSIZE, with SIGXFSZ ignored so
// writes fail with EFBIG as on a full disk): a clear error naming the file, the rig brought to a
// controlled stop, exit status 3, and everything recorded before it intact and readable.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <csignal>

#include "cli_support.hpp"
#include "sistr/store/run_store.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

// `sistr ARGS...` with every file it writes limited to `max_file_bytes`.
CommandResult RunSistrWithFileSizeLimit(const std::vector<std::string>& args,
                                        rlim_t max_file_bytes) {
    rlimit saved{};
    getrlimit(RLIMIT_FSIZE, &saved);
    rlimit limited = saved;
    limited.rlim_cur = max_file_bytes;
    // An ignored signal stays ignored across exec; limits are inherited. Both are put back at once.
    const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
    setrlimit(RLIMIT_FSIZE, &limited);
    std::vector<std::string> argv{SISTR_CLI_PATH};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildProcess child(argv);
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, old_handler);
    CommandResult result;
    result.status = child.Wait(std::chrono::seconds(120)).value_or(-1);
    result.out = child.DrainStdout();
    result.err = child.DrainStderr();
    return result;
}

TEST(CliDiskFull, AFullDiskStopsTheRunNamingTheFileAndKeepsWholeRows) {
    const TempDir dir("disk-full");
    const auto out = dir / "rec";
    // scans.csv of the characterisation grows to ~430 kB: it fails first, part-way.
    const CommandResult run =
        RunSistrWithFileSizeLimit({"run", ExamplePath("characterisation_clear.yaml").string(),
                                   "--out", out.string(), "--no-store"},
                                  300000);
    EXPECT_EQ(run.status, 3) << run.out << run.err;
    EXPECT_NE(run.err.find((out / "scans.csv").string() + ": write failed: File too large"),
              std::string::npos)
        << run.err;
    // Mid-run, the rig is stopped; where the logger lags (a sanitizer build) it fails only while
    // draining the last scans after the motion, and the run is failed all the same.
    EXPECT_TRUE(run.err.find("controlled stop") != std::string::npos ||
                run.err.find("recording failed after the motion") != std::string::npos)
        << run.err;
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    EXPECT_EQ(RunField(out, "status"), "recording_failed");
    EXPECT_GT(GantryRows(out), 100u);
}

TEST(CliDiskFull, AStoreThatCannotGrowFailsTheRunAndOpensCleanlyAfterwards) {
    const TempDir dir("disk-full-store");
    const auto out = dir / "rec";
    const auto store_file = dir / "runs.sqlite";
    // The store's write-ahead log outgrows 1 MB before the directory's files do.
    const CommandResult run =
        RunSistrWithFileSizeLimit({"run", ExamplePath("characterisation_clear.yaml").string(),
                                   "--out", out.string(), "--store", store_file.string()},
                                  1000000);
    EXPECT_EQ(run.status, 3) << run.out << run.err;
    EXPECT_NE(run.err.find("store: "), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(store_file.string()), std::string::npos) << run.err;
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    const store::RunStore store(store_file, store::OpenMode::kExistingOnly);  // quick_check passes
    ASSERT_EQ(store.ListRuns().size(), 1u);
    // Never finished, and its recorder is gone: opening the store marks it so.
    EXPECT_EQ(store.ListRuns().front().status, "interrupted");
}

}  // namespace
}  // namespace sistr::testing
