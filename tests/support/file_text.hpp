#pragma once
// A whole file as text, for tests that compare what a writer wrote; "" when it cannot be read,
// so a missing file fails the comparison rather than the test's set-up.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace sistr::testing {

inline std::string FileText(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

}  // namespace sistr::testing
