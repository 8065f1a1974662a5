// A diagnosis file that is not what DiagnosisJson writes is refused with a message naming the
// file and the field (a JSON pointer) and saying what was there and what was expected; nothing
// the Diagnosis has no place for is dropped without a word.
#include <gtest/gtest.h>

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "error_message.hpp"
#include "sample_diagnosis.hpp"
#include "sistr/diagnose/diagnosis.hpp"
#include "temp_dir.hpp"

namespace sistr::diagnose {
namespace {

using Json = nlohmann::ordered_json;

// The message ReadDiagnosisJson gives for the sample diagnosis' JSON as `change` leaves it, with
// the file's path replaced by "FILE".
std::string ReadErrorAfter(const std::function<void(Json&)>& change) {
    const sistr::testing::TempDir dir("diagnosis_json_errors");
    Json json = Json::parse(DiagnosisJson(testing::SampleDiagnosis()));
    change(json);
    const std::string file = dir.Write("d.json", json.dump(2)).string();
    std::string message = sistr::testing::ErrorMessageOf([&] { ReadDiagnosisJson(file); });
    if (message.rfind(file, 0) == 0) message.replace(0, file.size(), "FILE");
    return message;
}

std::string ReadErrorOfText(const std::string& text) {
    const sistr::testing::TempDir dir("diagnosis_json_text");
    const std::string file = dir.Write("d.json", text).string();
    std::string message = sistr::testing::ErrorMessageOf([&] { ReadDiagnosisJson(file); });
    if (message.rfind(file, 0) == 0) message.replace(0, file.size(), "FILE");
    return message;
}

TEST(DiagnosisJsonErrors, AMissingFieldIsNamedByItsPointer) {
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][1]["params"].erase("bias_m"); }),
              "FILE: /effects/1/params/bias_m is missing");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["regions"][1].erase("what"); }),
              "FILE: /regions/1/what is missing");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][0]["after"].erase("gantry"); }),
              "FILE: /effects/0/after/gantry is missing");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j.erase("unexplained"); }),
              "FILE: /unexplained is missing");
}

TEST(DiagnosisJsonErrors, AValueOfTheWrongTypeIsNamedWithWhatWasThereAndWhatWasExpected) {
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][1]["params"]["bias_m"] = "0.3"; }),
              "FILE: /effects/1/params/bias_m is \"0.3\", expected a number");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][0]["params"]["beam0"] = 122.5; }),
              "FILE: /effects/0/params/beam0 is 122.5, expected a whole number");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["mismatch"] = 1; }),
              "FILE: /mismatch is 1, expected true or false");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["baseline"]["gantry"]["n"] = -3; }),
              "FILE: /baseline/gantry/n is -3, expected a whole number >= 0");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["regions"] = Json::object(); }),
              "FILE: /regions is {}, expected a list");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][3]["stderr"]["roll"] = true; }),
              "FILE: /effects/3/stderr/roll is true, expected a number");
}

TEST(DiagnosisJsonErrors, ANameOutsideTheTablesIsRefusedListingTheAcceptedNames) {
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][0]["name"] = "smoke"; }),
              "FILE: /effects/0/name is \"smoke\", expected one of obscurant, "
              "downwash_clearing, range_bias, range_scale, warmup_drift, noise_level, "
              "mount_misalignment, pose_latency, mixed_pixels, servo_lag, velocity_limit, "
              "stiction, empirical");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["regions"][0]["channel"] = "lidar"; }),
              "FILE: /regions/0/channel is \"lidar\", expected one of scans, gantry");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][2]["params"]["axis"] = "w"; }),
              "FILE: /effects/2/params/axis is \"w\", expected one of x, y, z, roll, pitch, yaw");
}

TEST(DiagnosisJsonErrors, AnotherFormatIsRefused) {
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["format"] = "sistr-diagnosis/2"; }),
              "FILE: /format is \"sistr-diagnosis/2\", expected \"sistr-diagnosis/1\"");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j.erase("format"); }), "FILE: /format is missing");
}

TEST(DiagnosisJsonErrors, AFileThatIsNotJsonOrNotAnObjectIsRefused) {
    EXPECT_EQ(ReadErrorOfText("{\"format\": ").rfind("FILE: not JSON: ", 0), 0U);
    EXPECT_EQ(ReadErrorOfText("[1, 2]"),
              "FILE: the document is of type array, expected an object (sistr-diagnosis/1)");
    const std::string missing = "/nonexistent/sistr/diagnosis.json";
    EXPECT_EQ(sistr::testing::ErrorMessageOf([&] { ReadDiagnosisJson(missing); }),
              missing + ": cannot open");
}

// Spec 6.1: the empirical effect's variable and form, and the correlates of an unexplained region.
TEST(DiagnosisJsonErrors, ABadCorrelateOrEmpiricalTermIsNamedWithWhatWasExpected) {
    // effects/5 is the sample's empirical effect, unexplained/0 its scans region.
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][5]["params"]["variable"] = "beams"; }),
              "FILE: /effects/5/params/variable is \"beams\", expected one of range_m, beam, "
              "time_s, speed_mps, x, y, z, roll, pitch, yaw, incidence_deg");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][5]["params"]["form"] = 4; }),
              "FILE: /effects/5/params/form is 4, expected a string");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][5]["params"].erase("form"); }),
              "FILE: /effects/5/params/form is missing");
    EXPECT_EQ(
        ReadErrorAfter([](Json& j) { j["effects"][5]["params"]["explained_fraction"] = 1.5; }),
        "FILE: /effects/5/params/explained_fraction is 1.5, expected a fraction of the "
        "residual variance in [0, 1]");
    EXPECT_EQ(
        ReadErrorAfter([](Json& j) { j["unexplained"][0]["correlates"][1]["variable"] = "range"; }),
        "FILE: /unexplained/0/correlates/1/variable is \"range\", expected one of range_m, "
        "beam, time_s, speed_mps, x, y, z, roll, pitch, yaw, incidence_deg");
    EXPECT_EQ(ReadErrorAfter([](Json& j) {
                  j["unexplained"][0]["correlates"][0]["explained_fraction"] = -0.1;
              }),
              "FILE: /unexplained/0/correlates/0/explained_fraction is -0.1, expected a fraction "
              "of the residual variance in [0, 1]");
    EXPECT_EQ(ReadErrorAfter([](Json& j) {
                  j["unexplained"][0]["correlates"][0].erase("explained_fraction");
              }),
              "FILE: /unexplained/0/correlates/0/explained_fraction is missing");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["unexplained"][0]["correlates"] = Json::object(); }),
              "FILE: /unexplained/0/correlates is {}, expected a list");
}

TEST(DiagnosisJsonErrors, AKeyTheDiagnosisHasNoPlaceForIsRefusedNotDropped) {
    // The Pearson correlations diagnose wrote before spec 6.1 are not the correlates.
    EXPECT_EQ(
        ReadErrorAfter(
            [](Json& j) { j["unexplained"][0]["correlations"] = Json::parse(R"({"beam": 0.2})"); }),
        "FILE: /unexplained/0/correlations is not a key of a sistr diagnosis here; expected only "
        "channel, t0, t1, beam0, beam1, axis, what, correlates");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["unexplained"][0]["correlates"][0]["r"] = 0.2; }),
              "FILE: /unexplained/0/correlates/0/r is not a key of a sistr diagnosis here; "
              "expected only variable, explained_fraction");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][1]["params"]["form"] = "spline"; }),
              "FILE: /effects/1/params/form is not a key of a sistr diagnosis here; expected "
              "only bias_m");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][2]["params"].erase("axis"); }),
              "FILE: /effects/2/params/axis is missing");
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["comment/note"] = "x"; }),
              "FILE: /comment~1note is not a key of a sistr diagnosis here; expected only "
              "format, mismatch, baseline, regions, effects, unexplained, timing_s");
}

TEST(DiagnosisJsonErrors, AnEffectsRegionMustIndexRegions) {
    EXPECT_EQ(ReadErrorAfter([](Json& j) { j["effects"][0]["region"] = 2; }),
              "FILE: /effects/0/region is 2, expected null or the index of one of the 2 entries "
              "of /regions");
}

}  // namespace
}  // namespace sistr::diagnose
