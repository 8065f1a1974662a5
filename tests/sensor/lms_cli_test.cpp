// sistr lms-emulator and sistr lms-log as a user runs them: two processes over TCP, a scans.csv.
#include <gtest/gtest.h>

#include <cmath>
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

// The emulator's TCP address, from its first line.
std::string EmulatorAddress(sistr::testing::ChildProcess& emulator) {
    const auto line = emulator.ReadLine(std::chrono::seconds(10));
    const std::string prefix = "lms emulator: tcp ";
    if (!line || line->rfind(prefix, 0) != 0) return "";
    return line->substr(prefix.size());
}

struct CsvScans {
    std::size_t columns = 0;
    std::vector<std::vector<double>> rows;  // t, r0, r1, ...
};

CsvScans ReadCsv(const std::string& file) {
    CsvScans c;
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    c.columns = sistr::recording::SplitCsvLine(line).size();
    while (std::getline(in, line)) {
        std::vector<double> row;
        for (const auto f : sistr::recording::SplitCsvLine(line))
            row.push_back(std::stod(std::string(f)));
        c.rows.push_back(std::move(row));
    }
    return c;
}

// lms-log against a fresh standalone emulator (wall clock, 500000 baud) with `options`.
struct Logged {
    sistr::testing::CommandResult result;
    CsvScans scans;
};
Logged LogWith(const std::vector<std::string>& emulator_options,
               const std::vector<std::string>& options) {
    std::vector<std::string> emulator_args{SISTR_CLI_PATH, "lms-emulator", "--tcp", "0"};
    emulator_args.insert(emulator_args.end(), emulator_options.begin(), emulator_options.end());
    sistr::testing::ChildProcess emulator(emulator_args);
    const std::string address = EmulatorAddress(emulator);
    EXPECT_FALSE(address.empty());
    sistr::testing::TempDir dir("lms_cli_modes");
    const std::string csv = (dir / "scans.csv").string();
    std::vector<std::string> args{SISTR_CLI_PATH, "lms-log", "--tcp", address, "--out", csv};
    args.insert(args.end(), options.begin(), options.end());
    Logged logged{sistr::testing::RunCommand(args), ReadCsv(csv)};
    emulator.Signal(SIGTERM);
    EXPECT_EQ(emulator.Wait(std::chrono::seconds(10)), std::optional<int>(0));
    return logged;
}

TEST(LmsCli, LogsTheMeanOfFiveScansOfTheFloor) {
    const Logged r = LogWith({}, {"--scans", "3", "--mean", "5"});
    ASSERT_EQ(r.result.status, 0) << r.result.err;
    EXPECT_NE(r.result.out.find(", mean of 5 scans"), std::string::npos) << r.result.out;
    EXPECT_NE(r.result.out.find("3 scans, 0 dropped"), std::string::npos) << r.result.out;
    ASSERT_EQ(r.scans.columns, 362u);
    ASSERT_EQ(r.scans.rows.size(), 3u);
    for (std::size_t k = 0; k < r.scans.rows.size(); ++k) {
        const auto& row = r.scans.rows[k];
        // The floor 2 m below; one scan's noise (sd 11.1 mm in the demo source) shrinks by
        // sqrt(5) in a mean: 27 mm is 5.4 sd of the mean.
        EXPECT_NEAR(row[1 + 180], 2000.0, 27.0);
        // A mean is of 5 scans of two sweeps: 10 sweeps (0.133 s) apart.
        if (k > 0) {
            EXPECT_NEAR(row[0] - r.scans.rows[k - 1][0], 10.0 / 75.0, 1e-9);
        }
    }
}

TEST(LmsCli, LogsValues170To190AndRecordsTheOtherBeamsAsNoReturn) {
    const Logged r = LogWith({}, {"--scans", "4", "--subrange", "170-190"});
    ASSERT_EQ(r.result.status, 0) << r.result.err;
    EXPECT_NE(r.result.out.find(", values 170-190"), std::string::npos) << r.result.out;
    ASSERT_EQ(r.scans.rows.size(), 4u);
    for (const auto& row : r.scans.rows) {
        for (int b = 0; b < 361; ++b) {
            const double range = row[static_cast<std::size_t>(1 + b)];
            // Values 170..190 are beams 169..189, within 5 deg of straight down.
            if (b >= 169 && b <= 189) {
                EXPECT_NEAR(range, 2000.0, 60.0) << b;
            } else {
                EXPECT_EQ(range, 0.0) << b;
            }
        }
    }
}

// The demo floor 2 m below is 8.18 m away 75.9 deg off the axis: further out, in mm, the
// 8 m start mode says "above maximum" (recorded 0), the 32 m mode sends the range.
TEST(LmsCli, InThe32mMeasuringModeLogsTheFloorBeyond8mInMm) {
    const Logged far = LogWith({}, {"--scans", "3", "--measuring-mode", "32m"});
    ASSERT_EQ(far.result.status, 0) << far.result.err;
    EXPECT_NE(far.result.out.find("measuring mode 0x06 (32 m; field A, ranges to 32758 units)"),
              std::string::npos)
        << far.result.out;
    ASSERT_EQ(far.scans.rows.size(), 3u);
    const double deg = 3.14159265358979 / 180.0;
    for (const auto& row : far.scans.rows) {
        // Beam 20 is 80 deg off the axis: 2 m / cos 80 deg = 11.52 m; beam 10, 85 deg: 22.95 m.
        EXPECT_NEAR(row[1 + 20], 2000.0 / std::cos(80.0 * deg), 60.0);
        EXPECT_NEAR(row[1 + 10], 2000.0 / std::cos(85.0 * deg), 60.0);
        EXPECT_NEAR(row[1 + 350], 2000.0 / std::cos(85.0 * deg), 60.0);
        EXPECT_EQ(row[1 + 0], 0.0);  // 90 deg: parallel to the floor
    }
    const Logged eight = LogWith({}, {"--scans", "3", "--measuring-mode", "8m"});
    ASSERT_EQ(eight.result.status, 0) << eight.result.err;
    ASSERT_EQ(eight.scans.rows.size(), 3u);
    for (const auto& row : eight.scans.rows) {
        EXPECT_EQ(row[1 + 20], 0.0);
        EXPECT_NEAR(row[1 + 60], 2000.0 / std::cos(60.0 * deg), 60.0);
    }
}

// --request polls (30 01 / 36 / 37 / 3F, one reply each) instead of streaming: each row is a
// distinct scan of the floor, later than the one before.
TEST(LmsCli, PollsScansOnRequestInEachMeasuredValueMode) {
    for (const std::vector<std::string>& mode :
         std::vector<std::vector<std::string>>{{},
                                               {"--mean", "3"},
                                               {"--subrange", "170-190"},
                                               {"--mean", "3", "--subrange", "170-190"}}) {
        std::vector<std::string> options{"--scans", "4", "--request"};
        options.insert(options.end(), mode.begin(), mode.end());
        const Logged r = LogWith({}, options);
        ASSERT_EQ(r.result.status, 0) << r.result.err;
        EXPECT_NE(r.result.out.find(" on request, measuring mode"), std::string::npos)
            << r.result.out;
        EXPECT_NE(r.result.out.find("4 scans"), std::string::npos) << r.result.out;
        ASSERT_EQ(r.scans.rows.size(), 4u) << mode.size();
        for (std::size_t k = 0; k < r.scans.rows.size(); ++k) {
            const auto& row = r.scans.rows[k];
            EXPECT_NEAR(row[1 + 180], 2000.0, 60.0) << mode.size();
            if (k > 0) {
                EXPECT_GT(row[0], r.scans.rows[k - 1][0]) << mode.size();
            }
        }
    }
    const Logged partial = LogWith({"--variant", "100/0.25"},
                                   {"--variant", "100/0.25", "--request", "--partial-scans"});
    EXPECT_NE(partial.result.status, 0);
    EXPECT_NE(partial.result.err.find("partial scans are streamed only"), std::string::npos)
        << partial.result.err;
}

TEST(LmsCli, MergesQuarterDegreePartialScansWithoutADroppedScan) {
    const Logged r = LogWith({"--variant", "100/0.25"},
                             {"--variant", "100/0.25", "--scans", "8", "--partial-scans"});
    ASSERT_EQ(r.result.status, 0) << r.result.err;
    EXPECT_NE(r.result.out.find(", partial scans (merged)"), std::string::npos) << r.result.out;
    // A log that joins mid-scan waits for the next offset-0 sweep: no scan counts as dropped.
    EXPECT_NE(r.result.out.find("8 scans, 0 dropped"), std::string::npos) << r.result.out;
    ASSERT_EQ(r.scans.columns, 402u);
    ASSERT_EQ(r.scans.rows.size(), 8u);
    for (std::size_t k = 0; k < r.scans.rows.size(); ++k) {
        const auto& row = r.scans.rows[k];
        for (int b = 0; b < 401; ++b) {
            // Every beam, from each of the four interlaced sweeps, sees the floor 2 m below.
            const double angle = (b - 200) * 0.25 * M_PI / 180.0;
            EXPECT_NEAR(row[static_cast<std::size_t>(1 + b)], 2000.0 / std::cos(angle), 60.0) << b;
        }
        if (k > 0) {
            EXPECT_NEAR(row[0] - r.scans.rows[k - 1][0], 4.0 / 75.0, 1e-9);
        }
    }
}

}  // namespace
