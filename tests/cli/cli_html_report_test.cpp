// `sistr report` writes report.html: every figure embedded, the files beside it, and a page
// that headless Chromium (Debian's chromium, installed by scripts/setup.sh) renders with no
// console message and every image loaded.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <iterator>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

constexpr const char* kChromium = "/usr/bin/chromium";
// The project's stored rig logs (tests/regression): a characterisation and a pass over the scene.
const std::vector<std::string> kRuns = {"regress-clear", "regress-sweep"};

std::string Slurp(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<std::string> Split(const std::string& line, char sep) {
    std::vector<std::string> out;
    std::stringstream in(line);
    for (std::string f; std::getline(in, f, sep);) out.push_back(f);
    return out;
}

// RFC 4648 base64, decoded independently of the report's encoder.
std::string DecodeBase64(const std::string& text) {
    const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    unsigned buffer = 0;
    int bits = 0;
    for (char c : text) {
        if (c == '=') break;
        const auto v = alphabet.find(c);
        if (v == std::string::npos) return "";
        buffer = (buffer << 6) | static_cast<unsigned>(v);
        bits += 6;
        if (bits >= 8) {
            bits -= 8;
            out += static_cast<char>((buffer >> bits) & 0xffu);
        }
    }
    return out;
}

// One report of both recordings, written once for the tests of this file.
class HtmlReport : public ::testing::Test {
  protected:
    static void SetUpTestSuite() {
        dir_ = new TempDir("html-report");
        const CommandResult r = RunSistr({"report", StoredLog("clear").string(),
                                          StoredLog("sweep").string(), "--out", Out().string()});
        ASSERT_EQ(r.status, 0) << r.out << r.err;
    }
    static void TearDownTestSuite() { delete dir_; }
    static std::filesystem::path Out() { return dir_->Path() / "report"; }

    struct Browser {
        CommandResult result;
        std::vector<std::string> console;  // every console message Chromium logged
    };
    // Chromium as this machine runs it headless (docs/reports.md), with a new profile each time.
    static Browser RunChromium(const std::vector<std::string>& args) {
        static int profiles = 0;
        const auto profile = dir_->Path() / ("profile-" + std::to_string(profiles++));
        std::vector<std::string> argv = {kChromium,
                                         "--headless",
                                         "--no-sandbox",
                                         "--disable-gpu",
                                         "--disable-quic",
                                         "--no-first-run",
                                         "--disable-background-networking",
                                         "--disable-component-update",
                                         "--disable-sync",
                                         "--user-data-dir=" + profile.string(),
                                         "--enable-logging=stderr",
                                         "--v=0"};
        argv.insert(argv.end(), args.begin(), args.end());
        Browser b{RunCommand(argv, std::chrono::seconds(90)), {}};
        for (const std::string& line : Split(b.result.err, '\n')) {
            if (line.find(":CONSOLE") != std::string::npos) b.console.push_back(line);
        }
        return b;
    }
    // "loaded/total" of the page's images once it has loaded, from a copy of the page beside
    // it with a probe script added (the report itself has no script).
    static std::string LoadedImages(const std::filesystem::path& page) {
        std::string html = Slurp(page);
        const std::string probe =
            "<script>window.addEventListener('load',()=>{const i=[...document.images];"
            "document.body.setAttribute('data-images',i.filter(x=>x.complete&&x.naturalWidth>0)"
            ".length+'/'+i.length);});</script>";
        html.insert(html.rfind("</body>"), probe);
        const auto copy = page.parent_path() / ("probe-" + page.filename().string());
        std::ofstream(copy) << html;
        const Browser b =
            RunChromium({"--dump-dom", "--virtual-time-budget=5000", "file://" + copy.string()});
        std::filesystem::remove(copy);
        const std::string& dom = b.result.out;
        const std::string key = "data-images=\"";
        const std::size_t at = dom.find(key);
        if (at == std::string::npos) return "no probe result";
        return dom.substr(at + key.size(), dom.find('"', at + key.size()) - at - key.size());
    }
    static std::uintmax_t Screenshot(const std::filesystem::path& page, const std::string& name,
                                     Browser& browser) {
        const auto png = dir_->Path() / name;
        browser = RunChromium(
            {"--screenshot=" + png.string(), "--window-size=1200,2000", "file://" + page.string()});
        return std::filesystem::exists(png) ? std::filesystem::file_size(png) : 0;
    }
    static void SkipWithoutChromium() {
        if (!std::filesystem::exists(kChromium)) {
            GTEST_SKIP() << kChromium << " is absent: scripts/setup.sh installs Debian's chromium";
        }
    }
    static TempDir* dir_;
};
TempDir* HtmlReport::dir_ = nullptr;

TEST_F(HtmlReport, WritesThePageTheFiguresAndTheNumbersOfEveryRun) {
    EXPECT_EQ(PngSize(Out() / "range_histogram.png"), std::make_pair(1000, 620));
    for (const std::string& run : kRuns) {
        EXPECT_EQ(PngSize(Out() / ("tracking_" + run + ".png")), std::make_pair(1200, 1100)) << run;
        EXPECT_EQ(PngSize(Out() / ("range_time_" + run + ".png")), std::make_pair(1000, 700))
            << run;
        EXPECT_TRUE(std::filesystem::exists(Out() / ("tracking_" + run + ".csv"))) << run;
    }
    for (const char* file : {"report.html", "range_statistics.json", "range_statistics.csv"}) {
        EXPECT_TRUE(std::filesystem::exists(Out() / file)) << file;
    }
}

TEST_F(HtmlReport, EmbedsEveryFigureAsAPngDataUriIdenticalToTheFileBesideIt) {
    const std::string html = Slurp(Out() / "report.html");
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    std::size_t images = 0;
    for (std::size_t at = html.find("<img"); at != std::string::npos;
         at = html.find("<img", at + 1))
        ++images;
    const std::size_t figures = 1 + 2 * kRuns.size();
    EXPECT_EQ(images, figures);
    // Found by hand: std::regex recurses per character and would overflow on a figure's length.
    const std::string uri = "src=\"data:image/png;base64,";
    std::vector<std::string> decoded;
    for (std::size_t at = html.find(uri); at != std::string::npos; at = html.find(uri, at + 1)) {
        const std::size_t begin = at + uri.size();
        decoded.push_back(DecodeBase64(html.substr(begin, html.find('"', begin) - begin)));
    }
    ASSERT_EQ(decoded.size(), figures);
    std::vector<std::string> files = {Slurp(Out() / "range_histogram.png")};
    for (const std::string& run : kRuns) {
        files.push_back(Slurp(Out() / ("tracking_" + run + ".png")));
        files.push_back(Slurp(Out() / ("range_time_" + run + ".png")));
    }
    for (const std::string& png : decoded) {
        EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
        EXPECT_NE(std::find(files.begin(), files.end(), png), files.end())
            << "an embedded figure is no file";
    }
    EXPECT_EQ(html.find("src=\"http"), std::string::npos) << "no external resources";
    EXPECT_EQ(html.find("<script"), std::string::npos);
}

TEST_F(HtmlReport, TheStatisticsCsvAgreesWithTheJson) {
    std::ifstream json_in(Out() / "range_statistics.json");
    const auto json = nlohmann::json::parse(json_in)["runs"];
    std::ifstream csv(Out() / "range_statistics.csv");
    std::string line;
    std::getline(csv, line);
    EXPECT_EQ(
        line,
        "name,beam_first,beam_last,samples,returns,no_returns,no_return_fraction,mean_m,sd_m");
    std::size_t rows = 0;
    for (; std::getline(csv, line); ++rows) {
        ASSERT_LT(rows, json.size());
        const auto f = Split(line, ',');
        ASSERT_EQ(f.size(), 9u) << line;
        const auto& j = json[rows];
        EXPECT_EQ(f[0], j["name"].get<std::string>());
        EXPECT_EQ(std::stoi(f[1]), j["beams"][0].get<int>());
        EXPECT_EQ(std::stoi(f[2]), j["beams"][1].get<int>());
        EXPECT_EQ(std::stoul(f[3]), j["samples"].get<std::size_t>());
        EXPECT_EQ(std::stoul(f[4]), j["returns"].get<std::size_t>());
        EXPECT_EQ(std::stoul(f[5]), j["no_returns"].get<std::size_t>());
        EXPECT_DOUBLE_EQ(std::stod(f[6]), j["no_return_fraction"].get<double>());
        EXPECT_DOUBLE_EQ(std::stod(f[7]), j["mean_m"].get<double>());
        EXPECT_DOUBLE_EQ(std::stod(f[8]), j["sd_m"].get<double>());
    }
    EXPECT_EQ(rows, kRuns.size());
}

TEST_F(HtmlReport, TheTrackingCsvHoldsTheRmsOfEncoderMinusCommandedInMillimetres) {
    // Recomputed here from gantry.csv: columns 1-6 commanded, 7-12 encoder.
    std::ifstream gantry(StoredLog("clear") / "gantry.csv");
    std::string line;
    std::getline(gantry, line);
    std::array<double, 6> sum_sq{};
    double n = 0.0;
    for (; std::getline(gantry, line); n += 1.0) {
        const auto f = Split(line, ',');
        for (std::size_t a = 0; a < 6; ++a)
            sum_sq[a] += std::pow(std::stod(f[7 + a]) - std::stod(f[1 + a]), 2);
    }
    std::ifstream csv(Out() / "tracking_regress-clear.csv");
    std::getline(csv, line);
    EXPECT_EQ(line, "axis,unit,mean,rms,max_abs");
    const std::array<const char*, 6> names = {"x", "y", "z", "roll", "pitch", "yaw"};
    for (std::size_t a = 0; a < 6; ++a) {
        ASSERT_TRUE(std::getline(csv, line));
        const auto f = Split(line, ',');
        EXPECT_EQ(f[0], names[a]);
        EXPECT_EQ(f[1], a < 3 ? "mm" : "mrad");
        EXPECT_NEAR(std::stod(f[3]), 1000.0 * std::sqrt(sum_sq[a] / n), 1e-9) << names[a];
    }
}

TEST_F(HtmlReport, ShowsEachRunsConditionsFromItsRecording) {
    const std::string html = Slurp(Out() / "report.html");
    for (const std::string& run : kRuns)
        EXPECT_NE(html.find("Run " + run), std::string::npos) << run;
    EXPECT_NE(html.find("LMS200, 180.0 deg at 0.50 deg (361 beams)"), std::string::npos);
    EXPECT_NE(
        html.find("<th>n (returns)</th><th>mean (cm)</th><th>sd (cm)</th><th>no returns</th>"),
        std::string::npos);
}

TEST_F(HtmlReport, ChromiumRendersThePageWithoutConsoleMessagesAndWithEveryImage) {
    SkipWithoutChromium();
    Browser blank, page;
    const auto empty = dir_->Write("empty.html",
                                   "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
                                   "<title>empty</title></head><body></body></html>");
    const std::uintmax_t blank_size = Screenshot(empty, "blank.png", blank);
    const std::uintmax_t page_size = Screenshot(Out() / "report.html", "page.png", page);
    ASSERT_EQ(page.result.status, 0) << page.result.err;
    EXPECT_TRUE(page.console.empty()) << page.console.front();
    EXPECT_EQ(PngSize(dir_->Path() / "page.png"), std::make_pair(1200, 2000));
    ASSERT_GT(blank_size, 0u) << blank.result.err;
    // Figures and tables compress far worse than a white page.
    EXPECT_GT(page_size, 10 * blank_size)
        << "page " << page_size << " B, blank " << blank_size << " B";
    const std::string expected = std::to_string(1 + 2 * kRuns.size());
    EXPECT_EQ(LoadedImages(Out() / "report.html"), expected + "/" + expected);
}

// `sistr map`'s page (the section page `sistr lz` shares) passes the same browser check.
TEST_F(HtmlReport, ChromiumLoadsBothFiguresOfTheMapPage) {
    SkipWithoutChromium();
    const auto map = dir_->Path() / "map";
    const CommandResult r = RunSistr({"map", StoredLog("sweep").string(), "--out", map.string()});
    ASSERT_EQ(r.status, 0) << r.out << r.err;
    EXPECT_EQ(LoadedImages(map / "map.html"), "2/2");
}

TEST_F(HtmlReport, TheBrowserCheckCatchesAConsoleErrorAndAMissingImage) {
    SkipWithoutChromium();
    const auto bad = dir_->Write("bad.html",
                                 "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\">"
                                 "<title>bad</title></head><body><img src=\"missing.png\" alt=\"\">"
                                 "<script>console.error('broken')</script></body></html>");
    Browser browser;
    Screenshot(bad, "bad.png", browser);
    ASSERT_EQ(browser.console.size(), 1u) << browser.result.err;
    EXPECT_NE(browser.console[0].find("broken"), std::string::npos);
    EXPECT_EQ(LoadedImages(bad), "0/1");
}

}  // namespace
}  // namespace sistr::testing
