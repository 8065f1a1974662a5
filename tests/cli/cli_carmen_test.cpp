// `sistr import-carmen` on the public LMS logs (tests/data/lms-public): recording/'s reader takes
// what it writes whole, with the scans and beams and the no-return beams (the LMS codes) counted
// here by a plain scan of the log's text. The independent checker reads one such import in
// cli_conformance_test.cpp.
#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <sstream>

#include "cli_support.hpp"
#include "sistr/recording/recording.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

std::filesystem::path Public(const std::string& file) { return TestData("lms-public/" + file); }

std::string Decompressed(const std::filesystem::path& file) {
    gzFile gz = gzopen(file.c_str(), "rb");
    std::string text;
    char buffer[1 << 16];
    int n = 0;
    while ((n = gzread(gz, buffer, sizeof(buffer))) > 0)
        text.append(buffer, static_cast<std::size_t>(n));
    gzclose(gz);
    return text;
}

struct CodeCount {
    std::size_t scans = 0;
    std::size_t beams = 0;
    std::size_t codes = 0;  // ranges printed as one of the codes
};

// The range fields are the n after FLASER's n or ROBOTLASER1's 8th field.
CodeCount CountCodes(const std::string& text,
                     const std::vector<std::string>& codes = {"81.83", "81.91"}) {
    CodeCount count;
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line)) {
        std::istringstream fields(line);
        std::string type, field;
        fields >> type;
        if (type != "FLASER" && type != "ROBOTLASER1") continue;
        if (type == "ROBOTLASER1") {
            for (int i = 0; i < 7; ++i) fields >> field;
        }
        std::size_t n = 0;
        fields >> n;
        for (std::size_t i = 0; i < n && fields >> field; ++i) {
            if (std::find(codes.begin(), codes.end(), field) != codes.end()) ++count.codes;
        }
        ++count.scans;
        count.beams = n;
    }
    return count;
}

std::size_t ZerosInScans(const std::filesystem::path& scans_csv) {
    std::ifstream in(scans_csv);
    std::string line, field;
    std::getline(in, line);
    std::size_t zeros = 0;
    while (std::getline(in, line)) {
        std::istringstream fields(line);
        std::getline(fields, field, ',');  // t
        while (std::getline(fields, field, ',')) zeros += field == "0";
    }
    return zeros;
}

void ExpectImportMatchesTheText(const std::string& file) {
    SCOPED_TRACE(file);
    const TempDir dir("carmen-import");
    const auto start = std::chrono::steady_clock::now();
    const CommandResult import =
        RunSistr({"import-carmen", Public(file).string(), "--out", (dir / "rec").string()});
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << "import-carmen " << file << ": " << seconds << " s\n";
    ASSERT_EQ(import.status, 0) << import.err;
    EXPECT_EQ(RecordingError(dir / "rec", true), "");
    const CodeCount expected = CountCodes(Decompressed(Public(file)));
    const recording::Recording rec = recording::ReadRecording(dir / "rec", {.need_scans = true});
    EXPECT_EQ(rec.scans.Scans(), expected.scans);
    EXPECT_EQ(static_cast<std::size_t>(rec.metadata.sensor.BeamCount()), expected.beams);
    EXPECT_EQ(ZerosInScans(dir / "rec/scans.csv"), expected.codes);
    EXPECT_TRUE(std::filesystem::exists(dir / "rec/carmen_poses.csv"));
}

TEST(CliCarmen, IntelCorrectedImportsToACheckedRecordingWithItsCodesAsNoReturn) {
    ExpectImportMatchesTheText("intel-lab/intel-corrected.log.gz");
}

TEST(CliCarmen, Fr079GraphLogImportsToACheckedRecordingWithItsCodesAsNoReturn) {
    ExpectImportMatchesTheText("fr079/fr079.log");
}

TEST(CliCarmen, EveryOtherPublicLogImportsToACheckedRecording) {
    for (const char* file :
         {"mit-csail/csail-corrected.log.gz", "fr079/freiburg-079-corrected.log.gz",
          "freiburg-campus/freiburg-campus-corrected.log.gz", "intel-lab/intel-lab.log",
          "mit-csail/mit-cscail.log"}) {
        ExpectImportMatchesTheText(file);
    }
}

TEST(CliCarmen, AcesClippedRangesBecomeNoReturn) {
    const TempDir dir("carmen-aces");
    const CommandResult import =
        RunSistr({"import-carmen", Public("aces/aces-corrected.log.gz").string(), "--out",
                  (dir / "rec").string()});
    ASSERT_EQ(import.status, 0) << import.err;
    EXPECT_EQ(RecordingError(dir / "rec", true), "");
    // PROVENANCE: 620 readings are exactly 50.00, printed "50".
    const std::size_t clipped =
        CountCodes(Decompressed(Public("aces/aces-corrected.log.gz")), {"50", "50.00"}).codes;
    EXPECT_EQ(clipped, 620u);
    EXPECT_EQ(ZerosInScans(dir / "rec/scans.csv"), clipped);
}

TEST(CliCarmen, CsailCorrectedTakesItsClockFromFlirtsLogOfTheSameRun) {
    const TempDir dir("carmen-clock");
    const CommandResult import = RunSistr(
        {"import-carmen", Public("mit-csail/csail-corrected.log.gz").string(), "--out",
         (dir / "rec").string(), "--clock-from", Public("mit-csail/mit-cscail.log").string()});
    ASSERT_EQ(import.status, 0) << import.err;
    EXPECT_NE(import.out.find("clock: 234 of 406 scans found in mit-cscail.log (0 ambiguous)"),
              std::string::npos)
        << import.out;
    EXPECT_EQ(RecordingError(dir / "rec", true), "");
    std::ifstream json(dir / "rec/recording.json");
    const std::string text((std::istreambuf_iterator<char>(json)), {});
    EXPECT_NE(text.find("\"time_source\": \"anchored:"), std::string::npos) << text;

    // intel-corrected has a clock of its own: borrowing one is an error, and nothing is written.
    const CommandResult own = RunSistr(
        {"import-carmen", Public("intel-lab/intel-corrected.log.gz").string(), "--out",
         (dir / "intel").string(), "--clock-from", Public("intel-lab/intel-lab.log").string()});
    EXPECT_EQ(own.status, 1);
    EXPECT_NE(own.err.find("intel-corrected.log.gz: has its own clock"), std::string::npos)
        << own.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "intel"));
}

std::string FlaserLine(std::size_t ranges) {
    std::string line = "FLASER 180";
    for (std::size_t i = 0; i < ranges; ++i) line += " 2.50";
    return line + " 0 0 0 0 0 0 3.0 pippo 3.0\n";
}

TEST(CliCarmen, AWrongFieldCountIsAnErrorNamingFileLineAndRecordAndWritesNothing) {
    const TempDir dir("carmen-bad");
    const auto log = dir.Write("bad.log", "ODOM 0 0 0 0 0 0 1 h 1\nODOM 0.1 0 0 0 0 0 2 h 2\n" +
                                              FlaserLine(180) + FlaserLine(178));
    const CommandResult import =
        RunSistr({"import-carmen", log.string(), "--out", (dir / "rec").string()});
    EXPECT_EQ(import.status, 1);
    EXPECT_NE(import.err.find(log.string() +
                              " line 4: FLASER with 180 ranges has 189 fields, expected 191"),
              std::string::npos)
        << import.err;
    EXPECT_FALSE(std::filesystem::exists(dir / "rec"));
    EXPECT_FALSE(std::filesystem::exists(dir / "rec.import-partial"));
}

TEST(CliCarmen, ANonNumberIsAnErrorNamingTheFieldAndAnExistingRecordingIsUntouched) {
    const TempDir dir("carmen-nan");
    std::string flaser = FlaserLine(180);
    flaser.replace(flaser.find("2.50", 40), 4, "abc");
    const auto log = dir.Write("bad.log", "ODOM 0 0 0 0 0 0 1 h 1\n" + flaser);
    std::filesystem::create_directory(dir / "rec");
    const CommandResult import =
        RunSistr({"import-carmen", log.string(), "--out", (dir / "rec").string()});
    EXPECT_EQ(import.status, 1);
    EXPECT_NE(import.err.find("line 2: FLASER field "), std::string::npos) << import.err;
    EXPECT_NE(import.err.find("'abc' is not a number"), std::string::npos) << import.err;
    EXPECT_TRUE(std::filesystem::is_empty(dir / "rec"));

    // A directory holding something is never written into.
    const auto kept = dir.Write("rec/keep.txt", "mine");
    const CommandResult again = RunSistr(
        {"import-carmen", Public("fr079/fr079.log").string(), "--out", (dir / "rec").string()});
    EXPECT_EQ(again.status, 1);
    EXPECT_NE(again.err.find("not an empty directory"), std::string::npos) << again.err;
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir / "rec"), {}), 1);
}

}  // namespace
}  // namespace sistr::testing
