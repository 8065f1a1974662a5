// sistr diagnose on real recordings without a scene (issue 22, point 4): the public LMS logs'
// laser time offset against their odometry and mount yaw, from their own consistent maps, proved
// by concealment (a known latency added to the scans' stamps, a known yaw to the declared mount,
// recovered within 20 % and 0.2 deg) and by the agreement of each log's two halves.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "sistr/diagnose/odometry_calibration.hpp"
#include "sistr/recording/carmen_import.hpp"
#include "sistr/recording/carmen_log.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using diagnose::CalibrateRecording;
using diagnose::RecordingCalibration;

constexpr double kDegree = std::numbers::pi / 180.0;

// The imported log in memory, as `sistr import-carmen` writes it and ReadRecording reads it.
recording::Recording Imported(const std::string& log) {
    const recording::CarmenRecording carmen =
        recording::ConvertCarmenLog(recording::ReadCarmenLog(TestData("lms-public/" + log)));
    recording::Recording r;
    r.dir = log;
    r.metadata = carmen.metadata;
    r.gantry = carmen.gantry;
    r.has_scans = true;
    r.scans = carmen.scans;
    return r;
}

const recording::Recording& Aces() {
    static const recording::Recording r = Imported("aces/aces-corrected.log.gz");
    return r;
}
const recording::Recording& Csail() {
    static const recording::Recording r = Imported("mit-csail/csail-corrected.log.gz");
    return r;
}

recording::Recording Stamped(recording::Recording r, double latency_s) {
    for (double& t : r.scans.t) t += latency_s;  // spec: stamp = true time + latency
    return r;
}

recording::Recording Turned(recording::Recording r, double declared_yaw_error_rad) {
    r.metadata.sensor.mount[Axis::kYaw] += declared_yaw_error_rad;
    return r;
}

// The scans of [first, last) and the odometry around them.
recording::Recording Part(const recording::Recording& whole, std::size_t first, std::size_t last) {
    recording::Recording r = whole;
    r.scans.t.assign(whole.scans.t.begin() + static_cast<std::ptrdiff_t>(first),
                     whole.scans.t.begin() + static_cast<std::ptrdiff_t>(last));
    const std::size_t beams = static_cast<std::size_t>(whole.scans.beams);
    r.scans.ranges.assign(whole.scans.ranges.begin() + static_cast<std::ptrdiff_t>(first * beams),
                          whole.scans.ranges.begin() + static_cast<std::ptrdiff_t>(last * beams));
    r.gantry.clear();
    for (const GantrySample& s : whole.gantry) {
        if (s.t >= r.scans.t.front() - 1.0 && s.t <= r.scans.t.back() + 1.0) r.gantry.push_back(s);
    }
    return r;
}

void Print(const std::string& what, const RecordingCalibration& c) {
    std::cout << what << ": latency " << 1e3 * c.both.latency_s << " ms (se "
              << 1e3 * c.both.latency_se_s << "), mount yaw " << c.both.mount_yaw_rad / kDegree
              << " deg (se " << c.both.mount_yaw_se_rad / kDegree << "), " << c.map_rounds
              << " maps\n";
}

struct Concealment {
    const char* log;
    double latency_s;
    double yaw_deg;
};

class RealLogConcealment : public ::testing::TestWithParam<Concealment> {};

INSTANTIATE_TEST_SUITE_P(PublicLogs, RealLogConcealment,
                         ::testing::Values(Concealment{"Aces", 0.025, 0.0},
                                           Concealment{"Aces", 0.06, 1.2},
                                           Concealment{"Csail", 0.04, -0.7}),
                         [](const auto& info) {
                             return std::string(info.param.log) + "_" + std::to_string(info.index);
                         });

TEST_P(RealLogConcealment, RecoversTheHiddenLatencyWithinAFifthAndTheYawWithinAFifthOfADegree) {
    const Concealment& c = GetParam();
    const recording::Recording& original = std::string(c.log) == "Aces" ? Aces() : Csail();
    const RecordingCalibration own = CalibrateRecording(original);
    // The declared mount turned by -yaw: the true one is the declared turned by +yaw.
    const RecordingCalibration hidden =
        CalibrateRecording(Turned(Stamped(original, c.latency_s), -c.yaw_deg * kDegree));
    Print(std::string(c.log) + " as recorded", own);
    Print(std::string(c.log) + " concealed", hidden);
    const double latency = hidden.both.latency_s - own.both.latency_s;
    const double yaw = hidden.both.mount_yaw_rad - own.both.mount_yaw_rad;
    EXPECT_NEAR(latency, c.latency_s, 0.2 * c.latency_s);
    EXPECT_NEAR(yaw / kDegree, c.yaw_deg, 0.2);
}

// Each half mapped and calibrated alone: its estimates within two standard errors of the
// difference (sqrt(se_a^2 + se_b^2)) of the other half's.
TEST(RealLogHalves, AgreeOnTheLatencyAndTheMountYawWithinTheirStandardErrors) {
    for (const auto* whole : {&Aces(), &Csail()}) {
        const std::size_t n = whole->scans.t.size();
        const RecordingCalibration a = CalibrateRecording(Part(*whole, 0, n / 2));
        const RecordingCalibration b = CalibrateRecording(Part(*whole, n / 2, n));
        Print(whole->dir.string() + " first half", a);
        Print(whole->dir.string() + " second half", b);
        EXPECT_LE(std::abs(a.both.latency_s - b.both.latency_s),
                  2.0 * std::hypot(a.both.latency_se_s, b.both.latency_se_s))
            << whole->dir;
        EXPECT_LE(std::abs(a.both.mount_yaw_rad - b.both.mount_yaw_rad),
                  2.0 * std::hypot(a.both.mount_yaw_se_rad, b.both.mount_yaw_se_rad))
            << whole->dir;
        // Standard errors that say something: neither zero nor as large as the effects sought.
        for (const RecordingCalibration* half : {&a, &b}) {
            EXPECT_GT(half->both.latency_se_s, 1e-4);
            EXPECT_LT(half->both.latency_se_s, 0.02);
            EXPECT_GT(half->both.mount_yaw_se_rad, 1e-3 * kDegree);
            EXPECT_LT(half->both.mount_yaw_se_rad, 0.5 * kDegree);
        }
    }
}

TEST(DiagnoseWithoutAScene, NamesTheLatencyItFindsAndTheFileReadsBack) {
    const diagnose::Diagnosis d = diagnose::Diagnose(Aces(), {});
    ASSERT_TRUE(d.mismatch);
    ASSERT_FALSE(d.effects.empty());
    const diagnose::DiagnosedEffect& first = d.effects.front();
    ASSERT_EQ(diagnose::EffectOf(first.params), diagnose::Effect::kPoseLatency);
    const double latency = std::get<diagnose::PoseLatencyParams>(first.params).latency_s;
    EXPECT_GT(std::abs(latency), 3.0 * first.stderr_.at("latency_s"));
    EXPECT_LT(first.delta_bic, 0.0);
    EXPECT_LT(first.after.gantry.rms_m, d.baseline.gantry.rms_m);
    EXPECT_FALSE(d.baseline.has_scans);
    EXPECT_NE(first.explanation.find("without a scene"), std::string::npos);
    const TempDir dir("diagnose-without-scene");
    diagnose::WriteDiagnosisJson(d, dir / "d.json");
    EXPECT_EQ(diagnose::DiagnosisJson(diagnose::ReadDiagnosisJson(dir / "d.json")),
              diagnose::DiagnosisJson(d));
}

TEST(DiagnoseWithoutAScene, SaysWhyWhenItsReferenceCannotBeBuilt) {
    recording::Recording tilted = Aces();
    tilted.metadata.sensor.mount[Axis::kPitch] = std::numbers::pi / 2;  // looking down: 6-DOF
    try {
        diagnose::Diagnose(tilted, {});
        ADD_FAILURE() << "a 6-DOF recording without a scene was diagnosed";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("not level"), std::string::npos) << e.what();
    }
    try {
        diagnose::Diagnose(Part(Aces(), 0, 12), {});
        ADD_FAILURE() << "12 scans were diagnosed";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("at least 20 are needed"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sistr::testing
