// A campaign's console: its runs listed and moved through their statuses, a new run's live view
// begun afresh, and its report directories served read-only, never a file outside them.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>
#include <utility>

#include "sistr/console/console_server.hpp"
#include "sistr/core/error.hpp"
#include "temp_dir.hpp"

namespace sistr::console {
namespace {

void WriteReportFile(const std::filesystem::path& file, const std::string& text) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << text;
}

CampaignProgress TwoListedRuns() {
    CampaignProgress campaign;
    campaign.name = "c";
    campaign.runs.push_back({"c-001", {{"obscurant", "{type: none}"}}, 1, "pending", false});
    campaign.runs.push_back({"c-002", {{"obscurant", "{type: none}"}}, 2, "pending", false});
    return campaign;
}

TEST(ConsoleCampaign, ServesOnlyFilesInsideAListedRunsReportDirectory) {
    const testing::TempDir dir("console-campaign-files");
    WriteReportFile(dir / "c-001" / "report" / "report.html", "<html>c-001</html>");
    WriteReportFile(dir / "c-001" / "recording.json", "{}");
    WriteReportFile(dir / "secret.txt", "not for the console");
    WriteReportFile(dir / "report" / "campaign.html", "<html>campaign</html>");
    // A symbolic link inside the report directory that leads out of it.
    std::filesystem::create_symlink(dir / "secret.txt", dir / "c-001" / "report" / "leak.txt");
    ConsoleConfig config;
    config.reports_root = dir.Path();
    ConsoleServer server(config);
    server.SetCampaign(TwoListedRuns());
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    client.set_url_encode(false);

    const auto report = client.Get("/runs/c-001/report/report.html");
    ASSERT_TRUE(report);
    EXPECT_EQ(report->status, 200);
    EXPECT_EQ(report->body, "<html>c-001</html>");
    EXPECT_EQ(report->get_header_value("Content-Type"), "text/html; charset=utf-8");
    const auto page = client.Get("/campaign/report/campaign.html");
    ASSERT_TRUE(page);
    EXPECT_EQ(page->body, "<html>campaign</html>");
    for (const char* escape :
         {"/runs/c-001/report/leak.txt", "/runs/c-001/report/../recording.json",
          "/runs/c-001/report/%2e%2e/recording.json", "/runs/c-001/report/..%2f..%2fsecret.txt",
          "/runs/c-001/report/.//report.html", "/campaign/report/../secret.txt",
          "/runs/c-002/report/report.html", "/runs/c-003/report/report.html"}) {
        const auto res = client.Get(escape);
        ASSERT_TRUE(res) << escape;
        EXPECT_EQ(res->status, 404) << escape;
        EXPECT_EQ(res->body.find("not for the console"), std::string::npos) << escape;
    }
}

// A browser accepts brotli, which httplib would run at quality 11: seconds of a core for a
// report, on the machine flying the next run (uncompressed_content.hpp). Every answer goes out as
// it is: no Content-Encoding, the file's own length and bytes.
TEST(ConsoleCampaign, AnswersABrowserThatAcceptsCompressionWithEveryFileAsItIs) {
    const testing::TempDir dir("console-campaign-uncompressed");
    std::string report = "<!DOCTYPE html><html>";
    for (int i = 0; i < 4000; ++i) report += "<tr><td>" + std::to_string(i) + "</td></tr>\n";
    report += "</html>";
    WriteReportFile(dir / "c-001" / "report" / "report.html", report);
    WriteReportFile(dir / "report" / "campaign.html", report + "<!-- campaign -->");
    ConsoleConfig config;
    config.reports_root = dir.Path();
    ConsoleServer server(config);
    server.SetCampaign(TwoListedRuns());
    server.Start();
    httplib::Client client("127.0.0.1", server.Port());
    const httplib::Headers browser = {{"Accept-Encoding", "gzip, deflate, br"}};

    for (const auto& [path, expected] :
         {std::pair<std::string, std::string>{"/runs/c-001/report/report.html", report},
          {"/campaign/report/campaign.html", report + "<!-- campaign -->"}}) {
        const auto res = client.Get(path, browser);
        ASSERT_TRUE(res) << path;
        EXPECT_EQ(res->status, 200) << path;
        EXPECT_FALSE(res->has_header("Content-Encoding"))
            << path << ": " << res->get_header_value("Content-Encoding");
        EXPECT_EQ(res->get_header_value("Content-Length"), std::to_string(expected.size())) << path;
        EXPECT_EQ(res->body, expected) << path;
    }
    for (const char* path : {"/", "/console.js", "/console.css", "/status", "/stop",
                             "/runs/c-001/report/missing.html"}) {
        const auto res = client.Get(path, browser);
        ASSERT_TRUE(res) << path;
        EXPECT_FALSE(res->has_header("Content-Encoding"))
            << path << ": " << res->get_header_value("Content-Encoding");
        EXPECT_EQ(res->get_header_value("Content-Length"), std::to_string(res->body.size()))
            << path;
    }
}

TEST(ConsoleCampaign, RunsMoveThroughTheirStatusesAndEachRunBeginsAFreshLiveView) {
    ConsoleServer server(ConsoleConfig{});
    server.SetCampaign(TwoListedRuns());
    server.Start();
    ConsoleFrame frame;
    frame.sample.t = 3.0;
    frame.total_s = 4.0;
    server.BeginRun("c-001", {});
    server.SetCampaignRun(0, "running", false);
    server.Publish(frame);
    httplib::Client client("127.0.0.1", server.Port());
    for (int i = 0; i < 100 && !server.Status().frame; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(10));  // one tick is 50 ms
    }
    ASSERT_TRUE(server.Status().frame.has_value());
    server.SetCampaignRun(0, "completed", true);
    server.BeginRun("c-002", {});
    server.SetCampaignRun(1, "running", false);

    const auto json = nlohmann::json::parse(client.Get("/status")->body);
    EXPECT_EQ(json["run"], "c-002");
    EXPECT_TRUE(json["t"].is_null());  // the first run's frame is not the second's
    const auto& runs = json["campaign"]["runs"];
    EXPECT_EQ(runs[0]["status"], "completed");
    EXPECT_EQ(runs[0]["report"], "/runs/c-001/report/report.html");
    EXPECT_EQ(runs[0]["seed"], 1);
    EXPECT_EQ(runs[0]["swept"]["obscurant"], "{type: none}");
    EXPECT_EQ(runs[1]["status"], "running");
    EXPECT_TRUE(runs[1]["report"].is_null());
    EXPECT_FALSE(json["campaign"]["ended"].get<bool>());
    EXPECT_TRUE(json["campaign"]["page"].is_null());

    server.EndCampaign(true);
    const auto ended = nlohmann::json::parse(client.Get("/status")->body);
    EXPECT_TRUE(ended["campaign"]["ended"].get<bool>());
    EXPECT_EQ(ended["campaign"]["page"], "/campaign/report/campaign.html");
    EXPECT_THROW(server.SetCampaignRun(2, "running", false), Error);
}

}  // namespace
}  // namespace sistr::console
