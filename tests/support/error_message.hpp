#pragma once
// The message of the sistr::Error that `run` throws, for tests of error text; a fixed string
// when it throws none, so a missing error fails the test's find().
#include <string>

#include "sistr/core/error.hpp"

namespace sistr::testing {

template <class Run>
std::string ErrorMessageOf(Run&& run) {
    try {
        run();
    } catch (const Error& e) {
        return e.what();
    }
    return "(no sistr::Error)";
}

}  // namespace sistr::testing
