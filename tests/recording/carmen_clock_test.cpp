// The clock borrowed from a timed log of the same run (carmen_clock.hpp): on the public CSAIL
// pair of logs, and on small logs whose every time is known.
#include "sistr/recording/carmen_clock.hpp"

#include <gtest/gtest.h>

#include "error_message.hpp"
#include "shared_material.hpp"
#include "sistr/recording/carmen_import.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

std::filesystem::path LmsPublicLog(const std::string& file) {
    return sistr::testing::TestData("lms-public/" + file);
}

// A 180-beam FLASER line whose ranges are base + i / 100 m, at pose (x, 0, 0), logged at `time`.
std::string Flaser(double base, double x, const std::string& time) {
    std::string line = "FLASER 180";
    for (int i = 0; i < 180; ++i) line.append(" ").append(std::to_string(base + i / 100.0));
    for (int twice = 0; twice < 2; ++twice)
        line.append(" ").append(std::to_string(x)).append(" 0 0");
    return line.append(" ").append(time).append(" host ").append(time).append("\n");
}

std::string Odom(double x, const std::string& time) {
    return std::string("ODOM ")
        .append(std::to_string(x))
        .append(" 1 0 0 0 0 ")
        .append(time)
        .append(" host ")
        .append(time)
        .append("\n");
}

TEST(CarmenClock, CsailCorrectedTakesTheTimesOfItsScansInFlirtsLog) {
    const CarmenLog corrected = ReadCarmenLog(LmsPublicLog("mit-csail/csail-corrected.log.gz"));
    const CarmenLog timed = ReadCarmenLog(LmsPublicLog("mit-csail/mit-cscail.log"));
    const CarmenRecording rec = ConvertCarmenLog(corrected, {.clock_from = &timed});
    ASSERT_TRUE(rec.clock);
    const ClockAnchors& clock = *rec.clock;
    // 234 of the 406 scans, the first and the last among them, found by a separate Python match
    // of the two files' texts (docs/mapping.md): their ipc_timestamps in mit-cscail.log.
    ASSERT_EQ(clock.anchors.size(), 234u);
    EXPECT_EQ(clock.ambiguous, 0u);
    EXPECT_EQ(clock.anchors.front().record, corrected.lasers.front().record);
    EXPECT_EQ(clock.anchors.back().record, corrected.lasers.back().record);
    EXPECT_NEAR(clock.anchors.front().ipc_timestamp_s, 1134864642.914187, 1e-6);
    EXPECT_NEAR(clock.anchors.back().ipc_timestamp_s, 1134865038.743188, 1e-6);
    EXPECT_NEAR(clock.SecondsPerRecord(), 395.829001 / 2260.0, 1e-6);  // over records 62..2322
    // Table V of Kuemmerle et al. 2009: CSAIL is 424 s long; FLIRT's log spans 410 s.
    EXPECT_GT(rec.scans.t.back() - rec.scans.t.front(), 390.0);
    EXPECT_LT(rec.scans.t.back() - rec.scans.t.front(), 424.0);
    const double origin = clock.IpcTime(0);
    for (const ClockAnchor& a : clock.anchors) {
        std::size_t scan = 0;
        while (corrected.lasers[scan].record != a.record) ++scan;
        ASSERT_NEAR(rec.scans.t[scan], a.ipc_timestamp_s - origin, 1e-6) << "line " << a.line;
    }
    for (std::size_t i = 1; i < rec.gantry.size(); ++i)
        ASSERT_GT(rec.gantry[i].t, rec.gantry[i - 1].t);
    EXPECT_NE(rec.metadata.unknown_json.find("\"clock_from\":\"mit-cscail.log\""),
              std::string::npos);
    EXPECT_NE(rec.metadata.unknown_json.find("\"clock_anchors\":234"), std::string::npos);
}

TEST(CarmenClock, RecordsBetweenAnchorsAreLinearInRecordIndexAndBeyondThemAtTheMeanRate) {
    const testing::TempDir dir("carmen-clock");
    // Untimed (every time 0): scan A, two odometry lines, B, odometry, C, D; records 0..6.
    const auto untimed = dir.Write(
        "untimed.log", Flaser(1, 0, "0") + Odom(0.1, "0") + Odom(0.2, "0") + Flaser(2, 0.3, "0") +
                           Odom(0.4, "0") + Flaser(3, 0.5, "0") + Flaser(4, 0.6, "0"));
    // Timed: A at 100 s, C at 103 s, and a scan of neither.
    const auto timed = dir.Write(
        "timed.log", Flaser(1, 0, "100.0") + Flaser(9, 0, "101.0") + Flaser(3, 0, "103.0"));
    const CarmenLog log = ReadCarmenLog(untimed);
    const CarmenLog clock_log = ReadCarmenLog(timed);
    const CarmenRecording rec = ConvertCarmenLog(log, {.clock_from = &clock_log});
    ASSERT_EQ(rec.clock->anchors.size(), 2u);
    EXPECT_DOUBLE_EQ(rec.clock->SecondsPerRecord(), 0.6);  // 3 s over records 0..5
    ASSERT_EQ(rec.scans.Scans(), 4u);
    EXPECT_NEAR(rec.scans.t[0], 0.0, 1e-9);
    EXPECT_NEAR(rec.scans.t[1], 1.8, 1e-9);  // record 3
    EXPECT_NEAR(rec.scans.t[2], 3.0, 1e-9);  // record 5: C's own time
    EXPECT_NEAR(rec.scans.t[3], 3.6, 1e-9);  // record 6: after the last anchor, at the mean rate
    ASSERT_EQ(rec.gantry.size(), 3u);
    EXPECT_NEAR(rec.gantry[0].t, 0.6, 1e-9);
    EXPECT_NEAR(rec.gantry[1].t, 1.2, 1e-9);
    EXPECT_NEAR(rec.gantry[2].t, 2.4, 1e-9);
    // Without the borrowed clock the same log is on the synthetic one.
    EXPECT_NEAR(ConvertCarmenLog(log).scans.t[1], 0.3, 1e-9);
}

TEST(CarmenClock, ARepeatedScanIsLeftOutAsAmbiguous) {
    const testing::TempDir dir("carmen-clock-repeat");
    const auto untimed =
        dir.Write("untimed.log", Flaser(1, 0, "0") + Flaser(2, 1, "0") + Flaser(3, 2, "0") +
                                     Flaser(3, 3, "0") + Flaser(5, 4, "0"));
    // B twice in the timed log, C twice in the untimed one: neither says which copy is which.
    const auto timed =
        dir.Write("timed.log", Flaser(1, 0, "10") + Flaser(2, 0, "11") + Flaser(2, 0, "12") +
                                   Flaser(3, 0, "13") + Flaser(5, 0, "14"));
    const ClockAnchors anchors = MatchClockAnchors(ReadCarmenLog(untimed), ReadCarmenLog(timed));
    EXPECT_EQ(anchors.ambiguous, 3u);
    ASSERT_EQ(anchors.anchors.size(), 2u);
    EXPECT_DOUBLE_EQ(anchors.anchors[0].ipc_timestamp_s, 10.0);
    EXPECT_DOUBLE_EQ(anchors.anchors[1].ipc_timestamp_s, 14.0);
    EXPECT_EQ(anchors.anchors[1].line, 5u);
    EXPECT_EQ(anchors.anchors[1].timed_line, 5u);
}

TEST(CarmenClock, LogsThatAreNotOneRunAreErrorsNamingFilesAndLines) {
    const testing::TempDir dir("carmen-clock-bad");
    const CarmenLog untimed = ReadCarmenLog(
        dir.Write("untimed.log", Flaser(1, 0, "0") + Flaser(2, 1, "0") + Flaser(3, 2, "0")));
    const CarmenLog one_match =
        ReadCarmenLog(dir.Write("one.log", Flaser(1, 0, "10") + Flaser(7, 0, "11")));
    std::string error = testing::ErrorMessageOf([&] { MatchClockAnchors(untimed, one_match); });
    EXPECT_NE(error.find("untimed.log: 1 of its 3 scans are identical to one scan of"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("nothing to set the clock by"), std::string::npos) << error;

    const CarmenLog backwards =
        ReadCarmenLog(dir.Write("backwards.log", Flaser(3, 0, "10") + Flaser(1, 0, "11")));
    error = testing::ErrorMessageOf([&] { MatchClockAnchors(untimed, backwards); });
    EXPECT_NE(error.find("untimed.log line 3 is the scan of"), std::string::npos) << error;
    EXPECT_NE(error.find("backwards.log line 1 (t = 10.000000 s), not later than line 1's (line 2"),
              std::string::npos)
        << error;

    // A log with a clock of its own keeps it.
    const CarmenLog own = ReadCarmenLog(
        dir.Write("own.log", Flaser(1, 0, "5") + Flaser(2, 1, "6") + Flaser(3, 2, "7")));
    const CarmenLog other =
        ReadCarmenLog(dir.Write("t.log", Flaser(1, 0, "10") + Flaser(3, 0, "12")));
    error = testing::ErrorMessageOf([&] { ConvertCarmenLog(own, {.clock_from = &other}); });
    EXPECT_NE(error.find("own.log: has its own clock (3 distinct scan timestamps); a clock from "),
              std::string::npos)
        << error;
}

}  // namespace
}  // namespace sistr::recording
