// `sistr run FILE --console`: a real run on the wall clock, watched and stopped over loopback HTTP
// as an operator's browser would.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <string>
#include <thread>

#include "cli_support.hpp"
#include "temp_dir.hpp"

namespace sistr::testing {
namespace {

using std::chrono::milliseconds;
using std::chrono::seconds;

struct ConsoleLine {
    int port = 0;
    std::string token;
};

// The `console: http://127.0.0.1:PORT/?token=T` line among the run's first lines.
std::optional<ConsoleLine> ReadConsoleLine(ChildProcess& run) {
    static const std::regex kLine(R"(^console: http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{32})$)");
    for (int i = 0; i < 20; ++i) {
        const auto line = run.ReadLine(milliseconds(10000));
        if (!line) return std::nullopt;
        std::smatch match;
        if (std::regex_match(*line, match, kLine))
            return ConsoleLine{std::stoi(match[1].str()), match[2].str()};
    }
    return std::nullopt;
}

// The run time the console reports, polled until it reaches `t_s` (at most 20 s).
double WaitForRunTime(httplib::Client& client, double t_s) {
    const auto deadline = std::chrono::steady_clock::now() + seconds(20);
    double t = -1.0;
    while (t < t_s && std::chrono::steady_clock::now() < deadline) {
        if (const auto res = client.Get("/status"); res && res->status == 200) {
            const auto json = nlohmann::json::parse(res->body);
            if (!json["t"].is_null()) t = json["t"].get<double>();
        }
        std::this_thread::sleep_for(milliseconds(20));  // polling a live run, not synchronising
    }
    return t;
}

TEST(CliConsole, StopThroughTheConsoleEndsTheRunStoppedByTheOperatorWithItsSamplesKept) {
    const TempDir dir("console-stop");
    const auto out = dir / "rec";
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("flight_urban.yaml").string(), "--out",
                      out.string(), "--clock", "wall", "--console", "0"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);

    ASSERT_GE(WaitForRunTime(client, 0.5), 0.5);
    const auto status = nlohmann::json::parse(client.Get("/status")->body);
    EXPECT_EQ(status["run"], "flight-urban");
    EXPECT_EQ(status["state"], "running");

    // Without the token nothing stops.
    const auto refused = client.Post("/stop");
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, 403);
    const auto stop = client.Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);

    const auto exit_status = run.Wait(seconds(20));
    ASSERT_TRUE(exit_status.has_value());
    EXPECT_EQ(*exit_status, 4) << run.DrainStdout() << run.DrainStderr();  // as for Ctrl-C
    EXPECT_EQ(RunField(out, "status"), "interrupted");
    EXPECT_EQ(RunField(out, "stopped_by"), "operator");
    EXPECT_EQ(RecordingError(out, /*need_scans=*/true), "");
    // Every cycle up to the stop is kept: at least the 0.5 s seen at 100 Hz, far short of 64 s.
    EXPECT_GE(GantryRows(out), 50u);
    EXPECT_LT(GantryRows(out), 6000u);
    EXPECT_EQ(RunField(out, "cycles"), std::to_string(GantryRows(out)));
}

TEST(CliConsole, EventsFollowAnAcceleratedRunAtLeastTenTimesASecond) {
    const TempDir dir("console-events");
    const auto out = dir / "rec";
    // The 36.5 s sweep at 2000 Hz, 73,000 cycles, flies some 3 s on the accelerated clock: long
    // enough to watch for 1 s, then stop it mid-flight.
    ChildProcess run({SISTR_CLI_PATH, "run", ExamplePath("rig_sweep.yaml").string(), "--out",
                      out.string(), "--no-store", "--rate", "2000", "--console"});
    const auto console = ReadConsoleLine(run);
    ASSERT_TRUE(console.has_value()) << run.DrainStderr();
    httplib::Client client("127.0.0.1", console->port);
    client.set_read_timeout(5, 0);

    int moving_events = 0;
    double first_t = -1.0, last_t = -1.0;
    std::string buffer;
    auto start = std::chrono::steady_clock::now();
    client.Get("/events", [&](const char* data, std::size_t length) {
        buffer.append(data, length);
        for (auto end = buffer.find("\n\n"); end != std::string::npos; end = buffer.find("\n\n")) {
            const auto json = nlohmann::json::parse(buffer.substr(6, end - 6));  // "data: "
            buffer.erase(0, end + 2);
            if (json["t"].is_null()) {
                start = std::chrono::steady_clock::now();  // count from the first cycle
                continue;
            }
            ++moving_events;
            if (first_t < 0.0) first_t = json["t"].get<double>();
            last_t = json["t"].get<double>();
        }
        return std::chrono::steady_clock::now() - start < seconds(1);
    });
    const double elapsed_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const auto stop = client.Post("/stop", {{"X-Sistr-Token", console->token}}, "", "");
    ASSERT_TRUE(stop);
    EXPECT_EQ(stop->status, 202);
    const auto exit_status = run.Wait(seconds(30));
    ASSERT_TRUE(exit_status.has_value());

    EXPECT_GE(moving_events / elapsed_s, 10.0) << moving_events << " in " << elapsed_s << " s";
    EXPECT_GT(last_t, first_t);  // the run's time advanced from event to event
    EXPECT_LT(last_t, 36.0);     // ... and was watched in flight, not after the motion
    EXPECT_EQ(*exit_status, 4) << run.DrainStdout() << run.DrainStderr();
    EXPECT_EQ(RunField(out, "stopped_by"), "operator");
}

TEST(CliConsole, ACampaignWithConsoleIsRefusedBeforeAnythingRuns) {
    const TempDir dir("console-campaign");
    const auto out = dir / "sweep";
    const CommandResult run = RunSistr(
        {"run", ExamplePath("smoke_sweep.yaml").string(), "--out", out.string(), "--console"});
    EXPECT_EQ(run.status, 1) << run.out << run.err;
    EXPECT_NE(run.err.find("--console"), std::string::npos) << run.err;
    EXPECT_FALSE(std::filesystem::exists(out / "campaign.json"));
}

}  // namespace
}  // namespace sistr::testing
