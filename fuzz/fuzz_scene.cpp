// libFuzzer target: the scene reader (spec section 4) on untrusted JSON. A bad scene must be a
// sistr::Error naming what is wrong; any other exception, or a crash, is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sistr/core/error.hpp"
#include "sistr/recording/scene.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    try {
        const sistr::recording::Scene scene = sistr::recording::ParseScene(text, "fuzz/scene.json");
        // A scene that was accepted must write out and read back.
        (void)sistr::recording::ParseScene(sistr::recording::SceneToJson(scene), "round-trip");
    } catch (const sistr::Error&) {
    }
    return 0;
}
