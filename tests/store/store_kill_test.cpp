// A writer killed with SIGKILL mid-run: every sample it reported committed is in the store, the
// store opens cleanly (quick_check) afterwards, and the run, whose writer lock the kernel dropped
// with the process, is marked interrupted; a writer still alive (in another process or in this
// one) keeps its run "recording".
#include <gtest/gtest.h>

#include <csignal>
#include <memory>
#include <nlohmann/json.hpp>

#include "child_process.hpp"
#include "sistr/store/run_store.hpp"
#include "sistr/store/run_writer.hpp"
#include "store_test_support.hpp"
#include "temp_dir.hpp"

namespace sistr::store {
namespace {

using namespace std::chrono_literals;

TEST(StoreKill, SigkilledWriterKeepsEverySampleCommittedBeforeTheKill) {
    testing::TempDir tmp("store-kill");
    const auto file = tmp / "runs.sqlite";
    testing::ChildProcess writer({SISTR_STORE_KILL_WRITER, file.string()});
    const auto first = writer.ReadLine(10s);
    ASSERT_TRUE(first.has_value() && first->rfind("run ", 0) == 0) << first.value_or("(nothing)");
    const std::int64_t run = std::stoll(first->substr(4));
    std::size_t committed = 0;
    for (int commits = 0; commits < 5; ++commits) {
        const auto line = writer.ReadLine(10s);
        ASSERT_TRUE(line.has_value()) << "no commit reported; stderr: " << writer.DrainStderr();
        ASSERT_EQ(line->rfind("committed ", 0), 0u) << *line;
        const std::size_t count = std::stoull(line->substr(10));
        EXPECT_GT(count, committed);
        committed = count;
        if (commits == 2) {
            // Opened while the writer lives: its lock is held, the run is left alone.
            const RunStore live(file, OpenMode::kExistingOnly);
            EXPECT_EQ(live.Summary(run).status, "recording");
        }
    }
    writer.Signal(SIGKILL);
    ASSERT_EQ(writer.Wait(10s), -SIGKILL);

    RunStore store(file, OpenMode::kExistingOnly);  // runs quick_check
    const auto samples = store.Gantry(run);
    EXPECT_GE(samples.size(), committed);
    for (std::size_t i = 1; i < samples.size(); ++i) {
        ASSERT_GT(samples[i].t, samples[i - 1].t) << "sample " << i;
    }
    EXPECT_EQ(store.Summary(run).status, "interrupted");
    const auto meta = nlohmann::json::parse(store.Documents(run).metadata_json);
    EXPECT_EQ(meta["run"]["status"], "interrupted");
    EXPECT_NE(meta["run"]["message"].get<std::string>().find("writer lock"), std::string::npos)
        << meta.dump();
    EXPECT_EQ(meta["name"], "killed");  // the rest of recording.json is kept
}

TEST(StoreKill, AWriterAliveInThisProcessKeepsItsRunRecordingUntilItIsGoneUnclosed) {
    testing::TempDir tmp("store-kill-in-process");
    const auto file = tmp / "runs.sqlite";
    RunStore store(file);
    auto writer = std::make_unique<RunWriter>(
        store, RunDocuments{testing::MinimalMetadataJson("live"), "", ""});
    const std::int64_t run = writer->RunId();
    GantrySample sample;
    writer->AppendGantry(sample);
    writer->Flush();
    // A second connection of the same process: the lock belongs to the writer's descriptor, not
    // to the process, so it is seen as held.
    EXPECT_EQ(RunStore(file, OpenMode::kExistingOnly).Summary(run).status, "recording");
    writer.reset();  // gone without Close, as a recorder that threw
    EXPECT_EQ(RunStore(file, OpenMode::kExistingOnly).Summary(run).status, "interrupted");
}

TEST(StoreKill, AClosedRunKeepsItsStatusWhenTheStoreIsOpenedAgain) {
    testing::TempDir tmp("store-kill-closed");
    const auto file = tmp / "runs.sqlite";
    std::int64_t run = 0;
    {
        RunStore store(file);
        RunWriter writer(store, {testing::MinimalMetadataJson("closed"), "", ""});
        run = writer.RunId();
        writer.Close("completed");
    }
    EXPECT_EQ(RunStore(file, OpenMode::kExistingOnly).Summary(run).status, "completed");
}

}  // namespace
}  // namespace sistr::store
