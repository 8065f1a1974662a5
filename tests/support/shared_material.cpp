#include "shared_material.hpp"

namespace sistr::testing {

std::filesystem::path SharedPath(const std::string& relative) {
    return std::filesystem::path(SISTR_SHARED_DIR) / relative;
}

std::string SharedMissing(const std::string& relative) {
    const std::filesystem::path path = SharedPath(relative);
    if (std::filesystem::exists(path)) return "";
    return "conformance test against ../shared/" + relative +
           " (the team's contract material, laid " + "beside the project in CI): not found at " +
           path.string() + "; configure with -DSISTR_SHARED_DIR=PATH to run it";
}

std::filesystem::path TestData(const std::string& relative) {
    return std::filesystem::path(SISTR_SOURCE_DIR) / "tests/data" / relative;
}

}  // namespace sistr::testing
