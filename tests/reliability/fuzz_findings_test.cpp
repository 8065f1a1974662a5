// What the fuzz targets found (docs/reliability.md), kept as ordinary tests: each input is now
// refused with a sistr::Error naming the file and the field or line, not a library exception.
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "error_message.hpp"
#include "sistr/core/error.hpp"
#include "sistr/experiments/campaign.hpp"
#include "sistr/experiments/experiment.hpp"
#include "sistr/recording/recording_metadata.hpp"
#include "sistr/recording/scene.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

TEST(FuzzFindings, ARecordingNameThatIsNotAStringNamesTheField) {
    const std::string text = R"({"format": "sistr-recording/1", "name": {"model": "LMS200"},
        "sensor": {"fov_deg": 180, "res_deg": 0.5, "units": "mm", "max_range_m": 8,
                   "mount": {"xyz": [0, 0, 0], "rpy": [0, 0, 0]}}})";
    const std::string error =
        ErrorMessageOf([&] { recording::ParseRecordingMetadata(text, "r/recording.json"); });
    EXPECT_NE(error.find("r/recording.json: field 'name': expected a string"), std::string::npos)
        << error;
}

TEST(FuzzFindings, ANumberTooLargeForADoubleIsInvalidJsonNotACrash) {
    const std::string scene = R"({"format": "sistr-scene/1", "floor_z": 5E5555555555})";
    const std::string error = ErrorMessageOf([&] { recording::ParseScene(scene, "s.json"); });
    EXPECT_NE(error.find("s.json: not valid JSON"), std::string::npos) << error;
    const std::string meta = R"({"format": "sistr-recording/1", "x": 1E999999})";
    const std::string meta_error =
        ErrorMessageOf([&] { recording::ParseRecordingMetadata(meta, "m.json"); });
    EXPECT_NE(meta_error.find("m.json: not valid JSON"), std::string::npos) << meta_error;
}

TEST(FuzzFindings, AYamlKeyThatIsAListNamesTheLine) {
    const TempDir dir("fuzz-yaml-key");
    const auto file = dir.Write("e.yaml", "name: x\nkind: rig_sweep\n? [a, b]\n: c\n");
    const std::string error = ErrorMessageOf([&] { experiments::LoadExperiment(file); });
    EXPECT_NE(error.find("e.yaml:3"), std::string::npos) << error;
    EXPECT_NE(error.find("expected a plain key name"), std::string::npos) << error;
}

// A scene or base experiment whose name the OS refuses (longer than NAME_MAX): std::filesystem
// threw filesystem_error from is_regular_file (found in 143,000 executions of
// fuzz_experiment_yaml).
TEST(FuzzFindings, AFileNameTooLongForTheOsIsNoSuchFileNamingTheField) {
    const TempDir dir("fuzz-long-name");
    const std::string name(5000, 'a');
    const auto experiment =
        dir.Write("e.yaml", "name: x\nkind: rig_sweep\nscene: " + name + ".json\n");
    const std::string error = ErrorMessageOf([&] { experiments::LoadExperiment(experiment); });
    EXPECT_NE(error.find("e.yaml:3"), std::string::npos) << error.substr(0, 200);
    EXPECT_NE(error.find("no such file"), std::string::npos) << error.substr(0, 200);
    const auto campaign = dir.Write("c.yaml", "campaign: c\nexperiment: " + name +
                                                  ".yaml\nsweep: {key: seed, values: [1, 2]}\n");
    const std::string campaign_error = ErrorMessageOf([&] { experiments::LoadCampaign(campaign); });
    EXPECT_NE(campaign_error.find("no such file"), std::string::npos)
        << campaign_error.substr(0, 200);
}

}  // namespace
}  // namespace sistr::testing
