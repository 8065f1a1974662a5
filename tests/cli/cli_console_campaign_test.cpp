// `sistr run CAMPAIGN --console`: one console for every run of a campaign, watched over loopback
// HTTP as an operator's browser would: each run's status as it moves, its report once written,
// the campaign's page at the end, and a Stop that ends the campaign.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

constexpr const char* kTwoRuns = R"(campaign: watched
experiment: sheet.yaml
sweep: {key: obscurant, values: [{type: none}, {type: uniform, visibility_m: 15}]}
seeds: [1]
repeat: 1
)";

constexpr const char* kThreeSeeds = R"(campaign: stopped
experiment: sheet.yaml
seeds: [1, 2, 3]
)";

// `sistr run CAMPAIGN --out OUT` on the wall clock with its console on a free port, kept 20 s
// after the campaign for the reports it links; the console's line, which must be loopback's.
std::optional<ConsoleLine> StartWatchedCampaign(const std::filesystem::path& campaign,
                                                const std::filesystem::path& out,
                                                std::unique_ptr<ChildProcess>& run) {
    run = std::make_unique<ChildProcess>(std::vector<std::string>{
        SISTR_CLI_PATH, "run", campaign.string(), "--out", out.string(), "--clock", "wall",
        "--no-store", "--console", "0", "--console-linger", "20"});
    auto console = ReadConsoleLine(*run);
    if (console && console->host != "127.0.0.1") return std::nullopt;
    return console;
}

std::optional<nlohmann::json> CampaignStatus(httplib::Client& client) {
    const auto res = client.Get("/status");
    if (!res || res->status != 200) return std::nullopt;
    return nlohmann::json::parse(res->body);
}

int HttpStatusOf(httplib::Client& client, const std::string& path) {
    const auto res = client.Get(path);
    return res ? res->status : -1;
}

TEST(CliConsoleCampaign, EveryRunMovesFromPendingToRunningToCompletedAndItsReportIsServed) {
    const TempDir dir("console-campaign");
    dir.Write("sheet.yaml", SheetExperimentYaml(0.5));
    const auto file = dir.Write("watched.yaml", kTwoRuns);
    const auto out = dir / "out";
    std::unique_ptr<ChildProcess> watched;
    const auto console = StartWatchedCampaign(file, out, watched);
    ChildProcess& run = *watched;
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);

    // Each run's statuses as the poller saw them, repeats folded.
    std::map<std::string, std::vector<std::string>> seen;
    std::optional<nlohmann::json> last;
    int report_while_flying = -1;
    std::string report_type;
    const auto deadline = std::chrono::steady_clock::now() + seconds(60);
    while (std::chrono::steady_clock::now() < deadline) {
        last = CampaignStatus(client);
        ASSERT_TRUE(last.has_value()) << "the console stopped answering before the campaign ended";
        const auto& campaign = (*last)["campaign"];
        ASSERT_TRUE(campaign.is_object()) << last->dump();
        for (const auto& r : campaign["runs"]) {
            auto& statuses = seen[r["name"].get<std::string>()];
            const std::string status = r["status"];
            if (statuses.empty() || statuses.back() != status) statuses.push_back(status);
        }
        // The first run's report, fetched while a later run flies.
        const auto& first = campaign["runs"][0];
        if (report_while_flying < 0 && !first["report"].is_null() && !campaign["ended"]) {
            EXPECT_EQ(first["report"], "/runs/watched-001/report/report.html");
            const auto res = client.Get(first["report"].get<std::string>());
            ASSERT_TRUE(res);
            report_while_flying = res->status;
            report_type = res->get_header_value("Content-Type");
            EXPECT_NE(res->body.find("<html"), std::string::npos);
        }
        if (campaign["ended"] && !campaign["page"].is_null()) break;
        std::this_thread::sleep_for(
            milliseconds(20));  // polling a live campaign, not synchronising
    }
    ASSERT_TRUE(last.has_value());
    const auto& campaign = (*last)["campaign"];
    ASSERT_TRUE(campaign["ended"].get<bool>()) << last->dump();
    EXPECT_EQ(campaign["name"], "watched");
    ASSERT_EQ(campaign["runs"].size(), 2u);
    EXPECT_EQ(campaign["runs"][1]["swept"]["obscurant"], "{type: uniform, visibility_m: 15}");
    EXPECT_EQ(campaign["runs"][1]["seed"], 1);
    // The second run was seen waiting, flying and done, in that order; the first at least flying
    // and done (the first poll may come after it began).
    EXPECT_EQ(seen["watched-002"], (std::vector<std::string>{"pending", "running", "completed"}));
    const auto& first_seen = seen["watched-001"];
    ASSERT_GE(first_seen.size(), 2u);
    EXPECT_EQ(first_seen[first_seen.size() - 2], "running");
    EXPECT_EQ(first_seen.back(), "completed");
    EXPECT_EQ(report_while_flying, 200);
    EXPECT_EQ(report_type, "text/html; charset=utf-8");

    const auto page = client.Get(campaign["page"].get<std::string>());
    ASSERT_TRUE(page);
    EXPECT_EQ(page->status, 200);
    EXPECT_EQ(page->body, ReadText(out / "report" / "campaign.html"));
    EXPECT_NE(page->body.find("visibility_m: 15}"), std::string::npos);  // the swept value
    // The run's other files are served, but nothing outside its report directory.
    EXPECT_EQ(HttpStatusOf(client, "/runs/watched-002/report/summary.txt"), 200);
    ASSERT_TRUE(std::filesystem::exists(out / "watched-001" / "recording.json"));
    client.set_url_encode(false);  // the paths go on the wire as written, %2e and all
    EXPECT_EQ(HttpStatusOf(client, "/runs/watched-001/report/../recording.json"), 404);
    EXPECT_EQ(HttpStatusOf(client, "/runs/watched-001/report/%2e%2e/recording.json"), 404);
    EXPECT_EQ(HttpStatusOf(client, "/runs/watched-001/report/..%2frecording.json"), 404);
    EXPECT_EQ(HttpStatusOf(client, "/campaign/report/%2e%2e/campaign.json"), 404);
    EXPECT_EQ(HttpStatusOf(client, "/runs/..%2fwatched-001/report/report.html"), 404);
    EXPECT_EQ(HttpStatusOf(client, "/runs/watched-009/report/report.html"), 404);

    run.Signal(SIGINT);  // ends the linger
    const auto exit_status = run.Wait(seconds(10));
    ASSERT_TRUE(exit_status.has_value());
    EXPECT_EQ(*exit_status, 0) << run.DrainStdout() << run.DrainStderr();
}

// The first of three runs (10 s holds) stopped through the console at `control` 0.3 s in: it ends
// `final_status`, stopped by the operator, the campaign exits `exit_status` and flies no other.
void StopTheFirstOfThreeRuns(const std::string& control, const std::string& final_status,
                             int exit_status) {
    const TempDir dir("console-campaign-" + final_status);
    dir.Write("sheet.yaml", SheetExperimentYaml(10.0));
    const auto file = dir.Write("stopped.yaml", kThreeSeeds);
    const auto out = dir / "out";
    std::unique_ptr<ChildProcess> watched;
    const auto console = StartWatchedCampaign(file, out, watched);
    ChildProcess& run = *watched;
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);

    const auto deadline = std::chrono::steady_clock::now() + seconds(30);
    bool flying = false;
    while (!flying && std::chrono::steady_clock::now() < deadline) {
        const auto status = CampaignStatus(client);
        ASSERT_TRUE(status.has_value());
        flying = (*status)["campaign"]["runs"][0]["status"] == "running" &&
                 !(*status)["t"].is_null() && (*status)["t"].get<double>() >= 0.3;
        std::this_thread::sleep_for(milliseconds(20));  // polling a live run, not synchronising
    }
    ASSERT_TRUE(flying);
    const auto stop = client.Post(control, {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);

    std::optional<nlohmann::json> last;
    while (std::chrono::steady_clock::now() < deadline) {
        last = CampaignStatus(client);
        ASSERT_TRUE(last.has_value());
        if ((*last)["campaign"]["ended"]) break;
        std::this_thread::sleep_for(milliseconds(20));
    }
    ASSERT_TRUE(last.has_value());
    const auto& runs = (*last)["campaign"]["runs"];
    ASSERT_TRUE((*last)["campaign"]["ended"].get<bool>()) << last->dump();
    ASSERT_EQ(runs.size(), 3u);
    EXPECT_EQ(runs[0]["status"], final_status);
    EXPECT_EQ(runs[1]["status"], "pending");
    EXPECT_EQ(runs[2]["status"], "pending");
    EXPECT_TRUE(runs[1]["report"].is_null());

    run.Signal(SIGINT);  // ends the linger
    const auto code = run.Wait(seconds(10));
    ASSERT_TRUE(code.has_value());
    EXPECT_EQ(*code, exit_status) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out / "stopped-001", "status"), final_status);
    EXPECT_EQ(RunField(out / "stopped-001", "stopped_by"), "operator");
    EXPECT_FALSE(std::filesystem::exists(out / "stopped-002"));
    EXPECT_FALSE(std::filesystem::exists(out / "stopped-003"));
    EXPECT_EQ(nlohmann::json::parse(ReadText(out / "campaign.json"))["runs"].size(), 1u);
}

TEST(CliConsoleCampaign, StopEndsTheRunInFlightStoppedByTheOperatorAndStartsNoOther) {
    StopTheFirstOfThreeRuns("/stop", "interrupted", 4);  // exit 4 as for Ctrl-C
}

TEST(CliConsoleCampaign, EStopEndsTheRunInFlightAsAnEmergencyStopAndStartsNoOther) {
    StopTheFirstOfThreeRuns("/estop", "emergency_stop", 3);
}

}  // namespace
}  // namespace sistr::testing
