#pragma once
// ../shared is the team's contract material: the independent recording checker
// (tools/check-recording.py) and recordings written by an independent implementation of the
// spec (examples/independent). CI lays it beside the project; a clone of the project alone has
// none. Conformance tests against it skip by name, with the reason, where it is absent; tests of
// the project's own behaviour read the project's own data (tests/data, tests/regression).
#include <filesystem>
#include <string>

namespace sistr::testing {

// SISTR_SHARED_DIR / relative.
std::filesystem::path SharedPath(const std::string& relative);

// Empty when SharedPath(relative) exists, else why a conformance test cannot run.
std::string SharedMissing(const std::string& relative);

// tests/data/RELATIVE: data the project's own tests read (tests/data/*/PROVENANCE.md).
std::filesystem::path TestData(const std::string& relative);

}  // namespace sistr::testing

// First statement of a conformance test: skips it, saying why, when ../shared lacks `relative`.
#define SISTR_SKIP_WITHOUT_SHARED(relative)                                                 \
    if (const std::string sistr_shared_missing = ::sistr::testing::SharedMissing(relative); \
        !sistr_shared_missing.empty())                                                      \
    GTEST_SKIP() << sistr_shared_missing
