// The one CSV path: numbers read back to the same double, text quoted only where it must be, and
// a write the disk refuses is an error naming the file.
#include "sistr/recording/csv_writer.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <random>
#include <sstream>

#include "file_text.hpp"
#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::recording {
namespace {

using sistr::testing::FileText;
using sistr::testing::TempDir;

TEST(CsvWriter, EveryNumberReadsBackToTheSameDouble) {
    TempDir dir("csv");
    std::mt19937_64 random(20);
    std::uniform_real_distribution<double> exponent(-12.0, 12.0);
    std::vector<double> values;
    for (int i = 0; i < 1000; ++i) values.push_back(std::pow(10.0, exponent(random)) - 0.5);
    values.push_back(1.0 / 3.0);
    values.push_back(-0.0);
    {
        CsvWriter csv(dir / "n.csv", "v");
        for (double v : values) csv.Write(CsvRow().Number(v));
        csv.Close();
    }
    std::istringstream lines(FileText(dir / "n.csv"));
    std::string line;
    std::getline(lines, line);
    EXPECT_EQ(line, "v");
    for (double v : values) {
        ASSERT_TRUE(std::getline(lines, line));
        double back = 0.0;
        std::from_chars(line.data(), line.data() + line.size(), back);
        EXPECT_EQ(back, v) << line;
        EXPECT_EQ(std::signbit(back), std::signbit(v)) << line;
    }
}

TEST(CsvWriter, TextIsQuotedOnlyWhenItHoldsACommaAQuoteOrALineBreak) {
    TempDir dir("csv");
    CsvWriter csv(dir / "t.csv", "a,b,c,d");
    csv.Write(CsvRow().Text("plain").Text("a,b").Text("say \"hi\"").Integer(-3));
    csv.Close();
    EXPECT_EQ(FileText(dir / "t.csv"), "a,b,c,d\nplain,\"a,b\",\"say \"\"hi\"\"\",-3\n");
}

TEST(CsvWriter, AFullDiskIsAnErrorNamingTheFile) {
    if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full on this machine";
    CsvWriter csv("/dev/full", "t");
    try {
        for (int i = 0; i < 100000; ++i) csv.Write(CsvRow().Number(i));
        csv.Close();
        FAIL() << "writing to /dev/full succeeded";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("/dev/full: write failed"), std::string::npos)
            << e.what();
    }
}

}  // namespace
}  // namespace sistr::recording
