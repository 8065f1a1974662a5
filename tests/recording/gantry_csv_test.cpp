#include "sistr/recording/gantry_csv.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include "shared_material.hpp"
#include "sistr/core/error.hpp"

namespace sistr::recording {
namespace {

namespace fs = std::filesystem;

fs::path TempFile(const std::string& name) {
    return fs::temp_directory_path() /
           ("sistr-test-" + name + "-" + std::to_string(::getpid()) + ".csv");
}

std::string GantryCsvErrorOf(const std::string& content) {
    const fs::path file = TempFile("bad");
    std::ofstream(file) << content;
    try {
        ReadGantryCsv(file);
    } catch (const Error& e) {
        fs::remove(file);
        return e.what();
    }
    fs::remove(file);
    return "";
}

// Conformance: a gantry log that an independent implementation of the spec wrote.
TEST(GantryCsv, ReadsTheIndependentImplementationsGantryLog) {
    SISTR_SKIP_WITHOUT_SHARED("examples/independent/null-boxes-x/gantry.csv");
    const auto samples =
        ReadGantryCsv(sistr::testing::SharedPath("examples/independent/null-boxes-x/gantry.csv"));
    ASSERT_EQ(samples.size(), 3201u);
    EXPECT_DOUBLE_EQ(samples[0].commanded[Axis::kX], 0.4127);
    EXPECT_DOUBLE_EQ(samples[0].encoder[Axis::kY], 2.51895);
    EXPECT_DOUBLE_EQ(samples[1].t, 0.01);
}

TEST(GantryCsv, RoundTripsEveryDoubleExactly) {
    const fs::path file = TempFile("round-trip");
    GantrySample a{0.0, Pose::FromXyzRpy(0.1, 1.0 / 3.0, 2.1, 0, 1e-17, -M_PI),
                   Pose::FromXyzRpy(0.1000004, 2, 3, 4, 5, 6)};
    GantrySample b = a;
    b.t = 0.01;
    {
        GantryCsvWriter writer(file);
        writer.Append(a);
        writer.Append(b);
        EXPECT_THROW(writer.Append(a), Error);  // time does not increase
    }
    const auto back = ReadGantryCsv(file);
    ASSERT_EQ(back.size(), 2u);
    EXPECT_EQ(back[0].commanded, a.commanded);
    EXPECT_EQ(back[1].encoder, b.encoder);
    fs::remove(file);
}

// What is on disk at any moment (what a SIGKILL leaves) ends at a row's end: rows reach the
// kernel whole, never split where a stdio buffer happened to fill (4 KiB: 20-odd rows here).
TEST(GantryCsv, TheFileOnDiskEndsAtAWholeRowBetweenFlushes) {
    const fs::path file = TempFile("whole-rows");
    std::size_t rows_seen = 0;
    {
        GantryCsvWriter writer(file);
        GantrySample s{0.0, Pose::FromXyzRpy(0.1, 1.0 / 3.0, 2.1, 0, 1e-17, -M_PI),
                       Pose::FromXyzRpy(0.1000004, 2.0 / 3.0, 3, 4, 5, 6)};
        for (int i = 0; i < 2000; ++i) {
            s.t = 0.01 * i;
            writer.Append(s);
            if (i % 97 != 0) continue;
            std::ifstream in(file, std::ios::binary);
            const std::string bytes((std::istreambuf_iterator<char>(in)), {});
            ASSERT_FALSE(bytes.empty()) << "the header is flushed at once";
            ASSERT_EQ(bytes.back(), '\n') << "after " << i + 1 << " rows: " << bytes.size();
            rows_seen = static_cast<std::size_t>(std::count(bytes.begin(), bytes.end(), '\n'));
        }
    }
    EXPECT_GT(rows_seen, 100u);  // written without a Flush, once enough was buffered
    EXPECT_EQ(ReadGantryCsv(file).size(), 2000u);
    fs::remove(file);
}

TEST(GantryCsv, WrongHeaderIsNamed) {
    EXPECT_NE(GantryCsvErrorOf("t,x\n0,1\n").find("line 1: header"), std::string::npos);
}

TEST(GantryCsv, MissingFieldNamesTheLine) {
    const std::string header(kGantryHeader);
    const std::string e = GantryCsvErrorOf(header + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.01,1,2\n");
    EXPECT_NE(e.find("line 3: 3 fields, expected 13"), std::string::npos) << e;
}

TEST(GantryCsv, NotANumberNamesLineAndColumn) {
    const std::string header(kGantryHeader);
    const std::string e =
        GantryCsvErrorOf(header + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.01,0,0,0,0,0,0,0,x,0,0,0,0\n");
    EXPECT_NE(e.find("line 3, column enc_y: 'x' is not a number"), std::string::npos) << e;
}

TEST(GantryCsv, NanIsRefused) {
    const std::string header(kGantryHeader);
    const std::string e =
        GantryCsvErrorOf(header + "\n0,0,0,0,0,0,0,0,0,0,0,0,0\n0.01,0,0,nan,0,0,0,0,0,0,0,0,0\n");
    EXPECT_NE(e.find("column cmd_z"), std::string::npos) << e;
}

TEST(GantryCsv, TimesMustIncrease) {
    const std::string header(kGantryHeader);
    const std::string e =
        GantryCsvErrorOf(header + "\n0.5,0,0,0,0,0,0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0,0,0,0,0,0,0\n");
    EXPECT_NE(e.find("line 3, column t"), std::string::npos) << e;
}

}  // namespace
}  // namespace sistr::recording
