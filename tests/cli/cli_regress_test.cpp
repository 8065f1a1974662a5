// `sistr regress` against the project's stored rig logs (tests/regression).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

const std::filesystem::path kStored = std::filesystem::path(SISTR_SOURCE_DIR) / "tests/regression";

TEST(CliRegress, TheStoredLogsAgreeWithTheirExpectedResults) {
    const CommandResult regress = RunSistr({"regress", kStored.string()});
    EXPECT_EQ(regress.status, 0) << regress.out << regress.err;
    EXPECT_NE(regress.out.find("3 recordings, 54 checks, 0 regressions, 0 problems"),
              std::string::npos)
        << regress.out;
}

TEST(CliRegress, AShiftedRangeIsARegressionNamedInTheTable) {
    const TempDir dir("regress");
    std::filesystem::copy(kStored / "smoke", dir / "smoke",
                          std::filesystem::copy_options::recursive);
    // Move every stored smoke range 1 cm further: the mean must come out 1 cm off.
    const auto scans = dir / "smoke/scans.csv";
    std::ifstream in(scans);
    std::string header, line, out;
    std::getline(in, header);
    out = header + "\n";
    while (std::getline(in, line)) {
        std::stringstream fields(line);
        std::string field;
        std::getline(fields, field, ',');
        out += field;
        while (std::getline(fields, field, ',')) {
            out += ',';  // appended apart: GCC 12 warns falsely (-Wrestrict) on "," + std::string
            out += std::to_string(std::stoi(field) == 0 ? 0 : std::stoi(field) + 10);
        }
        out += "\n";
    }
    in.close();
    std::ofstream(scans) << out;
    const CommandResult regress = RunSistr({"regress", (dir / "smoke").string()});
    EXPECT_EQ(regress.status, 1);
    EXPECT_NE(regress.out.find("range mean_m"), std::string::npos) << regress.out;
    EXPECT_NE(regress.out.find("REGRESSION"), std::string::npos) << regress.out;
    EXPECT_EQ(regress.out.find("range sd_m"), std::string::npos) << "the spread did not change:\n"
                                                                 << regress.out;
}

TEST(CliRegress, ARecordingWithoutExpectedResultsIsAProblemUntilBlessed) {
    const TempDir dir("regress-bless");
    std::filesystem::copy(kStored / "clear", dir / "clear",
                          std::filesystem::copy_options::recursive);
    std::filesystem::remove(dir / "clear/expected.json");
    const CommandResult before = RunSistr({"regress", dir.Path().string()});
    EXPECT_EQ(before.status, 1);
    EXPECT_NE(before.out.find("expected.json: missing"), std::string::npos) << before.out;
    EXPECT_EQ(RunSistr({"regress", dir.Path().string(), "--bless"}).status, 0);
    EXPECT_EQ(RunSistr({"regress", dir.Path().string()}).status, 0);
}

// An expected.json that parses but lacks a field, or has one of the wrong type, or a number
// beyond a double: that file is named as a problem (exit 1) and the other recordings compared.
TEST(CliRegress, ABrokenExpectedFileIsAProblemNamingItNotACrash) {
    const TempDir dir("regress-broken");
    for (const char* name : {"clear", "smoke"}) {
        std::filesystem::copy(kStored / name, dir / name, std::filesystem::copy_options::recursive);
    }
    nlohmann::json expected;
    std::ifstream(dir / "clear/expected.json") >> expected;
    const std::vector<std::pair<std::string, std::string>> broken = {
        {"missing field",
         [&] {
             auto e = expected;
             e["results"].erase("tracking");
             return e.dump();
         }()},
        {"wrong type",
         [&] {
             auto e = expected;
             e["tolerances"]["count"] = "many";
             return e.dump();
         }()},
        {"results not an object",
         [&] {
             auto e = expected;
             e["results"] = 3;
             return e.dump();
         }()},
        {"format a number",
         [&] {
             auto e = expected;
             e["format"] = 1;
             return e.dump();
         }()},
        {"number too large", "{\"format\": 1e99999}"},
    };
    for (const auto& [what, text] : broken) {
        std::ofstream(dir / "clear/expected.json") << text;
        const CommandResult regress = RunSistr({"regress", dir.Path().string(), "--all"});
        EXPECT_EQ(regress.status, 1) << what << "\n" << regress.out << regress.err;
        EXPECT_NE(regress.out.find("clear/expected.json"), std::string::npos) << what << "\n"
                                                                              << regress.out;
        EXPECT_NE(regress.out.find("smoke"), std::string::npos)
            << what << ": the other recording is still compared\n"
            << regress.out;
    }
}

}  // namespace
}  // namespace sistr::testing
