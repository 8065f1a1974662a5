// libFuzzer target: the YAML experiment and campaign loaders on untrusted text. The file sits in
// a directory with the project's two scenes beside it (copied there once, by the first run), so
// inputs that name `scene: urban.json` or `sheet.json` reach the sections behind the scene, and
// with the base experiment of the example campaign.
#include <cstddef>
#include <cstdint>
#include <filesystem>

#include "fuzz_input_file.hpp"
#include "sistr/core/error.hpp"
#include "sistr/experiments/campaign.hpp"
#include "sistr/experiments/experiment.hpp"

namespace {

void PlaceScenes() {
    const std::filesystem::path scenes = SISTR_SOURCE_DIR "/experiments/scenes";
    const auto dir = sistr::fuzz::FuzzDirectory();
    std::filesystem::copy_file(scenes / "sistr_mock_urban.json", dir / "urban.json",
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::copy_file(scenes / "characterisation_sheet.json", dir / "sheet.json",
                               std::filesystem::copy_options::overwrite_existing);
    // The base experiment the example campaign (smoke_sweep.yaml) names.
    std::filesystem::copy_file(
        SISTR_SOURCE_DIR "/fuzz/corpus/fuzz_experiment_yaml/characterisation_smoke.yaml",
        dir / "characterisation_smoke.yaml", std::filesystem::copy_options::overwrite_existing);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const bool placed = (PlaceScenes(), true);
    (void)placed;
    const auto file = sistr::fuzz::WriteInput("experiment.yaml", data, size);
    try {
        if (sistr::experiments::IsCampaignFile(file)) {
            (void)sistr::experiments::LoadCampaign(file);
        } else {
            (void)sistr::experiments::LoadExperiment(file);
        }
    } catch (const sistr::Error&) {
    }
    return 0;
}
