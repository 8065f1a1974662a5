// sistr import, export and runs through the real binary, on the project's stored rig logs; the
// conformance test takes a recording an independent implementation wrote through the same
// commands and checks the export with the independent checker.
#include <gtest/gtest.h>

#include "cli_support.hpp"
#include "sistr/store/run_store.hpp"
#include "store_test_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

namespace fs = std::filesystem;

// Imports `original`, lists it, exports it by `name` to tmp/out and returns `sistr runs`' text.
std::string ImportListAndExport(const TempDir& tmp, const fs::path& original,
                                const std::string& name) {
    const std::string store = (tmp / "runs.sqlite").string();
    const auto imported = RunSistr({"import", original.string(), "--store", store});
    EXPECT_EQ(imported.status, 0) << imported.err;
    EXPECT_EQ(imported.out, "1\n");
    const auto exported =
        RunSistr({"export", name, "--out", (tmp / "out").string(), "--store", store});
    EXPECT_EQ(exported.status, 0) << exported.err;
    EXPECT_EQ(FileBytes(original / "scene.json"), FileBytes(tmp / "out/scene.json"));
    const auto runs = RunSistr({"runs", "--store", store});
    EXPECT_EQ(runs.status, 0) << runs.err;
    return runs.out;
}

TEST(StoreCli, ImportPrintsTheRunIdAndExportWritesTheRecordingBackByteForByte) {
    TempDir tmp("store-cli");
    const fs::path original = CopyStoredLog("sweep", tmp.Path());
    const std::string runs = ImportListAndExport(tmp, original, "regress-sweep");
    EXPECT_EQ(RecordingError(tmp / "out", true), "");
    for (const char* file : {"recording.json", "gantry.csv", "scans.csv", "experiment.yaml"}) {
        EXPECT_EQ(FileBytes(original / file), FileBytes(tmp / "out" / file)) << file;
    }
    EXPECT_NE(runs.find("regress-sweep"), std::string::npos) << runs;
    EXPECT_NE(runs.find("381"), std::string::npos) << runs;  // gantry samples
    EXPECT_NE(runs.find("142"), std::string::npos) << runs;  // scans
}

// Conformance: another implementation's recording through import and export.
TEST(StoreCli, ImportAndExportOfAnIndependentRecordingWritesADirectoryTheCheckerAccepts) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-boxes-x");
    SISTR_SKIP_WITHOUT_SHARED(kChecker);
    TempDir tmp("store-cli-independent");
    const fs::path original = CopyIndependentRecording("null-boxes-x", tmp.Path());
    const std::string runs = ImportListAndExport(tmp, original, "independent-null-boxes-x");
    const auto check = CheckRecording(tmp / "out", true);
    EXPECT_EQ(check.status, 0) << check.out;
    EXPECT_NE(runs.find("independent-null-boxes-x"), std::string::npos) << runs;
    EXPECT_NE(runs.find("3201"), std::string::npos) << runs;  // gantry samples
    EXPECT_NE(runs.find("1199"), std::string::npos) << runs;  // scans
}

TEST(StoreCli, ImportOfABrokenDirectoryFailsNamingTheFileAndAddsNoRun) {
    TempDir tmp("store-cli-broken");
    const fs::path good = WriteProjectRecording(tmp / "good", 3, 20, 5);
    const fs::path bad = WriteProjectRecording(tmp / "bad", 4, 20, 5);
    tmp.Write("bad/scans.csv", "t,r0,r1\n0,1,2\n");
    const std::string store = (tmp / "runs.sqlite").string();
    ASSERT_EQ(RunSistr({"import", good.string(), "--store", store}).status, 0);
    const auto failed = RunSistr({"import", bad.string(), "--store", store});
    EXPECT_EQ(failed.status, 1);
    EXPECT_NE(failed.err.find((bad / "scans.csv").string() + " line 1"), std::string::npos)
        << failed.err;
    EXPECT_EQ(store::RunStore(store).ListRuns().size(), 1u);
    const fs::path fresh = tmp / "fresh.sqlite";
    EXPECT_EQ(RunSistr({"import", bad.string(), "--store", fresh.string()}).status, 1);
    EXPECT_FALSE(fs::exists(fresh));
}

TEST(StoreCli, ExportOfAnUnknownRunFailsNamingIt) {
    TempDir tmp("store-cli-unknown");
    const std::string store = (tmp / "runs.sqlite").string();
    ASSERT_EQ(
        RunSistr({"import", WriteProjectRecording(tmp / "r", 5, 20, 5).string(), "--store", store})
            .status,
        0);
    const auto failed =
        RunSistr({"export", "nope", "--out", (tmp / "out").string(), "--store", store});
    EXPECT_EQ(failed.status, 1);
    EXPECT_NE(failed.err.find("no run 'nope'"), std::string::npos) << failed.err;
}

TEST(StoreCli, MergeCopiesRunsBitForBitAndRefusesACorruptShardLeavingTheStoreAsItWas) {
    TempDir tmp("store-cli-merge");
    const fs::path original = WriteProjectRecording(tmp / "r", 7, 120, 30);
    const std::string shard = (tmp / "shard.sqlite").string();
    ASSERT_EQ(RunSistr({"import", original.string(), "--store", shard}).status, 0);
    const std::string target = (tmp / "all.sqlite").string();
    ASSERT_EQ(
        RunSistr({"import", CopyStoredLog("sweep", tmp.Path()).string(), "--store", target}).status,
        0);
    const auto merged = RunSistr({"merge", shard, "--store", target});
    ASSERT_EQ(merged.status, 0) << merged.err;
    EXPECT_NE(merged.out.find("merged as 2"), std::string::npos) << merged.out;
    ASSERT_EQ(RunSistr({"export", "2", "--out", (tmp / "out").string(), "--store", target}).status,
              0);
    for (const char* file : {"gantry.csv", "scans.csv", "recording.json", "scene.json"}) {
        EXPECT_EQ(FileBytes(original / file), FileBytes(tmp / "out" / file)) << file;
    }

    const fs::path corrupt = tmp.Write("corrupt.sqlite", FileBytes(shard).substr(0, 3000));
    const auto refused = RunSistr({"merge", corrupt.string(), "--store", target});
    EXPECT_EQ(refused.status, 1);
    EXPECT_NE(refused.err.find(corrupt.string()), std::string::npos) << refused.err;
    EXPECT_EQ(store::RunStore(target).ListRuns().size(), 2u);
    const auto self = RunSistr({"merge", target, "--store", target});
    EXPECT_EQ(self.status, 1);
}

}  // namespace
}  // namespace sistr::testing
