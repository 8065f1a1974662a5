// sistr lms-emulator and sistr lms-log as a user runs them: two processes over TCP, a scans.csv.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "child_process.hpp"
#include "sistr/recording/csv_fields.hpp"
#include "temp_dir.hpp"

namespace {

TEST(LmsCli, LogsFiveScansFromTheStandaloneEmulatorToScansCsv) {
    sistr::testing::ChildProcess emulator({SISTR_CLI_PATH, "lms-emulator", "--tcp", "0"});
    const auto line = emulator.ReadLine(std::chrono::seconds(10));
    ASSERT_TRUE(line.has_value());
    const std::string prefix = "lms emulator: tcp ";
    ASSERT_EQ(line->rfind(prefix, 0), 0u) << *line;
    sistr::testing::TempDir dir("lms_cli");
    const std::string csv = (dir / "scans.csv").string();
    const auto result =
        sistr::testing::RunCommand({SISTR_CLI_PATH, "lms-log", "--tcp", line->substr(prefix.size()),
                                    "--scans", "5", "--out", csv});
    EXPECT_EQ(result.status, 0) << result.err;
    EXPECT_NE(result.out.find("5 scans, 0 dropped, 0 CRC failures"), std::string::npos)
        << result.out;
    std::ifstream in(csv);
    std::string header;
    std::getline(in, header);
    const auto columns = sistr::recording::SplitCsvLine(header);
    ASSERT_EQ(columns.size(), 362u);
    EXPECT_EQ(columns[0], "t");
    EXPECT_EQ(columns[361], "r360");
    int rows = 0;
    for (std::string row; std::getline(in, row); ++rows) {
        const auto fields = sistr::recording::SplitCsvLine(row);
        ASSERT_EQ(fields.size(), 362u);
        EXPECT_NEAR(std::stod(std::string(fields[1 + 180])), 2000.0, 60.0);  // floor 2 m below
        EXPECT_EQ(fields[1], "0");  // the beam at -90 deg never reaches it: no return
    }
    EXPECT_EQ(rows, 5);
    emulator.Signal(SIGTERM);
    EXPECT_EQ(emulator.Wait(std::chrono::seconds(10)), std::optional<int>(0));
}

}  // namespace
