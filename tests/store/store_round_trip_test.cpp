// Import then export: the interchange directory comes back as it went in (spec section 3).
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/gantry_csv.hpp"
#include "sistr/recording/scans_csv.hpp"
#include "sistr/store/interchange.hpp"
#include "sistr/store/run_store.hpp"
#include "sistr/store/run_writer.hpp"
#include "store_test_support.hpp"
#include "temp_dir.hpp"

namespace sistr::store {
namespace {

namespace fs = std::filesystem;
using testing::FileBytes;
using testing::TempDir;

nlohmann::json JsonOf(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

// Exactly equal, sign of zero included: a bitwise comparison of the binary64.
void ExpectSameBits(double expected, double actual, const std::string& where) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(expected), std::bit_cast<std::uint64_t>(actual))
        << where << ": " << expected << " vs " << actual;
}

void ExpectSameValues(const fs::path& original, const fs::path& exported) {
    const auto a = recording::ReadGantryCsv(original / "gantry.csv");
    const auto b = recording::ReadGantryCsv(exported / "gantry.csv");
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        ExpectSameBits(a[i].t, b[i].t, "gantry t row " + std::to_string(i));
        for (int k = 0; k < kAxisCount; ++k) {
            ExpectSameBits(a[i].commanded.values[k], b[i].commanded.values[k], "cmd");
            ExpectSameBits(a[i].encoder.values[k], b[i].encoder.values[k], "enc");
        }
    }
    const auto sa = recording::ReadScansCsv(original / "scans.csv", 361);
    const auto sb = recording::ReadScansCsv(exported / "scans.csv", 361);
    ASSERT_EQ(sa.Scans(), sb.Scans());
    for (std::size_t i = 0; i < sa.Scans(); ++i) ExpectSameBits(sa.t[i], sb.t[i], "scan t");
    EXPECT_EQ(sa.ranges, sb.ranges);
    EXPECT_EQ(JsonOf(original / "recording.json"), JsonOf(exported / "recording.json"));
    EXPECT_EQ(JsonOf(original / "scene.json"), JsonOf(exported / "scene.json"));
}

// Conformance: recordings an independent implementation of the spec wrote.
class IndependentRecording : public ::testing::TestWithParam<std::string> {};

TEST_P(IndependentRecording, ComesBackWithEveryValueExactlyAndThenByteForByte) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/" + GetParam());
    TempDir tmp("store-independent");
    const fs::path original = testing::CopyIndependentRecording(GetParam(), tmp.Path());
    RunStore store(tmp / "runs.sqlite");
    const std::int64_t run = ImportRecording(store, original);
    ExportRun(store, run, tmp / "first");
    ExpectSameValues(original, tmp / "first");
    EXPECT_EQ(FileBytes(original / "scene.json"), FileBytes(tmp / "first/scene.json"));

    // Once written by the project, a second round trip is byte for byte.
    const std::int64_t again = ImportRecording(store, tmp / "first");
    ExportRun(store, again, tmp / "second");
    for (const char* file : {"recording.json", "gantry.csv", "scans.csv", "scene.json"}) {
        EXPECT_EQ(FileBytes(tmp / "first" / file), FileBytes(tmp / "second" / file)) << file;
    }
}

INSTANTIATE_TEST_SUITE_P(SharedExamples, IndependentRecording,
                         ::testing::Values("null-boxes-x", "null-characterisation-3m"));

TEST(StoreRoundTrip, ProjectWrittenRecordingComesBackByteForByteWithUnknownKeys) {
    TempDir tmp("store-project");
    const fs::path original = testing::WriteProjectRecording(tmp / "original", 1234);
    RunStore store(tmp / "runs.sqlite");
    const std::int64_t run = ImportRecording(store, original);
    ExportRun(store, run, tmp / "exported");
    for (const char* file :
         {"recording.json", "gantry.csv", "scans.csv", "scene.json", "experiment.yaml"}) {
        EXPECT_EQ(FileBytes(original / file), FileBytes(tmp / "exported" / file)) << file;
    }
    const auto json = JsonOf(tmp / "exported/recording.json");
    EXPECT_EQ(json.at("lab").at("operator"), "k");
    EXPECT_EQ(json.at("sensor").at("firmware").at("version"), "02.10");
    ExpectSameValues(original, tmp / "exported");
}

TEST(StoreRoundTrip, ImportedRunIsListedWithItsNameStatusAndCounts) {
    TempDir tmp("store-list");
    const fs::path original = testing::WriteProjectRecording(tmp / "original", 5, 120, 30);
    RunStore store(tmp / "runs.sqlite");
    const std::int64_t run = ImportRecording(store, original);
    const auto runs = store.ListRuns();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].id, run);
    EXPECT_EQ(runs[0].name, "project-written-5");
    EXPECT_EQ(runs[0].status, "completed");
    EXPECT_EQ(runs[0].started_utc, "2026-12-12T10:00:00Z");
    EXPECT_EQ(runs[0].gantry_samples, 120u);
    EXPECT_EQ(runs[0].scans, 30u);
    EXPECT_EQ(store.FindRun("project-written-5"), run);
    EXPECT_EQ(store.FindRun(std::to_string(run)), run);
    EXPECT_FALSE(store.FindRun("no-such-run").has_value());
}

TEST(StoreRoundTrip, WriterKeepsTelegramBytesEventsAndConditions) {
    TempDir tmp("store-writer");
    RunStore store(tmp / "runs.sqlite");
    std::int64_t run = 0;
    {
        RunWriter writer(store, {testing::MinimalMetadataJson("live"), "name: live\n", ""});
        run = writer.RunId();
        std::vector<std::int32_t> ranges(361, 3000);
        ranges[180] = 0;
        const std::vector<std::uint8_t> telegram = {0x02, 0x80, 0xD6, 0x02, 0xB0, 0x69, 0x41};
        writer.AppendScan(0.5, ranges, telegram);
        writer.AppendEvent(0.6, "smoke_on", "generator 1 at 40 %");
        writer.AppendEvent(0.9, "clip", "z clipped to 6.0 m");
        writer.SetCondition("visibility_m", "14.2");
        writer.Close("completed");
    }
    const StoredScans scans = store.Scans(run);
    ASSERT_EQ(scans.table.Scans(), 1u);
    EXPECT_EQ(scans.table.ranges[180], 0);
    EXPECT_EQ(scans.table.ranges[0], 3000);
    EXPECT_EQ(scans.telegrams[0],
              (std::vector<std::uint8_t>{0x02, 0x80, 0xD6, 0x02, 0xB0, 0x69, 0x41}));
    const auto events = store.Events(run);
    ASSERT_EQ(events.size(), 2u);
    EXPECT_EQ(events[0].kind, "smoke_on");
    EXPECT_EQ(events[1].text, "z clipped to 6.0 m");
    EXPECT_EQ(store.Conditions(run).at(0),
              (std::pair<std::string, std::string>{"visibility_m", "14.2"}));
    EXPECT_EQ(store.Documents(run).experiment_text, "name: live\n");
    EXPECT_EQ(store.Summary(run).status, "completed");
}

TEST(StoreRoundTrip, WriterRefusesTimesThatDoNotIncreaseAndRowsOfTheWrongLength) {
    TempDir tmp("store-writer-refuses");
    RunStore store(tmp / "runs.sqlite");
    RunWriter writer(store, {testing::MinimalMetadataJson("refuses"), "", ""});
    GantrySample sample;
    sample.t = 1.0;
    writer.AppendGantry(sample);
    EXPECT_THROW(writer.AppendGantry(sample), Error);
    const std::vector<std::int32_t> short_row(360, 1);
    EXPECT_THROW(writer.AppendScan(0.1, short_row, {}), Error);
}

}  // namespace
}  // namespace sistr::store
