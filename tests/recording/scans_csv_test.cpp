#include "sistr/recording/scans_csv.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

std::string Header(int beams) {
    std::string h = "t";
    for (int b = 0; b < beams; ++b) h += ",r" + std::to_string(b);
    return h + "\n";
}

std::string ErrorOf(const std::string& content, int beams) {
    const sistr::testing::TempDir dir("scans-bad");
    const auto file = dir.Write("scans.csv", content);
    try {
        ReadScansCsv(file, beams);
    } catch (const Error& e) {
        return e.what();
    }
    return "";
}

// Conformance: scans that an independent implementation of the spec wrote.
TEST(ScansCsv, ReadsTheIndependentImplementationsScans) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-characterisation-3m/scans.csv");
    const ScanTable table = ReadScansCsv(
        sistr::testing::SharedPath("examples/independent/null-characterisation-3m/scans.csv"), 361);
    ASSERT_EQ(table.Scans(), 500u);
    // The board 3 m ahead of the middle beam reads about 3000 mm.
    EXPECT_NEAR(table.Row(0)[180], 3000, 60);
}

TEST(ScansCsv, RoundTripsByteForByte) {
    const sistr::testing::TempDir dir("scans-rt");
    const std::vector<std::int32_t> a{0, 1, 8183, 70000};
    const std::vector<std::uint16_t> b{5, 6, 7, 8};
    {
        ScansCsvWriter writer(dir / "scans.csv", 4);
        writer.Append(0.0266666, a);
        writer.Append(0.0533333, b);
        EXPECT_THROW(writer.Append(0.01, a), Error);
        EXPECT_THROW(writer.Append(0.1, std::vector<std::int32_t>{1, 2}), Error);
    }
    std::ifstream in(dir / "scans.csv");
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_EQ(text, "t,r0,r1,r2,r3\n0.0266666,0,1,8183,70000\n0.0533333,5,6,7,8\n");
    const ScanTable table = ReadScansCsv(dir / "scans.csv", 4);
    EXPECT_EQ(table.Row(0)[3], 70000);
    EXPECT_DOUBLE_EQ(table.t[1], 0.0533333);
}

TEST(ScansCsv, AHeaderForAnotherBeamCountSaysWhatWasExpected) {
    const std::string e = ErrorOf(Header(3) + "0,1,2,3\n", 361);
    EXPECT_NE(e.find("line 1: header has 4 columns"), std::string::npos) << e;
    EXPECT_NE(e.find("361 beams"), std::string::npos) << e;
}

TEST(ScansCsv, AShortRowNamesItsLine) {
    const std::string e = ErrorOf(Header(3) + "0,1,2,3\n0.1,1,2\n", 3);
    EXPECT_NE(e.find("line 3: 3 fields, expected 4"), std::string::npos) << e;
}

TEST(ScansCsv, ARangeThatIsNotAnIntegerNamesLineAndColumn) {
    EXPECT_NE(ErrorOf(Header(3) + "0,1,2.5,3\n", 3).find("line 2, column r1: '2.5'"),
              std::string::npos);
    EXPECT_NE(ErrorOf(Header(3) + "0,1,-2,3\n", 3).find("line 2, column r1: '-2'"),
              std::string::npos);
}

TEST(ScansCsv, NanTimesAndTimesThatDoNotIncreaseAreRefused) {
    EXPECT_NE(ErrorOf(Header(2) + "nan,1,2\n", 2).find("line 2, column t"), std::string::npos);
    EXPECT_NE(ErrorOf(Header(2) + "0.2,1,2\n0.1,1,2\n", 2)
                  .find("line 3, column t: time 0.1 does not increase"),
              std::string::npos);
}

}  // namespace
}  // namespace sistr::recording
