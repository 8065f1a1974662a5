// `sistr bench console` as a user runs it: the loop alone and watched by the console with its
// event streams attached, each client seen to receive events, the ratio printed against its goal.
// (The ratio itself is the benchmark's to report, not a test's to time: the machines are noisy.)
#include <gtest/gtest.h>

#include <algorithm>
#include <regex>
#include <string>

#include "cli_support.hpp"

namespace sistr::testing {
namespace {

TEST(CliBench, TheConsoleBenchRunsTheLoopWatchedByFourLiveClientsAndPrintsTheRatio) {
    const CommandResult r =
        RunCommand({SISTR_CLI_PATH, "bench", "console", "--transactions", "2000", "--rounds", "2"});
    ASSERT_EQ(r.status, 0) << r.err;
    static const std::regex kSummary(
        R"(with 4 /events clients over the loop alone: (\d+\.\d+) \(the median round's; goal >= )"
        R"(0\.95\); slowest client (\d+\.\d) events/s \(goal >= 10\))");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m, kSummary)) << r.out;
    EXPECT_GT(std::stod(m[1].str()), 0.0);
    // Every client was attached and read the stream while the loop ran: at least one event each
    // (a tick is 50 ms; a loop of 2000 transactions lasts a tenth of a second or more).
    EXPECT_GT(std::stod(m[2].str()), 0.0) << r.out;
    EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n'), 4)
        << r.out;  // header, 2 rounds, summary
}

TEST(CliBench, TheConsoleBenchRefusesAClientCountOutsideItsRange) {
    const CommandResult r = RunCommand({SISTR_CLI_PATH, "bench", "console", "--clients", "0"});
    EXPECT_NE(r.status, 0);
    EXPECT_NE(r.err.find("--clients"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace sistr::testing
