// The CARMEN reader against the public LMS logs of tests/data/lms-public: record counts and
// no-return counts as their upstream provenance gives them (PROVENANCE.md there), counted
// independently of this code.
#include "sistr/recording/carmen_log.hpp"

#include <gtest/gtest.h>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"
#include "sistr/recording/carmen_import.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

std::filesystem::path Public(const std::string& file) {
    return sistr::testing::TestData("lms-public/" + file);
}

struct PublicLog {
    const char* file;
    CarmenLaserKind kind;
    std::size_t lasers;
    std::size_t beams;
    std::size_t odom_lines;    // PROVENANCE's ODOM count: raw stream plus one artefact per FLASER
    const char* skipped_type;  // NEFF after every FLASER, VERTEX2 before every ROBOTLASER1
    std::size_t no_return;     // PROVENANCE: readings at 81.83 / 81.91, or ACES' 50.00 clip
};

constexpr CarmenLaserKind kF = CarmenLaserKind::kFlaser;
constexpr CarmenLaserKind kR = CarmenLaserKind::kRobotLaser1;
const PublicLog kPublicLogs[] = {
    {"intel-lab/intel-corrected.log.gz", kF, 910, 180, 14541, "NEFF", 4172},
    {"aces/aces-corrected.log.gz", kF, 440, 180, 7814, "NEFF", 620},
    {"mit-csail/csail-corrected.log.gz", kF, 406, 361, 2394, "NEFF", 3907},
    {"fr079/freiburg-079-corrected.log.gz", kF, 4791, 360, 9725, "NEFF", 36004},
    {"freiburg-campus/freiburg-campus-corrected.log.gz", kF, 2008, 360, 17691, "NEFF",
     184330 + 2704},
    {"intel-lab/intel-lab.log", kR, 2672, 180, 0, "VERTEX2", 10677},
    {"mit-csail/mit-cscail.log", kR, 1051, 361, 0, "VERTEX2", 10649},
    {"fr079/fr079.log", kR, 1464, 360, 0, "VERTEX2", 10528},
};

TEST(CarmenLog, EveryPublicLogHasTheRecordCountsItsProvenanceStates) {
    for (const PublicLog& expected : kPublicLogs) {
        SCOPED_TRACE(expected.file);
        const CarmenLog log = ReadCarmenLog(Public(expected.file));
        ASSERT_EQ(log.lasers.size(), expected.lasers);
        EXPECT_EQ(log.lasers.front().kind, expected.kind);
        EXPECT_EQ(log.lasers.front().ranges_m.size(), expected.beams);
        EXPECT_EQ(log.odometry.size() + log.gfs2log_artefacts, expected.odom_lines);
        EXPECT_EQ(log.gfs2log_artefacts, expected.kind == kF ? expected.lasers : 0u);
        EXPECT_EQ(log.skipped.at(expected.skipped_type), expected.lasers);
    }
}

TEST(CarmenLog, EveryPublicLogConvertsWithTheNoReturnCountItsProvenanceStates) {
    for (const PublicLog& expected : kPublicLogs) {
        SCOPED_TRACE(expected.file);
        const CarmenRecording rec = ConvertCarmenLog(ReadCarmenLog(Public(expected.file)));
        EXPECT_EQ(rec.no_return_beams, expected.no_return);
        EXPECT_EQ(rec.metadata.sensor.BeamCount(), static_cast<int>(expected.beams));
        EXPECT_EQ(rec.scans.Scans(), expected.lasers);
        for (std::size_t i = 1; i < rec.scans.Scans(); ++i) {
            ASSERT_GT(rec.scans.t[i], rec.scans.t[i - 1]) << "scan " << i;
        }
        for (std::size_t i = 1; i < rec.gantry.size(); ++i) {
            ASSERT_GT(rec.gantry[i].t, rec.gantry[i - 1].t) << "gantry row " << i;
        }
    }
}

TEST(CarmenLog, Fr079ReadsTheLaserOffsetAndTheRelationsClock) {
    const CarmenRecording rec = ConvertCarmenLog(ReadCarmenLog(Public("fr079/fr079.log")));
    // PROVENANCE: ipc_timestamp 1211.520 .. 2265.940; the laser sits 4 cm behind the robot.
    EXPECT_NEAR(rec.scans.t.back() - rec.scans.t.front(), 2265.940 - 1211.520, 1e-3);
    EXPECT_NEAR(rec.metadata.sensor.mount[Axis::kX], -0.04, 1e-5);
    EXPECT_NE(rec.metadata.unknown_json.find("\"clock_origin_s\":1211.52"), std::string::npos)
        << rec.metadata.unknown_json;
}

// A FLASER log of n beams whose ranges are r_i = 1 + i / 100 m, beside two ODOM lines.
std::string FlaserLog(int n, const std::string& flaser_time = "1.5") {
    std::string log = "# comment\nPARAM robot_frontlaser_offset 0.0 nohost 0\n";
    log.append("ODOM 0 0 0 0 0 0 1.0 pippo 1.0\nFLASER ").append(std::to_string(n));
    for (int i = 0; i < n; ++i) log.append(" ").append(std::to_string(1.0 + i / 100.0));
    log.append(" 1 2 0.5 1 2 0.5 ").append(flaser_time).append(" pippo ").append(flaser_time);
    log.append("\nODOM 1 2 0.5 0 0 0 0 pippo 0\nNEFF 12\nODOM 0.1 0 0 0 0 0 2.0 pippo 2.0\n");
    return log;
}

TEST(CarmenLog, RecordingBeamsLandOnTheCarmenBearingsForEveryBeamCount) {
    for (int n : {180, 181, 360, 361}) {
        SCOPED_TRACE(n);
        const testing::TempDir dir("carmen-beams");
        const CarmenRecording rec =
            ConvertCarmenLog(ReadCarmenLog(dir.Write("a.log", FlaserLog(n))));
        const SensorInfo& sensor = rec.metadata.sensor;
        ASSERT_EQ(sensor.BeamCount(), n);
        const double res = n <= 181 ? M_PI / 180.0 : M_PI / 360.0;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d d_c = sensor.mount.Rotation() * sensor.BeamDirection(i);
            const double bearing = -M_PI / 2.0 + i * res;  // the CARMEN FLASER convention
            EXPECT_NEAR(d_c.x(), std::cos(bearing), 1e-12);
            EXPECT_NEAR(d_c.y(), std::sin(bearing), 1e-12);
            EXPECT_NEAR(d_c.z(), 0.0, 1e-12);
        }
        EXPECT_EQ(rec.scans.Row(0)[0], 100);
        EXPECT_EQ(rec.scans.Row(0)[static_cast<std::size_t>(n - 1)], 100 + n - 1);
    }
}

TEST(CarmenLog, TheGfs2logOdometryAfterAFlaserIsDroppedAndTimesStartAtTheFirstRecord) {
    const testing::TempDir dir("carmen-artefact");
    const CarmenLog log = ReadCarmenLog(dir.Write("a.log", FlaserLog(180)));
    EXPECT_EQ(log.gfs2log_artefacts, 1u);
    ASSERT_EQ(log.odometry.size(), 2u);
    EXPECT_EQ(log.skipped.at("#"), 1u);
    EXPECT_EQ(log.skipped.at("PARAM"), 1u);
    const CarmenRecording rec = ConvertCarmenLog(log);
    ASSERT_EQ(rec.gantry.size(), 2u);
    EXPECT_DOUBLE_EQ(rec.gantry[0].t, 0.0);
    EXPECT_DOUBLE_EQ(rec.gantry[1].t, 1.0);
    EXPECT_DOUBLE_EQ(rec.gantry[1].encoder[Axis::kX], 0.1);
    EXPECT_DOUBLE_EQ(rec.scans.t[0], 0.5);
    EXPECT_DOUBLE_EQ(rec.reference_poses[0].pose.theta, 0.5);
}

TEST(CarmenLog, EqualOdometryTimesAreSpreadByOneMicrosecondInRecordOrder) {
    const testing::TempDir dir("carmen-ties");
    std::string text = FlaserLog(180);
    text += "ODOM 0.2 0 0 0 0 0 2.0 pippo 2.0\nODOM 0.3 0 0 0 0 0 1.9 pippo 1.9\n";
    const CarmenRecording rec = ConvertCarmenLog(ReadCarmenLog(dir.Write("a.log", text)));
    ASSERT_EQ(rec.gantry.size(), 4u);
    EXPECT_DOUBLE_EQ(rec.gantry[1].encoder[Axis::kX], 0.3);  // 1.9 s sorts before 2.0 s
    EXPECT_NEAR(rec.gantry[2].t, 1.0, 1e-12);
    EXPECT_NEAR(rec.gantry[3].t, 1.0 + 1e-6, 1e-12);
    EXPECT_DOUBLE_EQ(rec.gantry[3].encoder[Axis::kX], 0.2);
}

std::string CarmenErrorOf(const std::string& text) {
    const testing::TempDir dir("carmen-bad");
    try {
        ReadCarmenLog(dir.Write("bad.log", text));
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

TEST(CarmenLog, AFlaserWithTooFewFieldsIsAnErrorNamingFileLineAndCounts) {
    std::string text = FlaserLog(180);
    const std::size_t end = text.find(" 1 2 0.5 1 2 0.5");
    text.erase(end - 18, 18);  // the last two ranges, " 2.780000 2.790000"
    const std::string error = CarmenErrorOf(text);
    EXPECT_NE(error.find("bad.log line 4: FLASER with 180 ranges has "), std::string::npos)
        << error;
    EXPECT_NE(error.find("fields, expected 191"), std::string::npos) << error;
}

TEST(CarmenLog, ANonNumberIsAnErrorNamingTheField) {
    std::string text = FlaserLog(180);
    const std::size_t r11 = text.find("1.100000");
    text.replace(r11, 8, "abc");
    EXPECT_NE(
        CarmenErrorOf(text).find("bad.log line 4: FLASER field 12 (r_11): 'abc' is not a number"),
        std::string::npos)
        << CarmenErrorOf(text);
    EXPECT_NE(CarmenErrorOf("ODOM 0 0 x 0 0 0 1 h 1\n").find("line 1: ODOM field 3 (theta)"),
              std::string::npos);
    EXPECT_NE(
        CarmenErrorOf("ODOM 0 0 0 0 0 1 h 1\n").find("line 1: ODOM has 9 fields, expected 10"),
        std::string::npos);
}

}  // namespace
}  // namespace sistr::recording
